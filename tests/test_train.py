"""bikestunts-train / -eval end to end on tiny settings; exact resume."""

import json
import os
import pickle
import shlex
import signal
import subprocess
import sys
import time

import pytest

from bikestunts.framework.apps import plot
from bikestunts.framework.apps import runs

BIN = os.path.dirname(sys.executable)
TINY = ['algo.pop_size=8', 'algo.generations=4', 'task.horizon=80',
        'task.episodes=1', 'evaluator=serial']


def _train(out, *overrides, check=True, **kwargs):
  return subprocess.run(
      [os.path.join(BIN, 'bikestunts-train'), *TINY, f'hydra.run.dir={out}',
       *overrides], capture_output=True, text=True, check=check, **kwargs)


def _result(out):
  with open(os.path.join(out, 'result.json')) as f:
    return json.load(f)


def test_train_writes_policy_tensorboard_and_checkpoint(tmp_path):
  out = tmp_path / 'run'
  proc = _train(out)
  assert 'gen   3' in proc.stdout  # terminal progress, one line a generation
  result = _result(out)
  # 80 steps of 1 (upright) + 0.2 / (|error| + 0.05) (at most 4): a policy
  # up for the whole 0.8 s scores over 80, none more than 400.
  assert result['generations'] == 4 and 80 < result['best_value'] <= 400
  for name in ('best.policy', 'run.yaml', 'checkpoint.pkl', 'result.json'):
    assert (out / name).exists(), name
  assert any(f.startswith('events') for f in os.listdir(out / 'tb'))
  # The validation score of each generation is logged, and the best ever is
  # the best of those scores.
  validation = plot.read_scalars(str(out), 'value/validation')
  assert sorted(validation) == [0, 1, 2, 3]
  assert result['best_value'] == pytest.approx(max(validation.values()))
  # Every tag the README documents, for every generation.
  from tensorboard.backend.event_processing import event_accumulator  # pylint: disable=import-outside-toplevel
  events = event_accumulator.EventAccumulator(str(out / 'tb'), size_guidance={
      event_accumulator.IMAGES: 0, event_accumulator.HISTOGRAMS: 0})
  events.Reload()
  tags = events.Tags()
  for tag in ('value/best', 'value/mean', 'value/median', 'value/std',
              'value/min', 'value/max', 'value/best_ever', 'value/validation',
              'reward/upright', 'reward/inverse', 'network/species',
              'network/hidden_nodes', 'network/enabled_connections',
              'perf/eval_time_s', 'perf/sim_steps_per_s',
              'failures/diverged_episodes', 'failures/failed_candidates'):
    assert tag in tags['scalars'], tag
    assert [e.step for e in events.Scalars(tag)] == [0, 1, 2, 3], tag
  assert 'value/distribution' in tags['histograms']
  assert 'network/best' in tags['images']  # drawn at generation 0
  assert 'config' in str(tags['tensors'])  # the composed config as text
  # The terms' shares add up to the generation's mean value.
  mean = plot.read_scalars(str(out), 'value/mean')
  shares = [plot.read_scalars(str(out), f'reward/{t}')
            for t in ('upright', 'inverse')]
  for g in mean:
    assert shares[0][g] + shares[1][g] == pytest.approx(mean[g], rel=1e-5)
  evaluation = subprocess.run(
      [os.path.join(BIN, 'bikestunts-eval'), f'policy={out}/best.policy',
       'episodes=3', 'seed=5', 'workers=1'],
      capture_output=True, text=True, check=True)
  summary = json.loads(evaluation.stdout.strip().splitlines()[-1])
  for key in ('success_rate', 'mean_return', 'mean_upright_s'):
    assert key in summary
  assert summary['episodes'] == 3
  # Overrides on the run's config: a value and a whole group.
  evaluation = subprocess.run(
      [os.path.join(BIN, 'bikestunts-eval'), f'policy={out}/best.policy',
       'episodes=2', 'workers=1', 'task.horizon=30', 'terrain=bumpy'],
      capture_output=True, text=True, check=True)
  summary = json.loads(evaluation.stdout.strip().splitlines()[-1])
  assert summary['terrain'] == 'bumpy' and summary['mean_upright_s'] <= 0.3


