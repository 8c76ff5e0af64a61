"""Bad input on every app: one line naming the key, exit status 2, nothing
run or written; HYDRA_FULL_ERROR=1 shows the traceback (docs/reliability.md).

The apps' mains run in-process (bikestunts-train: its check step, which its
main runs before Hydra starts the run); two subprocess tests check the
console scripts themselves.
"""

import os
import subprocess
import sys

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework.apps import bench
from bikestunts.framework.apps import evaluate
from bikestunts.framework.apps import export
from bikestunts.framework.apps import play
from bikestunts.framework.apps import plot
from bikestunts.framework.apps import train
from bikestunts.framework.apps import validate
from bikestunts.policies import LinearPolicy

BIN = os.path.dirname(sys.executable)
TINY = ['algo.pop_size=4', 'task.horizon=20', 'validation.episodes=0',
        'evaluator=serial']


def _fails(capsys, main, argv, *expected):
  """Runs main(argv); it must exit 2 with one stderr line holding every
  `expected` string."""
  with pytest.raises(SystemExit) as exit_info:
    main(argv)
  assert exit_info.value.code == 2
  err = capsys.readouterr().err
  assert len(err.strip().splitlines()) == 1, err
  for text in expected:
    assert text in err, err
  return err


@pytest.mark.parametrize('overrides,expected', [
    # unknown names
    (['task.states=[alpha]'], ["unknown state(s) ['alpha']", 'roll_rate']),
    (['task.actions=[fly]'], ["unknown action(s) ['fly']", 'steer_rate']),
    (['task=nosuch'], ["Could not find 'task/nosuch'", 'balance_steer']),
    (['algo=nosuch'], ["Could not find 'algo/nosuch'", 'neat_fixed']),
    (['policy=nosuch'], ["Could not find 'policy/nosuch'", 'spline']),
    (['bike=nosuch'], ["Could not find 'bike/nosuch'", 'bmx']),
    (['terrain=nosuch'], ["Could not find 'terrain/nosuch'", 'bumpy']),
    (['rider=nosuch'], ["Could not find 'rider/nosuch'", 'clown']),
    (['evaluator=nosuch'], ["Could not find 'evaluator/nosuch'", 'serial']),
    # unknown keys, set (Hydra's struct check) or added with +
    (['algo.generatons=5'], ['unknown key algo.generatons', 'generations']),
    (['task.horizn=5'], ['unknown key task.horizn', 'horizon']),
    (['+task.horizn=5'], ["unknown key(s) ['horizn']", 'horizon']),
    (['+algo.generatons=5'], ["unknown key(s) ['generatons']",
                              'generations']),
    (['+policy.nodes=3'], ["unknown key(s) ['nodes']", 'node_add_prob']),
    (['+evaluator.wrkers=2'], ["unknown key(s) ['wrkers']", 'failed_value']),
    (['sim.timestp=0.001'], ['unknown key sim.timestp', 'timestep']),
    (['+sim.timestp=0.001'], ["unknown key(s) ['timestp']", 'timestep']),
    # values out of range
    (['algo.generations=-3'], ['algo.generations=-3', 'integer >= 1']),
    (['algo.generations=0'], ['algo.generations=0', 'integer >= 1']),
    (['algo.pop_size=1'], ['algo.pop_size=1', 'integer >= 2']),
    (['task.horizon=0'], ['task.horizon=0', 'integer >= 1']),
    (['task.control_dt=0'], ['task.control_dt=0', 'number > 0']),
    (['task.episodes=0'], ['task.episodes=0', 'integer >= 1']),
    (['evaluator=process', 'evaluator.workers=0'],
     ['evaluator.workers=0', 'integer >= 1']),
    (['task.control_dt=0.015'], ['task.control_dt=0.015 is 4.5 physics steps',
                                 'task.control_dt=0.01333333333']),
    (['sim.timestep=0.003'], ['sim.timestep=0.003', 'whole number']),
    (['seed=1.5'], ['seed=1.5', 'integer']),
    (['seed=-1'], ['bikestunts-train: seed=-1', 'integer >= 0']),
    (['seed=abc'], ["seed='abc'", 'integer']),
    # combinations, parse errors, sweeps
    (['algo=cma', 'policy=neat'], ['use policy= one of']),
    (['task.states=[a'], ["cannot parse 'task.states=[a'"]),
    (['-m', 'seed=0,1.5'], ['seed=1.5', 'integer']),
    (['-m', 'algo=neat,cma', 'algo.generatons=3'],
     ['unknown key algo.generatons']),
])
def test_train_bad_input(capsys, tmp_path, overrides, expected):
  out = tmp_path / 'run'
  _fails(capsys, train.check_args,
         [*TINY, f'hydra.run.dir={out}', *overrides], *expected)
  assert not out.exists()


def test_train_checks_pass_on_good_input(tmp_path):
  train.check_args([*TINY, f'hydra.run.dir={tmp_path / "run"}'])
  train.check_args(['-m', 'algo=neat,cma', 'seed=0,1', *TINY])
  train.check_args(['--cfg', 'job'])  # Hydra's flags: Hydra's business


