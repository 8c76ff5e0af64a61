"""bikestunts-eval runs its episodes through the evaluators: an episode that
raises is a counted failure (any worker count: test_evaluate_workers.py)."""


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
