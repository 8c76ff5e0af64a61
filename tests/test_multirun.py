"""bikestunts-train -m: basic and joblib launchers, the experiment configs."""

import json
import os
import subprocess
import sys

import pytest
import yaml

BIN = os.path.dirname(sys.executable)
TINY = ['algo.pop_size=12', 'algo.generations=4', 'task.horizon=200',
        'task.episodes=1', 'evaluator=serial']


def _multirun(sweep_dir, *overrides):
  return subprocess.run(
      [os.path.join(BIN, 'bikestunts-train'), '-m', *overrides,
       f'hydra.sweep.dir={sweep_dir}'],
      capture_output=True, text=True, check=True, timeout=300)


def _run(sweep_dir, algo, seed=0):
  run = sweep_dir / 'balance_steer' / algo / f'seed_{seed}'
  with open(run / 'result.json') as f:
    result = json.load(f)
  with open(run / 'run.yaml') as f:
    cfg = yaml.safe_load(f)
  return result, cfg


def _check(sweep_dir, algos):
  for algo in algos:
    result, cfg = _run(sweep_dir, algo)
    assert result['algo'] == algo and result['seed'] == 0
    assert result['generations'] == 4
    # At most 200 steps x (1 upright + 0.2 / 0.05 inverse) = 1000. Seed 0
    # scores 714-776 (all three algos); steering straight scores 620-960 an
    # episode, a constant steer into a fall 70-130.
    assert 400 < result['best_value'] <= 1000
    # algo=cma picks the fixed-size linear policy by itself (conf/algo/cma)
    assert cfg['policy']['family'] == ('linear' if algo == 'cma' else 'neat')
  assert sorted(os.listdir(sweep_dir / 'balance_steer')) == sorted(algos)


@pytest.mark.parametrize('launcher', [
    [],
    ['hydra/launcher=joblib', 'hydra.launcher.n_jobs=2'],
], ids=['basic', 'joblib'])
def test_multirun_writes_one_folder_per_job(tmp_path, launcher):
  sweep = tmp_path / 'sweep'
  _multirun(sweep, 'algo=neat,cma', 'seed=0', *TINY, *launcher)
  _check(sweep, ['neat', 'cma'])


def test_fixed_vs_evolving_smoke_then_plot(tmp_path):
  sweep = tmp_path / 'study'
  proc = _multirun(sweep, 'experiment=fixed_vs_evolving_smoke')
  assert 'Launching 3 jobs' in proc.stdout + proc.stderr
  _check(sweep, ['neat', 'neat_fixed', 'cma'])
  _, cfg = _run(sweep, 'neat')
  assert cfg['algo']['pop_size'] == 12 and cfg['task']['horizon'] == 200
  assert cfg['evaluator']['_target_'].endswith('SerialEvaluator')
  out = tmp_path / 'fig12.png'
  subprocess.run([os.path.join(BIN, 'bikestunts-plot'),
                  f'root={sweep / "balance_steer"}', f'out={out}'],
                 check=True, capture_output=True, text=True)
  assert out.exists()


def test_fixed_vs_evolving_sweeps_three_algos_by_three_seeds():
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-train'), 'experiment=fixed_vs_evolving',
       '--cfg', 'hydra'], capture_output=True, text=True, check=True)
  params = yaml.safe_load(proc.stdout)['hydra']['sweeper']['params']
  assert params == {'algo': 'neat,neat_fixed,cma', 'seed': '0,1,2'}


def test_fig12_endo_is_the_study_of_docs_learning():
  """experiment=fig12_endo: 3 algos x 5 seeds, 90 x 20 on endo_balance,
  every generation run, two serial runs at a time (joblib)."""
  out = {}
  for what in ('hydra', 'job'):
    out[what] = yaml.safe_load(subprocess.run(
        [os.path.join(BIN, 'bikestunts-train'), 'experiment=fig12_endo',
         '--cfg', what], capture_output=True, text=True, check=True).stdout)
  hydra = out['hydra']['hydra']
  assert hydra['sweeper']['params'] == {'algo': 'neat,neat_fixed,cma',
                                        'seed': '0,1,2,3,4'}
  assert hydra['launcher']['n_jobs'] == 2
  job = out['job']
  assert job['task']['name'] == 'endo_balance'
  assert (job['algo']['pop_size'], job['algo']['generations'],
          job['algo']['patience']) == (90, 20, None)
  assert job['evaluator']['_target_'].endswith('SerialEvaluator')


def test_ppo_vs_search_gives_every_run_the_same_wall_clock_budget():
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-train'), 'experiment=ppo_vs_search',
       '--cfg', 'all'], capture_output=True, text=True, check=True)
  cfg = yaml.safe_load(proc.stdout)
  assert cfg['hydra']['sweeper']['params'] == {'algo': 'ppo,neat,cma',
                                               'seed': '0,1,2'}
  # The experiment comes after train.yaml's own keys, so it sets them.
  assert cfg['time_limit_s'] == 360 and cfg['algo']['patience'] is None
