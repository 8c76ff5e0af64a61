"""Table 2: every action's mapping from [-1, 1], clipping and target bounds.

Each test drives one action through `BikeTask.before_step` (the path of
every control step) and reads the rider's `Targets`: a rate action moves its
target by (physical value) x control period, a target action sets it.
"""

import math
import pathlib
import re

import numpy as np
import pytest

from bikestunts.framework import config as config_lib
from bikestunts.framework.rider import scripted
from bikestunts.tasks import actions as actions_lib
from bikestunts.tasks import base

DT = 0.01
FRONT_BRAKE = {bike: config_lib.load_config('bike', bike)['brake_torque']
               ['front'] for bike in ('road', 'high_wheeler')}
# Table 2 in our names (docs/mdp.md): name -> (unit, low, high, kind, target
# field, index); high None: the bike's front brake limit.
TABLE_2 = {
    'steer_rate': ('rad/s', -3.0, 3.0, 'rate', 'handlebar', None),
    'rear_accel': ('m/s²', -4.0, 4.0, 'rate', 'wheel_speed', None),
    'front_accel': ('m/s²', -4.0, 4.0, 'rate', 'wheel_speed', None),
    'front_brake': ('N m', 0.0, None, 'set', 'front_brake', None),
    'pelvis_forward_rate': ('m/s', -1.0, 1.0, 'rate', 'pelvis', 0),
    'pelvis_left_rate': ('m/s', -1.0, 1.0, 'rate', 'pelvis', 1),
    'pelvis_up_rate': ('m/s', -1.0, 1.0, 'rate', 'pelvis', 2),
    'torso_sagittal_rate': ('rad/s', -3.0, 3.0, 'rate', 'torso', 0),
    'torso_coronal_rate': ('rad/s', -3.0, 3.0, 'rate', 'torso', 1),
    'torso_transverse_rate': ('rad/s', -3.0, 3.0, 'rate', 'torso', 2),
    'pelvis_forward_target': ('m', -0.15, 0.15, 'set', 'pelvis', 0),
    'pelvis_left_target': ('m', -0.15, 0.15, 'set', 'pelvis', 1),
    'pelvis_up_target': ('m', -0.15, 0.15, 'set', 'pelvis', 2),
    'torso_sagittal_target': ('rad', -0.6, 0.6, 'set', 'torso', 0),
}
RATES = [n for n, row in TABLE_2.items() if row[3] == 'rate']
SETS = [n for n, row in TABLE_2.items() if row[3] == 'set']
# Bounds of the integrated targets (docs/mdp.md; the wheel speed's from
# actions.WHEEL_SPEED_LIMIT: no pedalling backwards, 12 m/s at most).
BOUNDS = {'handlebar': (-1.0, 1.0), 'wheel_speed': (0.0, 12.0),
          'pelvis': (-0.2, 0.2), 'torso': (-0.7, 0.7)}
DOCS = pathlib.Path(__file__).parents[1] / 'docs' / 'mdp.md'


def _bike(name):
  return 'high_wheeler' if name == 'front_accel' else 'road'


def _high(name):
  high = TABLE_2[name][2]
  return FRONT_BRAKE[_bike(name)] if high is None else high


def _physical(name, u):
  """Table 2's value at normalized u: -1 low, 0 midpoint, +1 high."""
  low, high = TABLE_2[name][1], _high(name)
  return {-1.0: low, -0.5: (3 * low + high) / 4, 0.0: (low + high) / 2,
          0.5: (low + 3 * high) / 4, 1.0: high}[u]


@pytest.fixture(scope='module')
def scenes():
  return {bike: scripted.make_physics(bike) for bike in ('road',
                                                          'high_wheeler')}


def _task(scenes, name):
  physics = scenes[_bike(name)]
  spec = base.TaskSpec(
      name='one_action', states=['roll'], actions=[name],
      reward=[{'term': 'upright'}], control_dt=DT,
      initial=base.Initial(speed=4.0, speed_noise=0.0, roll_noise=0.0,
                           roll_rate_noise=0.0))
  task = base.BikeTask(spec, random=0)
  task.check(physics)
  task.initialize_episode(physics)
  return task, physics


def _start(task):
  """Known targets, away from every bound."""
  task.targets = actions_lib.Targets(handlebar=0.1, wheel_speed=6.0,
                                     front_brake=0.0,
                                     pelvis=[0.01, -0.02, 0.03],
                                     torso=[0.1, -0.05, 0.02])


def _target(task, name):
  _, _, _, _, field, index = TABLE_2[name]
  value = getattr(task.targets, field)
  return float(value if index is None else value[index])