def test_a_time_limit_stops_the_run_and_keeps_each_better_policy(tmp_path):
  out = tmp_path / 'run'
  _train(out, 'time_limit_s=0.001')   # over once the first generation ends
  result = _result(out)
  assert result['generations'] == 1 and result['stopped'] == 'time_limit_s'
  assert os.listdir(out / 'history') == ['best_0000.policy']
  with open(out / 'history' / 'best_0000.policy', 'rb') as f1, open(
      out / 'best.policy', 'rb') as f2:
    assert f1.read() == f2.read()


@pytest.mark.parametrize('overrides,message', [
    (['time_limit_s=-5'], 'time_limit_s=-5'),
    (['algo=cma', 'policy=mlp', 'policy.output=relu'],
     "policy.output='relu': valid: ['tanh', 'clip']"),
    (['algo=cma', 'policy=neat'], 'use policy= one of'),
    (['algo=neat', 'policy=spline'], 'use policy=neat'),
    (['task=balance_steer', 'bike=unicycle'], "needs a cycle with steer"),
    (['task=nosuchtask'], "Could not find 'task/nosuchtask'"),
])
def test_invalid_combinations_fail_at_config_time(tmp_path, overrides,
                                                  message):
  proc = _train(tmp_path / 'bad', *overrides, check=False)
  assert proc.returncode != 0
  assert message in proc.stderr
  assert not (tmp_path / 'bad' / 'checkpoint.pkl').exists()


def test_killed_run_resumes_to_the_uninterrupted_result(tmp_path):
  straight = tmp_path / 'straight'
  _train(straight, 'seed=7')
  expected = _result(straight)

  killed = tmp_path / 'killed'
  cmd = [os.path.join(BIN, 'bikestunts-train'), *TINY,
         f'hydra.run.dir={killed}', 'seed=7']
  proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True)
  # Kill it once the second generation's checkpoint is on disk.
  deadline = time.time() + 120
  while time.time() < deadline:
    line = proc.stdout.readline()
    if line.startswith('gen   1'):
      break
  proc.send_signal(signal.SIGKILL)
  proc.wait()
  assert not (killed / 'result.json').exists()
  again = _train(killed, 'seed=7', check=False)
  assert 'refusing' not in again.stderr
  assert again.returncode != 0 and 'resume=true' in again.stderr
  resumed = _train(killed, 'seed=7', 'resume=true')
  assert 'resumed at generation 2' in resumed.stdout
  result = _result(killed)
  assert result['best_value'] == expected['best_value']
  assert result['generations'] == expected['generations']
  assert result['best_generation'] == expected['best_generation']