def test_train_takes_a_task_kept_outside_the_package(capsys, tmp_path):
  # docs/mdp.md, "Adding a task": the file goes in a task/ subfolder.
  (tmp_path / 'task').mkdir()
  (tmp_path / 'task' / 'my_hop.yaml').write_text(
      '# @package _global_\ndefaults:\n  - /task/back_hop\n'
      'task:\n  name: my_hop\n')
  search = f'hydra.searchpath=[file://{tmp_path}]'
  train.check_args([*TINY, search, 'task=my_hop',
                    f'hydra.run.dir={tmp_path / "run"}'])
  (tmp_path / 'task' / 'my_hop.yaml').rename(tmp_path / 'my_hop.yaml')
  _fails(capsys, train.check_args, [*TINY, search, 'task=my_hop'],
         "Could not find 'task/my_hop'", 'valid task options: back_hop',
         'or a task/<name>.yaml of your own in a folder named by '
         "'hydra.searchpath=[file://<folder>]'")


def test_train_refuses_an_existing_run_and_leaves_it(capsys, tmp_path):
  run = tmp_path / 'run'
  run.mkdir()
  (run / 'checkpoint.pkl').write_bytes(b'a run')
  _fails(capsys, train.check_args, [*TINY, f'hydra.run.dir={run}'],
         'already holds a run', 'resume=true')
  assert sorted(p.name for p in run.iterdir()) == ['checkpoint.pkl']
  assert (run / 'checkpoint.pkl').read_bytes() == b'a run'


@pytest.fixture(name='run')
def _run(tmp_path):
  """A run folder: run.yaml of the default run (horizon 30), a policy."""
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=['task.horizon=30'])
  (tmp_path / 'run.yaml').write_text(OmegaConf.to_yaml(cfg, resolve=True))
  LinearPolicy(4, 1, weight=np.array([[-1.0, 0.0, -2.0, -0.5]]),
               bias=np.zeros(1)).save(tmp_path / 'best.policy')
  return tmp_path


def test_eval_good_input(capsys, run):
  assert evaluate.main([f'policy={run}/best.policy', 'episodes=2',
                        'workers=1', 'terrain=bumpy']) == 0
  assert '"terrain": "bumpy"' in capsys.readouterr().out


@pytest.mark.parametrize('args,expected', [
    (['policy={run}/none.policy'], ['none.policy: no such file']),
    (['policy={run}/corrupt.policy'], ['not a policy file']),
    (['policy={run}/other.policy'], ['other.policy: it takes 5 '
                                     'observation(s)',
                                     "task 'balance_steer' has 4 state(s)"]),
    (['config={run}/missing.yaml'], ['no run.yaml at', 'missing.yaml']),
    (['config={run}/malformed.yaml'], ['malformed.yaml is not valid YAML']),
    (['config={run}/nodes.yaml'], ["lacks node(s) ['task'"]),
    (['episodes=0'], ['episodes=0', 'integer >= 1']),
    (['episodes=abc'], ["episodes='abc'", 'integer']),
    (['workers=0'], ['workers=0', 'integer >= 1']),
    (['workers=2', 'evaluator=serial'], ['workers=2', 'evaluator=process']),
    (['seed=1.5'], ['seed=1.5', 'integer']),
    (['seed=-1'], ['bikestunts-eval: seed=-1', 'integer >= 0']),
    (['task.horizn=5'], ['unknown key task.horizn', 'horizon']),
    (['task.horizon=0'], ['task.horizon=0', 'integer >= 1']),
    (['task.states=[alpha]'], ["unknown state(s) ['alpha']"]),
    (['task.control_dt=0.015'], ['task.control_dt=0.015', 'whole number']),
    (['terrain=nosuch'], ["unknown terrain 'nosuch'", 'bumpy']),
    (['bike=nosuch'], ["unknown bike 'nosuch'", 'bmx']),
    (['rider=nosuch'], ["unknown rider 'nosuch'", 'adult']),
    (['evaluator=nosuch'], ["unknown evaluator 'nosuch'", 'process']),
    (['evaluator.wrkers=2'], ['unknown key evaluator.wrkers', 'workers']),
    (['task=wheelie'], ['task=wheelie', 'terrain=bumpy']),
    (['bogus=1'], ['unknown key bogus', 'episodes']),
    (['hydra.run.dir=out'], ['hydra.run.dir=out', 'runs no Hydra job',
                             'record=<file.npz>']),
    (['+hydra.run.dir=out'], ['+hydra.run.dir=out', 'runs no Hydra job']),
    (['--episodes', '3'], ['--episodes', 'key=value']),
    (['episodes=1,2'], ['episodes=1,2', 'one value']),
])
def test_eval_bad_input(capsys, run, args, expected):
  (run / 'corrupt.policy').write_bytes(b'\x80\x04garbage')
  LinearPolicy(5, 2).save(run / 'other.policy')  # another task's policy
  (run / 'malformed.yaml').write_text('task: [unclosed\n')
  (run / 'nodes.yaml').write_text('seed: 0\n')
  args = [a.format(run=run) for a in args]
  if not any(a.startswith('policy=') for a in args):
    args.insert(0, f'policy={run}/best.policy')
  _fails(capsys, evaluate.main, args, *expected)


