"""bikestunts-eval runs its episodes through the evaluators: an episode that
raises is a counted failure (any worker count: test_evaluate_workers.py)."""


import json

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework.apps import evaluate
from bikestunts.framework.search import evaluators
from bikestunts.policies import LinearPolicy

WEIGHT = np.array([[-1.0, 0.0, -2.0, -0.5]])  # steers toward the fall


def _config(horizon=40):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=[f'task.horizon={horizon}'])
  return OmegaConf.to_container(cfg, resolve=True)


class _Flaky:
  """A policy whose every second episode raises."""

  def __init__(self):
    self.policy = LinearPolicy(4, 1, weight=WEIGHT, bias=np.zeros(1))
    self.episodes = 0

  def reset(self):
    self.episodes += 1

  def act(self, t, obs):
    if self.episodes % 2 == 0:
      raise RuntimeError('a broken policy')
    return self.policy.act(t, obs)


def test_an_episode_that_raises_is_a_counted_failure():
  cfg = _config()
  good = evaluate.evaluate(cfg, LinearPolicy(4, 1, weight=WEIGHT,
                                             bias=np.zeros(1)), 4, 3)
  flaky = evaluate.evaluate(cfg, _Flaky(), 4, 3,
                            evaluators.SerialEvaluator(failed_value=-1.0))
  assert good['failures'] == 0 and flaky['failures'] == 2
  assert flaky['episodes'] == 4
  assert good['success_rate'] == 1.0 and flaky['success_rate'] == 0.5
  # Episodes 1 and 3 ran as in the good run; 2 and 4 count -1, 0 s upright.
  assert flaky['mean_upright_s'] == pytest.approx(good['mean_upright_s'] / 2)
  assert flaky['fell'] == 0 and flaky['diverged'] == 0
  seeds_run = evaluate.evaluate(cfg, LinearPolicy(4, 1, weight=WEIGHT,
                                                  bias=np.zeros(1)), 4, 3)
  assert seeds_run == good


def test_summary_aggregates_the_episodes_as_run_one_by_one(tmp_path, capsys):
  """eval's JSON line on a policy file made for the test: every field is
  the aggregate of the same episodes run one by one with run_episode from
  the seeds episode_seeds(seed ^ EVAL_SALT), the success rate included (the
  bound on mean |roll| is set between the episodes' values, so some succeed
  and some do not)."""
  from bikestunts.tasks import rollout  # pylint: disable=import-outside-toplevel
  cfg = _config(60)
  cfg['task']['success'] = {'max_mean_abs': {'roll': 1.0}}
  policy = LinearPolicy(4, 1, weight=0.3 * WEIGHT, bias=np.array([0.05]))
  seeds = rollout.episode_seeds(7 ^ evaluate.EVAL_SALT, 6)
  task, physics = rollout.build(cfg)
  episodes = [rollout.run_episode(task, physics, policy, s) for s in seeds]
  rolls = sorted(e.mean_abs['roll'] for e in episodes)
  cfg['task']['success'] = {'max_mean_abs': {'roll': (rolls[2] + rolls[3])
                                             / 2}}
  task, physics = rollout.build(cfg)
  episodes = [rollout.run_episode(task, physics, policy, s) for s in seeds]
  assert sum(e.success for e in episodes) == 3
  (tmp_path / 'run.yaml').write_text(OmegaConf.to_yaml(cfg))
  policy.save(tmp_path / 'best.policy')
  assert evaluate.main([f'policy={tmp_path}/best.policy', 'episodes=6',
                        'seed=7', 'workers=1']) == 0
  line = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
  outcomes = {f'outcome/{k}': pytest.approx(np.mean([e.outcomes[k]
                                                      for e in episodes]))
              for k in episodes[0].outcomes}
  assert outcomes['outcome/upright_s'] == line['mean_upright_s']
  bound = cfg['task']['success']['max_mean_abs']['roll']
  passed = {
      'passed/upright': np.mean([not e.fallen for e in episodes]),
      f'passed/mean_abs_roll<={bound:g}': 0.5}
  assert line == {**outcomes, **passed,
      'policy': str(tmp_path / 'best.policy'),
      'task': 'balance_steer', 'bike': 'road', 'terrain': 'flat',
      'episodes': 6, 'seed': 7,
      'success_rate': 0.5,
      'mean_return': pytest.approx(np.mean([e.ret for e in episodes])),
      'mean_upright_s': pytest.approx(np.mean([e.upright_s
                                               for e in episodes])),
      'fell': sum(e.fallen for e in episodes),
      'diverged': 0, 'failures': 0,
      'mean_abs_roll': pytest.approx(np.mean([e.mean_abs['roll']
                                              for e in episodes])),
  }


def test_one_episode_and_all_failed_episodes():
  """One episode reports its own mean |state|; when every episode raised,
  the summary has no mean |state| (nothing ran) and counts the failures."""
  cfg = _config()
  one = evaluate.evaluate(cfg, LinearPolicy(4, 1, weight=WEIGHT,
                                            bias=np.zeros(1)), 1, 3)
  assert one['episodes'] == 1 and one['failures'] == 0
  assert 0 < one['mean_abs_handlebar_error'] < 0.2

  class Broken:
    def act(self, t, obs):
      raise RuntimeError('broken')

  broken = evaluate.evaluate(cfg, Broken(), 3, 3,
                             evaluators.SerialEvaluator(failed_value=-1.0))
  assert broken['failures'] == 3 and broken['success_rate'] == 0.0
  assert broken['mean_return'] == -1.0 and broken['mean_upright_s'] == 0.0
  assert not any(k.startswith('mean_abs_') for k in broken)


def test_criteria_by_hand():
  """passed/<criterion> on constructed episodes, both sides of each: the
  task's criteria(), which succeeded() and eval's passed/ both use."""
  from hydra import compose, initialize_config_module  # pylint: disable=import-outside-toplevel
  from bikestunts.tasks import rollout  # pylint: disable=import-outside-toplevel
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = OmegaConf.to_container(compose('train', overrides=[
        'task=endo_lift', 'algo=cma', 'policy=spline',
        'task.success.upright_steps=100']), resolve=True)
  task, physics = rollout.build(cfg)
  task.initialize_episode(physics)

  def episode(upright_s, fallen=False, diverged=False, **outcomes):
    values = dict(max_rear_height_m=0.25, phases_completed=2.0,
                  max_front_height_m=0.01)
    values.update(outcomes)
    task.outcomes.values.update(values)
    task.steps = round(upright_s / task.spec.control_dt) + fallen
    task.fallen, task.diverged, task.done = fallen, diverged, False
    return task.criteria()
  good = episode(1.0, fallen=True)
  assert good == {'upright': True, 'max_rear_height_m>=0.2': True,
                  'phases_completed>=2': True,
                  'max_front_height_m<=0.05': True}
  assert task.succeeded()
  assert not episode(0.99, fallen=True)['upright']
  assert not episode(2.5, diverged=True)['upright']
  assert not task.succeeded()
  bad = episode(2.5, max_rear_height_m=0.19, phases_completed=1.0,
                max_front_height_m=0.06)
  assert bad == {'upright': True, 'max_rear_height_m>=0.2': False,
                 'phases_completed>=2': False,
                 'max_front_height_m<=0.05': False}
  # Without upright_steps the whole episode must stay up.
  task.spec.success.upright_steps = None
  assert not episode(2.5, fallen=True)['upright']
  assert episode(3.0)['upright']       # to the horizon (300 steps)
  assert not episode(2.5)['upright']   # neither the horizon nor the end