def test_ctrl_c_leaves_a_checkpoint_and_resumes_to_the_same_result(
    tmp_path):
  # 10 generations: the SIGINT must land before the run ends even when
  # this process is slow to send it.
  straight = tmp_path / 'straight'
  _train(straight, 'seed=3', 'algo.generations=10', 'algo.patience=null')
  expected = _result(straight)

  stopped = tmp_path / 'stopped'
  cmd = [os.path.join(BIN, 'bikestunts-train'), *TINY,
         f'hydra.run.dir={stopped}', 'seed=3', 'algo.generations=10',
         'algo.patience=null']
  # Its own process group, which gets the SIGINT, as Ctrl-C does.
  # SIGINT at its default in the child: an earlier test of the suite can
  # leave it ignored in this process, and an ignored SIGINT is inherited.
  proc = subprocess.Popen(
      cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
      start_new_session=True,
      preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
  # Interrupt once the checkpoint says generation 2 is done (not on the
  # printed lines, which a pipe may hold back).
  deadline = time.time() + 120
  while time.time() < deadline and proc.poll() is None:
    try:
      with open(stopped / 'checkpoint.pkl', 'rb') as f:
        if pickle.load(f)['search']['generation'] >= 2:
          break
    except Exception:  # pylint: disable=broad-except  # mid-write
      pass
    time.sleep(0.02)
  os.killpg(proc.pid, signal.SIGINT)
  _, err = proc.communicate(timeout=60)
  assert proc.returncode == 130, err
  assert 'Traceback' not in err
  assert 'interrupted' in err and 'finished generation' in err
  resume = shlex.split(err.strip().splitlines()[-1])
  assert resume[0] == 'bikestunts-train' and resume[-1] == 'resume=true'
  assert not (stopped / 'result.json').exists()
  with open(stopped / 'checkpoint.pkl', 'rb') as f:
    done = pickle.load(f)['search']['generation']
  assert 2 <= done < 10
  resumed = subprocess.run([os.path.join(BIN, resume[0]), *resume[1:]],
                           capture_output=True, text=True, check=True)
  assert f'resumed at generation {done}' in resumed.stdout
  result = _result(stopped)
  for key in ('best_value', 'generations', 'best_generation'):
    assert result[key] == expected[key], key


@pytest.mark.slow
def test_neat_learns_to_balance_and_steer(tmp_path):
  # The mission's first result: the README's main command, the default run
  # (7 generations, under a minute on 2 cores). The learned policy must ride
  # the fresh episodes and follow the handlebar commands, which a policy
  # that only balances does not (its mean |handlebar error| is ~0.1 rad).
  # It is the zoo's balance_steer, byte for byte (same seed, same result).
  # Measured: 97% success on 100 fresh episodes (docs/performance.md).
  out = tmp_path / 'learn'
  subprocess.run(
      [os.path.join(BIN, 'bikestunts-train'), f'hydra.run.dir={out}'],
      capture_output=True, text=True, check=True)
  zoo = os.path.join(os.path.dirname(runs.zoo_path('balance_steer')),
                     'best.policy')
  with open(zoo, 'rb') as shipped, open(out / 'best.policy', 'rb') as new:
    assert new.read() == shipped.read()
  evaluation = subprocess.run(
      [os.path.join(BIN, 'bikestunts-eval'), f'policy={out}/best.policy',
       'episodes=20', 'seed=3'],
      capture_output=True, text=True, check=True)
  summary = json.loads(evaluation.stdout.strip().splitlines()[-1])
  assert summary['mean_upright_s'] >= 9.9, summary
  assert summary['success_rate'] >= 0.8, summary
  assert summary['mean_abs_handlebar_error'] < 0.06, summary


def test_neat_training_is_the_same_serial_and_on_workers(tmp_path):
  """Same seed, same run for the serial evaluator and 2 worker processes,
  with NEAT growing hidden nodes (node_add_prob 0.5): the objective and
  candidates sent to the workers must not take node keys from the search
  (neat-python draws one whenever its config is pickled)."""
  runs_ = []
  for name, evaluator in (('serial', 'evaluator=serial'),
                          ('process', 'evaluator=process')):
    out = tmp_path / name
    _train(out, 'policy.node_add_prob=0.5', 'algo.pop_size=12',
           'algo.generations=6', 'task.horizon=40', evaluator)
    with open(out / 'checkpoint.pkl', 'rb') as f:
      search = pickle.load(f)['search']
    population = pickle.loads(search['algo']['population']).population
    with open(out / 'best.policy', 'rb') as f:
      runs_.append((f.read(), _result(out)['best_value'],
                    plot.read_scalars(str(out), 'value/mean'),
                    {k: sorted(g.nodes) for k, g in population.items()}))
  assert runs_[0] == runs_[1]
  hidden = [k for nodes in runs_[0][3].values() for k in nodes if k > 0]
  assert hidden   # (node 0 is the steer-rate output)