@pytest.mark.parametrize('args,expected', [
    (['policy={run}/none.policy'], ['no such file']),
    (['policy={run}/best.policy', 'duration=3'], ['duration=3',
                                                  'controller rides']),
    (['policy={run}/best.policy', 'task.horizn=3'], ['unknown key']),
    (['policy={run}/best.policy', 'video_fps=0'], ['video_fps=0']),
    (['rider=none'], ['rider=adult']),
    (['controller=nosuch'], ["Could not find 'controller/nosuch'",
                             'balance_pd']),
    (['duration=-1'], ['duration=-1', 'number > 0']),
    (['control_dt=0.003'], ['control_dt=0.003', 'whole number']),
    (['seed=abc'], ["seed='abc'"]),
    (['nosuch=1'], ['unknown key nosuch', 'duration']),
])
def test_play_bad_input(capsys, run, args, expected):
  _fails(capsys, play.main, [a.format(run=run) for a in args], *expected)


@pytest.mark.parametrize('args,expected', [
    (['bike=nosuch', 'out=x.xml'], ["Could not find 'bike/nosuch'", 'road']),
    ([], ['out=<file.xml>']),
    (['out=x.xml', 'sim.timestep=abc'], ["sim.timestep='abc'", 'float']),
])
def test_export_bad_input(capsys, tmp_path, monkeypatch, args, expected):
  monkeypatch.chdir(tmp_path)
  _fails(capsys, export.main, args, *expected)
  assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize('main,args,expected', [
    (bench.main, ['--steps', '20'], ['--steps', 'key=value']),
    (bench.main, ['stepz=20'], ["unknown option 'stepz'", 'steps']),
    (bench.main, ['steps=0'], ['steps=0', 'integer >= 1']),
    (bench.main, ['steps=abc'], ["steps='abc'", 'integer']),
    (bench.main, ['baseline_rounds=0'], ['baseline_rounds=0', 'integer >= 1']),
    (bench.main, ['baseline=[a,b]'], ['baseline=', 'must be a git ref']),
    (bench.main, ['sections=[rider,bogus]'], ["unknown ['bogus']",
                                              'bicycles']),
    (bench.main, ['bikes=[nosuch]'], ["unknown bike(s) ['nosuch']", 'road']),
    (plot.main, [], ['missing root=']),
    (plot.main, ['root={tmp}', 'spread=iqr'], ["spread='iqr'", 'minmax']),
    (plot.main, ['root={tmp}/none'], ['no such folder']),
    (plot.main, ['root={tmp}'], ['no runs with tag value/best']),
    (plot.main, ['root={tmp}', 'tga=value/best'], ["unknown option 'tga'"]),
    (validate.main, ['--docs', 'x'], ['--docs', 'key=value']),
    (validate.main, ['doc=x'], ["unknown option 'doc'", 'docs']),
])
def test_option_apps_bad_input(capsys, tmp_path, main, args, expected):
  doc = tmp_path / 'performance.md'
  _fails(capsys, main, [a.format(tmp=tmp_path) for a in args], *expected)
  assert not doc.exists()


def test_console_script_prints_one_line_or_the_full_trace(tmp_path):
  cmd = [os.path.join(BIN, 'bikestunts-train'), 'algo.generations=-3',
         f'hydra.run.dir={tmp_path / "run"}']
  proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
  assert proc.returncode == 2
  assert proc.stderr == ('bikestunts-train: algo.generations=-3: must be an '
                         'integer >= 1\n')
  assert not (tmp_path / 'run').exists()
  full = subprocess.run(cmd, capture_output=True, text=True, check=False,
                        env=dict(os.environ, HYDRA_FULL_ERROR='1'))
  assert full.returncode != 0
  assert 'Traceback' in full.stderr and 'ConfigError' in full.stderr


def test_eval_console_script_bad_input(tmp_path):
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-eval'), f'policy={tmp_path}/x.policy'],
      capture_output=True, text=True, check=False)
  assert proc.returncode == 2 and 'Traceback' not in proc.stderr
  assert proc.stderr.strip().endswith('x.policy: no such file')


def test_eval_reads_sys_argv_and_prints_its_usage(capsys, run, monkeypatch):
  """With no argv, main reads sys.argv[1:]; --help prints the usage of
  conf/eval.yaml's options."""
  monkeypatch.setattr('sys.argv', ['bikestunts-eval',
                                   f'policy={run}/best.policy', 'episodes=1',
                                   'workers=1'])
  assert evaluate.main() == 0
  assert '"episodes": 1' in capsys.readouterr().out
  with pytest.raises(SystemExit) as exit_info:
    evaluate.main(['--help'])
  assert exit_info.value.code == 0
  out = capsys.readouterr().out
  assert 'bikestunts-eval policy=' in out and 'episodes: 100' in out
