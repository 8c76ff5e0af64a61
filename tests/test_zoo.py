"""The policy zoo: every shipped policy loads by name and performs its task
on a few fresh episodes (the full 100-episode scores are in the zoo's
README and docs/)."""

import json
import os

import pytest
from omegaconf import OmegaConf

from bikestunts.framework.apps import evaluate
from bikestunts.framework.apps import runs
from bikestunts.framework.search import evaluators

# A few fresh episodes per zoo task (the eval seed is not the training's),
# and the share of them that must succeed.
CHECKS = {'balance_steer': (4, 0.75), 'curb': (4, 1.0), 'endo_lift': (4, 1.0),
          'curb_bmx': (4, 1.0), 'endo_lift_recover': (4, 1.0),
          'endo_lift_high': (4, 1.0),
          'pivot_balance': (4, 0.75), 'bunny_hop': (6, 0.5),
          'balance_steer_bumpy': (4, 0.75), 'stairs': (4, 1.0),
          # The first of the bumpy task's two runs.
          'balance_steer_bumpy_step1': (4, 0.75),
          'high_wheeler': (4, 1.0), 'unicycle': (8, 0.75),
          'wheelie': (8, 0.75), 'pivot': (8, 0.75),
          'endo': (8, 0.5),
          'unicycle_start': (8, 0.75),
          # Two-step learning's first step (the 20 cm tire): up the whole
          # 10 s in 40% of 30 episodes; the second step is zoo:unicycle.
          'unicycle_step1': (6, 0.16)}


def test_every_zoo_entry_is_checked_and_complete():
  assert runs.zoo_names() == sorted(CHECKS)
  for name in runs.zoo_names():
    folder = os.path.dirname(runs.zoo_path(name))
    for f in ('best.policy', 'run.yaml', 'COMMAND', 'result.json'):
      assert os.path.isfile(os.path.join(folder, f)), (name, f)
    command = open(os.path.join(folder, 'COMMAND')).read().strip()
    assert command.startswith('bikestunts-train') and '\n' not in command
    result = json.load(open(os.path.join(folder, 'result.json')))
    assert result['task'] == name


def assert_performs(name, policy_ref):
  """The policy (with its run.yaml) meets zoo task `name`'s check."""
  episodes, share = CHECKS[name]
  path, policy = runs.load_policy(policy_ref)
  cfg = OmegaConf.to_container(runs.run_config(path), resolve=True)
  result = evaluate.evaluate(cfg, policy, episodes, seed=5,
                             evaluator=evaluators.SerialEvaluator())
  assert result['failures'] == 0
  assert result['success_rate'] >= share, result


@pytest.mark.parametrize('name', sorted(CHECKS))
def test_zoo_policy_performs_its_task(name):
  assert_performs(name, f'zoo:{name}')


def test_unknown_zoo_name_lists_the_zoo(capsys):
  with pytest.raises(SystemExit) as exit_info:
    evaluate.main(['policy=zoo:nosuch', 'episodes=1'])
  assert exit_info.value.code == 2
  err = capsys.readouterr().err
  assert "policy=zoo:nosuch: no such zoo policy; valid: ['zoo:" in err, err


def test_zoo_parts_are_frozen_controllers_by_name():
  # zoo:<folder>/<part>: a hand-made controller a stunt's phases use frozen.
  from bikestunts.framework.config import ConfigError  # pylint: disable=import-outside-toplevel
  from bikestunts.policies import zoo  # pylint: disable=import-outside-toplevel
  from bikestunts.tasks import phases  # pylint: disable=import-outside-toplevel
  assert zoo.parts('pivot_parts') == ['approach', 'brake', 'land', 'lean',
                                      'pivot', 'spin', 'turn']
  frozen = phases.load_frozen('zoo:pivot_parts/brake')
  assert [s.name for s in frozen.states] == [
      'handlebar', 'roll', 'roll_rate', 'yaw_rate', 'pitch', 'pitch_rate']
  assert frozen.actions == ('steer_rate', 'front_brake', 'pelvis_left_target',
                            'pelvis_forward_target')
  assert 'pivot_parts' not in zoo.names()   # a folder of parts, not a task
  with pytest.raises(ConfigError, match=r"no such zoo part; valid: "
                     r"\['zoo:pivot_parts/approach'"):
    zoo.path('pivot_parts/nosuch')


def test_eval_scores_a_zoo_policy_by_name(capsys):
  assert evaluate.main(['policy=zoo:balance_steer', 'episodes=2',
                        'workers=1', 'seed=3']) == 0
  line = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
  assert line['task'] == 'balance_steer' and line['episodes'] == 2
  assert line['policy'] == runs.zoo_path('balance_steer')


# CMA, in minutes. endo_lift_recover (NEAT, 4-9 min) is left out to keep
# the suite within CI's 30 minutes; NEAT's same-seed-same-result is tested
# in test_train.py (serial against workers, resume).
STUNTS = ('curb', 'endo_lift', 'bunny_hop', 'curb_bmx', 'endo_lift_high')


@pytest.mark.slow
@pytest.mark.parametrize('name', STUNTS)
def test_retraining_with_the_zoo_command_reproduces_the_policy(name, tmp_path):
  """The COMMAND in the zoo, run from another folder (hydra.run.dir only
  moves the outputs), trains the very policy the zoo ships: same seed, same
  result (about 1.5 and 2 min on 2 cores). On a CPU other than the zoo's,
  MuJoCo's floating point rounds differently and the search takes another
  path (found on 2026-12-17: an AMD EPYC retrains none of these byte for
  byte, at any commit); there the retrained policy must still perform the
  stunt, as the zoo check asks of the shipped one."""
  import shlex  # pylint: disable=import-outside-toplevel
  import subprocess  # pylint: disable=import-outside-toplevel
  import sys  # pylint: disable=import-outside-toplevel
  folder = os.path.dirname(runs.zoo_path(name))
  command = shlex.split(open(os.path.join(folder, 'COMMAND')).read())
  binary = os.path.join(os.path.dirname(sys.executable), command[0])
  subprocess.run([binary, *command[1:], f'hydra.run.dir={tmp_path}/run'],
                 cwd=tmp_path, capture_output=True, text=True, check=True)
  with open(os.path.join(folder, 'best.policy'), 'rb') as f:
    shipped = f.read()
  with open(tmp_path / 'run' / 'best.policy', 'rb') as f:
    retrained = f.read()
  result = json.load(open(tmp_path / 'run' / 'result.json'))
  zoo_result = json.load(open(os.path.join(folder, 'result.json')))
  if retrained == shipped:
    assert result['best_value'] == zoo_result['best_value']
    return
  assert_performs(name, str(tmp_path / 'run' / 'best.policy'))