def _all_targets(task):
  t = task.targets
  return [t.handlebar, t.wheel_speed, t.front_brake, t.rear_brake,
          *t.pelvis, *t.torso, t.seated]


def _effect(task, physics, name, u):
  """Physical value that one step of normalized action u applied."""
  _start(task)
  before = _target(task, name)
  task.before_step(np.array([u]), physics)
  after = _target(task, name)
  return (after - before) / DT if TABLE_2[name][3] == 'rate' else after


def test_table_2_has_every_action_with_its_unit_and_range():
  assert {n: (a.unit, a.low, a.high)
          for n, a in actions_lib.ACTIONS.items()} == {
              n: row[:3] for n, row in TABLE_2.items()}


def test_docs_table_lists_each_range():
  rows = dict(re.findall(r'^\| `(\w+)` \| .+? \| .+? \| \[(.+?)\] .+? \| .+ \|$',
                         DOCS.read_text(), re.M))
  for name, (_, low, high, *_) in TABLE_2.items():
    documented = rows[name].split(', ')
    assert float(documented[0]) == low
    assert documented[1] == ('brake limit' if high is None else f'{high:g}')


@pytest.mark.parametrize('name', list(TABLE_2))
def test_normalized_action_maps_linearly_onto_its_range(scenes, name):
  task, physics = _task(scenes, name)
  for u in (-1.0, -0.5, 0.0, 0.5, 1.0):
    assert _effect(task, physics, name, u) == pytest.approx(
        _physical(name, u), abs=1e-9), u


@pytest.mark.parametrize('name', list(TABLE_2))
def test_out_of_range_inputs_are_clipped(scenes, name):
  task, physics = _task(scenes, name)
  for u, edge in ((1.5, 1.0), (40.0, 1.0), (-1.01, -1.0), (-7.0, -1.0)):
    assert _effect(task, physics, name, u) == pytest.approx(
        _physical(name, edge), abs=1e-9), u


@pytest.mark.parametrize('name', list(TABLE_2))
def test_an_action_moves_only_its_own_target(scenes, name):
  task, physics = _task(scenes, name)
  _start(task)
  before = _all_targets(task)
  task.before_step(np.array([1.0]), physics)
  changed = [k for k, (a, b) in enumerate(zip(before, _all_targets(task)))
             if a != b]
  field, index = TABLE_2[name][4:]
  slot = {'handlebar': 0, 'wheel_speed': 1, 'front_brake': 2,
          'pelvis': 4, 'torso': 7}[field] + (index or 0)
  assert changed == [slot]


@pytest.mark.parametrize('name', RATES)
def test_integrated_target_stays_within_its_bounds(scenes, name):
  task, physics = _task(scenes, name)
  low, high = BOUNDS[TABLE_2[name][4]]
  step = TABLE_2[name][2] * DT  # at full input
  steps = math.ceil(2 * (high - low) / step)
  _start(task)
  for u, bound in ((1.0, high), (-1.0, low)):
    previous = _target(task, name)
    for _ in range(steps):
      task.before_step(np.array([u]), physics)
      value = _target(task, name)
      assert low <= value <= high
      assert (value - previous) * u >= 0  # moves the commanded way
      previous = value
    assert value == pytest.approx(bound, abs=1e-12)
  # Held at the bound, not wound up past it: one step back moves it at once.
  task.before_step(np.array([1.0]), physics)
  assert _target(task, name) == pytest.approx(low + step, abs=1e-12)


@pytest.mark.parametrize('name', RATES)
def test_rate_action_integrates_over_control_steps(scenes, name):
  task, physics = _task(scenes, name)
  _start(task)
  start = _target(task, name)
  for _ in range(3):
    task.before_step(np.array([0.5]), physics)
  assert _target(task, name) == pytest.approx(
      start + 3 * _physical(name, 0.5) * DT, abs=1e-12)


@pytest.mark.parametrize('name', SETS)
def test_target_action_sets_without_accumulating(scenes, name):
  task, physics = _task(scenes, name)
  _start(task)
  for _ in range(3):
    task.before_step(np.array([0.5]), physics)
  assert _target(task, name) == pytest.approx(_physical(name, 0.5),
                                              abs=1e-12)
  task.before_step(np.array([-1.0]), physics)
  assert _target(task, name) == pytest.approx(_physical(name, -1.0),
                                              abs=1e-12)


