"""User command schedules (`tasks.base.Schedule`): values in range, hold
times, the start, and what the task's desired value is at each time."""

import numpy as np
import pytest

from bikestunts.tasks import base


def test_constant_holds_its_value():
  assert base.Schedule(value=0.3).sample(np.random.RandomState(0), 10.0) == [
      (0.0, 0.3)]


@pytest.mark.parametrize('seed', range(5))
def test_piecewise_values_holds_and_start(seed):
  s = base.Schedule(kind='piecewise', value=0.05, low=-0.2, high=0.1,
                    hold=(2.0, 4.0), start=1.5)
  segments = s.sample(np.random.RandomState(seed), 30.0)
  assert segments[0] == (0.0, 0.05)  # the start value until `start`
  assert segments[1][0] == 1.5
  times = [t for t, _ in segments]
  holds = np.diff(times[1:])
  assert ((holds >= 2.0) & (holds <= 4.0)).all()
  assert times[-1] < 30.0 <= times[-1] + 4.0  # covers the horizon
  values = [v for _, v in segments[1:]]
  assert all(-0.2 <= v <= 0.1 for v in values)
  assert len(set(values)) == len(values)  # drawn, not repeated


def test_same_seed_same_schedule_other_seed_another():
  s = base.Schedule(kind='piecewise', low=-0.2, high=0.2)
  a = s.sample(np.random.RandomState(4), 10.0)
  assert a == s.sample(np.random.RandomState(4), 10.0)
  assert a != s.sample(np.random.RandomState(5), 10.0)


def test_piecewise_that_starts_after_the_horizon_is_its_start_value():
  s = base.Schedule(kind='piecewise', value=0.1, low=-1, high=1, start=5.0)
  assert s.sample(np.random.RandomState(0), 4.0) == [(0.0, 0.1)]


def test_unknown_kind_is_refused():
  with pytest.raises(ValueError, match="'constant', 'piecewise', 'ramp'"):
    base.Schedule(kind='sine').sample(np.random.RandomState(0), 1.0)


def test_ramp_rises_in_a_straight_line_after_its_start_then_holds():
  s = base.Schedule(kind='ramp', value=0.0, high=2.0, start=0.5, ramp=1.0)
  segments = s.sample(np.random.RandomState(0), 10.0)
  assert segments[0] == (0.0, 0.0)
  assert len(segments) == 1 + 20  # steps of 0.05 s
  assert segments[1] == pytest.approx((0.55, 0.1))
  assert segments[10] == pytest.approx((1.0, 1.0))  # halfway
  assert segments[-1] == pytest.approx((1.5, 2.0))  # then held
  times, values = zip(*segments)
  assert np.all(np.diff(times) > 0) and np.all(np.diff(values) > 0)


def test_a_ramp_without_a_duration_is_refused_at_config_time():
  from bikestunts.framework import config as config_lib  # pylint: disable=import-outside-toplevel
  from hydra import compose, initialize_config_module  # pylint: disable=import-outside-toplevel
  from omegaconf import OmegaConf  # pylint: disable=import-outside-toplevel
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=['task=unicycle',
                                      'task.commands.rear_wheel_speed.kind=ramp'])
  with pytest.raises(config_lib.ConfigError, match='ramp=0.*seconds > 0'):
    base.TaskSpec.from_config(OmegaConf.to_container(cfg, resolve=True)['task'])


def test_the_task_commands_follow_the_drawn_schedule():
  """During an episode the desired handlebar angle is the value of the
  last segment that has started."""
  from hydra import compose, initialize_config_module  # pylint: disable=import-outside-toplevel
  from omegaconf import OmegaConf  # pylint: disable=import-outside-toplevel
  from bikestunts.tasks import rollout  # pylint: disable=import-outside-toplevel
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=[
        'task.commands.handlebar.hold=[0.1,0.2]',
        'task.commands.handlebar.start=0.05'])
  task, physics = rollout.build(OmegaConf.to_container(cfg, resolve=True))
  task._random = np.random.RandomState(2)
  task.initialize_episode(physics)
  segments = task._schedules['handlebar']
  seen = set()
  for _ in range(60):
    task.before_step(np.zeros(1), physics)
    task.control.advance()
    task.after_step(physics)
    t = task.context.time
    expected = [v for start, v in segments if start <= t + 1e-12][-1]
    assert task.context.desired['handlebar'] == expected
    seen.add(expected)
  assert len(seen) >= 3  # several segments within 0.6 s
