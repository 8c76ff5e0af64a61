"""Success rules: a rider that does not do the task must fail them."""

import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework.bench import rollout as bench_rollout
from bikestunts.tasks import rollout


def _build(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=list(overrides))
  return rollout.build(OmegaConf.to_container(cfg, resolve=True))


@pytest.fixture(scope='module')
def balance_steer():
  return _build()


def test_a_rider_that_ignores_the_commands_fails_balance_steer(
    balance_steer):
  """The bench's hand PD balances the whole episode but holds the bar near
  straight ahead: its mean handlebar error is about the mean commanded
  angle (tracking ratio ~1), so the rule's 0.75 fails it on every draw,
  including the ones whose commands stay small (mean |error| < 0.06)."""
  task, physics = balance_steer
  assert task.spec.success.tracking == {'handlebar': 0.75}
  pd = bench_rollout.HandPD(bench_rollout.GAINS,
                            bench_rollout.obs_scales(task))
  small = 0
  for seed in range(4):
    episode = rollout.run_episode(task, physics, pd, seed)
    assert episode.steps == task.spec.horizon and not episode.fallen
    assert not episode.success
    assert 0.95 < task.tracking_ratios()['handlebar'] < 1.05
    small += episode.mean_abs['handlebar_error'] <= 0.06
  assert small >= 1  # the old rule alone would have passed these


def test_tracking_ratio_by_hand(balance_steer):
  """mean |error| / mean |command| over the steps, and succeeded() on both
  sides of the bound."""
  task, _ = balance_steer
  for sums in (task._abs_sums, task._abs_commands):
    sums.clear()
  task.steps = task.spec.horizon
  task.fallen = task.diverged = False
  task._abs_sums['handlebar_error'] = (
      0.02 * task.steps)
  task._abs_commands['handlebar'] = 0.1 * task.steps
  assert task.tracking_ratios() == {'handlebar': pytest.approx(0.2)}
  assert task.succeeded()
  # Within the 0.06 rad bound on the mean error, but 0.05 / 0.06 > 0.75.
  task._abs_sums['handlebar_error'] = (
      0.05 * task.steps)
  task._abs_commands['handlebar'] = 0.06 * task.steps
  assert task.mean_abs()['handlebar_error'] <= 0.06
  assert not task.succeeded()
  task._abs_commands['handlebar'] = 0.05 / 0.74 * task.steps
  assert task.succeeded()
  # A command that stayed at 0 leaves nothing to track: the mean error
  # bound decides.
  task._abs_commands['handlebar'] = 0.0
  assert task.tracking_ratios()['handlebar'] == 0.0
  assert task.succeeded()
  task._abs_sums['handlebar_error'] = 0.07 * task.steps
  assert not task.succeeded()


@pytest.mark.parametrize('override,message', [
    ('task.success.tracking.handlebar=abc',
     "task.success.tracking.handlebar='abc': must be a number >= 0"),
    ('task.success.tracking.handlebar=-0.5',
     'task.success.tracking.handlebar=-0.5: must be a number >= 0'),
    ('task.success.max_mean_abs.handlebar_error=null',
     'task.success.max_mean_abs.handlebar_error=null: must be a number >= 0'),
    ('+task.success.tracking.steer=0.5',
     "success.tracking: unknown command(s) ['steer']"),
])
def test_bad_success_bounds_fail_at_config_time(override, message):
  with pytest.raises(ValueError) as e:
    _build(override)
  assert message in str(e.value)