@pytest.mark.parametrize('u', [-1.0, -0.5, 0.0, 0.5, 1.0, 3.0])
def test_front_brake_torque_reaches_the_front_wheel(scenes, u):
  """The asymmetric range [0, limit]: -1 releases, 0 is half the limit."""
  task, physics = _task(scenes, 'front_brake')
  task.before_step(np.array([u]), physics)
  friction = physics.named.model.dof_frictionloss['bike/front_wheel']
  expected = FRONT_BRAKE['road'] * (min(u, 1.0) + 1.0) / 2
  assert friction == pytest.approx(expected, abs=1e-9)
  assert physics.brake_limit('front') == FRONT_BRAKE['road'] == 150.0


def test_wheel_speed_min_lets_the_rider_pedal_backward():
  """task.rider.wheel_speed_min (< 0) lowers the wheel-speed target's
  bound (the unicycle's start from rest pedals backward); the default
  stays 0 (test_integrated_target_stays_within_its_bounds)."""
  physics = scripted.make_physics('unicycle')
  spec = base.TaskSpec.from_config(dict(
      name='pedal_back', states=['rear_wheel_speed'], actions=['rear_accel'],
      reward=[{'term': 'upright'}], control_dt=DT,
      rider={'wheel_speed_min': -0.5},
      initial={'speed': 0.0, 'speed_noise': 0.0, 'roll_noise': 0.0,
               'roll_rate_noise': 0.0}))
  task = base.BikeTask(spec, random=0)
  task.check(physics)
  task.initialize_episode(physics)
  assert task.targets.wheel_speed == 0.0
  for _ in range(30):  # -4 m/s² for 0.3 s: -1.2 m/s, held at -0.5
    task.before_step(np.array([-1.0]), physics)
    physics.step(task.control.substeps)
    task.after_step(physics)
  assert task.targets.wheel_speed == pytest.approx(-0.5, abs=1e-12)
  assert physics.rear_wheel_speed() < -0.1  # the wheel rolls backward


def test_a_task_can_widen_an_actions_range(scenes):
  """task.action_ranges replaces an action's physical range: the pelvis
  rate's +1 becomes 2.5 m/s (0.025 m in a control step), -1 -2 m/s, the
  midpoint 0.25 m/s."""
  physics = scenes['road']
  spec = base.TaskSpec.from_config(dict(
      name='fast_pelvis', states=['roll'], actions=['pelvis_up_rate'],
      reward=[{'term': 'upright'}], control_dt=DT,
      action_ranges={'pelvis_up_rate': [-2.0, 2.5]},
      initial=dict(speed=4.0, speed_noise=0.0, roll_noise=0.0,
                   roll_rate_noise=0.0)))
  task = base.BikeTask(spec, random=0)
  task.check(physics)
  task.initialize_episode(physics)
  for u, rate in ((1.0, 2.5), (-1.0, -2.0), (0.0, 0.25)):
    assert _effect(task, physics, 'pelvis_up_rate', u) == pytest.approx(
        rate, abs=1e-9), u
  assert actions_lib.ACTIONS['pelvis_up_rate'].high == 1.0  # unchanged


@pytest.mark.parametrize('ranges, message', [
    ({'steer_rate': [-2, 2]}, r"task.action_ranges: \['steer_rate'\] not "
     r"among the task's actions \['pelvis_up_rate'\]"),
    ({'pelvis_up_rate': [2, -2]}, r'task.action_ranges.pelvis_up_rate=\[2, '
     r'-2\]: must be \[low, high\], two numbers with low < high \(m/s; the '
     r'default: \[-1, 1\]\)'),
    ({'pelvis_up_rate': 3}, r'pelvis_up_rate=3: must be \[low, high\]'),
])
def test_a_bad_action_range_fails_at_config_time(ranges, message):
  with pytest.raises(config_lib.ConfigError, match=message):
    base.TaskSpec.from_config(dict(
        name='bad', states=['roll'], actions=['pelvis_up_rate'],
        reward=[{'term': 'upright'}], action_ranges=ranges))


def test_a_pelvis_or_torso_that_is_not_three_numbers_fails_at_config_time():
  with pytest.raises(ValueError, match=r"task 'bad'\.rider\.pelvis=\[0\.1\]: "
                     r'must be three numbers'):
    base.TaskSpec.from_config(dict(
        name='bad', states=['roll'], actions=['pelvis_up_rate'],
        reward=[{'term': 'upright'}], rider={'pelvis': [0.1]}))
  with pytest.raises(config_lib.ConfigError,
                     match=r'start\.torso=.*must be three numbers'):
    base.TaskSpec.from_config(dict(
        name='bad', states=['roll'], actions=['pelvis_up_rate'],
        reward=[{'term': 'upright'}],
        phases=[{'name': 'p', 'start': {'torso': [0, 1]}}]))
