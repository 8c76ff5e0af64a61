"""Termination and outcome: each fall branch, the horizon, divergence (NaN and
each watched MuJoCo warning), the episode's return and upright time, and
`succeeded()` on both sides of each criterion.

States are posed (qpos written, `physics.forward()`) and measured with
`after_step`; whole episodes run through `rollout.run_episode` with policies
that knock the cycle over or corrupt the simulation at a known step.
"""

import dataclasses
import math

import mujoco
import numpy as np
import pytest
from hydra import compose, initialize_config_module

from bikestunts.framework import config as config_lib
from bikestunts.framework.rider import model as rider_lib
from bikestunts.tasks import base
from bikestunts.tasks import rollout

DOCUMENTED = {'max_roll': 0.8, 'max_pitch': 1.2, 'ground_contact': True}
TASKS = config_lib.config_names('task')
WATCHED = ['mjWARN_BADQACC', 'mjWARN_BADQPOS', 'mjWARN_BADQVEL']
DT = 0.01


def _quat(axis, angle):
  return np.concatenate([[math.cos(angle / 2)],
                         math.sin(angle / 2) * np.asarray(axis, float)])


def _pose(physics, roll=0.0, pitch=0.0, z=0.0):
  """The cycle at height z, leaning `roll` (> 0 right) and pitched `pitch`
  (> 0 nose up), the rider in the default pose on it, at rest."""
  root = physics.root_qpos()
  root[:3] = (0.0, 0.0, z)
  out = np.empty(4)
  mujoco.mju_mulQuat(out, _quat((0, -1, 0), pitch), _quat((1, 0, 0), roll))
  root[3:] = out
  physics.data.qvel[:] = 0.0
  physics.forward()
  rider_lib.set_pose(physics, physics.scene.rider_pose,
                     crank=physics.crank_angle())


@pytest.fixture(scope='module')
def configs():
  """Every task's composed train config."""
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    return {name: compose('train', overrides=[f'task={name}'])
            for name in TASKS}


@pytest.fixture(scope='module')
def balance(configs):
  """balance_steer as configured (its termination comes from the config)."""
  return rollout.build(configs['balance_steer'])


def _task(balance, **changes):
  """A fresh episode of balance_steer with these spec changes."""
  configured, physics = balance
  spec = dataclasses.replace(configured.spec, **changes)
  task = base.BikeTask(spec, random=0)
  task.initialize_episode(physics)
  return task, physics


def _contacts(physics, prefix):
  """Contacts between the world and geoms of bodies named `prefix`..."""
  m, d = physics.model, physics.data.ptr
  out = []
  for g1, g2 in d.contact.geom[:d.ncon]:
    for a, b in ((g1, g2), (g2, g1)):
      if m.geom_bodyid[a] == 0 and m.id2name(m.geom_bodyid[b],
                                             'body').startswith(prefix):
        out.append(m.id2name(b, 'geom'))
  return out


# ---- configuration ----------------------------------------------------------
@pytest.mark.parametrize('name', TASKS)
def test_every_task_terminates_as_documented(configs, name):
  spec = base.TaskSpec.from_config(configs[name].task)
  assert dataclasses.asdict(spec.termination) == DOCUMENTED


def test_composed_task_has_the_documented_limits(balance):
  task, _ = balance
  assert dataclasses.asdict(task.spec.termination) == DOCUMENTED


# ---- falls ------------------------------------------------------------------
def _check_fall(task, physics, fallen):
  task.after_step(physics)
  assert not task.diverged
  assert task.fallen is fallen
  assert task.get_termination(physics) == (0.0 if fallen else None)
  reward = task.get_reward(physics)
  assert reward == 0.0 if fallen else reward >= 1.0


@pytest.mark.parametrize('roll,fallen', [(0.79, False), (0.81, True),
                                         (-0.79, False), (-0.81, True)])
def test_roll_limit(balance, roll, fallen):
  task, physics = _task(balance)
  _pose(physics, roll=roll, z=1.0)  # in the air: no contact
  _check_fall(task, physics, fallen)


@pytest.mark.parametrize('pitch,fallen', [(1.19, False), (1.21, True),
                                          (-1.19, False), (-1.21, True)])
def test_pitch_limit(balance, pitch, fallen):
  task, physics = _task(balance)
  _pose(physics, pitch=pitch, z=1.0)
  _check_fall(task, physics, fallen)


@pytest.mark.parametrize('termination,roll,pitch,fallen', [
    (base.Termination(max_roll=0.3), 0.29, 0.0, False),
    (base.Termination(max_roll=0.3), -0.31, 0.0, True),
    (base.Termination(max_pitch=0.5), 0.0, 0.49, False),
    (base.Termination(max_pitch=0.5), 0.0, -0.51, True),
    (base.Termination(max_pitch=None), 0.0, 1.5, False),  # no pitch limit
])
def test_limits_come_from_the_spec(balance, termination, roll, pitch, fallen):
  task, physics = _task(balance, termination=termination)
  _pose(physics, roll=roll, pitch=pitch, z=1.0)
  _check_fall(task, physics, fallen)


def test_tires_on_the_ground_are_no_fall(balance):
  task, physics = _task(balance)
  _pose(physics)
  assert _contacts(physics, 'bike/') and not _contacts(physics, 'rider/')
  assert set(_contacts(physics, 'bike/')) == {'bike/rear_wheel_tire',
                                              'bike/front_wheel_tire'}
  _check_fall(task, physics, False)


def _bike_part_down(physics):
  _pose(physics, roll=0.6)  # below the roll limit, but lying down
  physics.root_qpos()[2] -= 0.3  # the cycle only: the rider stays up
  physics.forward()
  assert not _contacts(physics, 'rider/')
  parts = set(_contacts(physics, 'bike/'))
  assert parts - {'bike/rear_wheel_tire', 'bike/front_wheel_tire'}, parts


def _rider_down(physics):
  _pose(physics)
  adr = physics.model.jnt_qposadr[rider_lib.root_joint_id(physics)]
  physics.data.qpos[adr + 2] -= 0.6  # the rider only, through the ground
  physics.forward()
  assert _contacts(physics, 'rider/')


@pytest.mark.parametrize('put_down', [_bike_part_down, _rider_down])
@pytest.mark.parametrize('ground_contact', [True, False])
def test_anything_but_a_tire_on_the_ground_is_a_fall(balance, put_down,
                                                     ground_contact):
  task, physics = _task(balance, termination=base.Termination(
      ground_contact=ground_contact))
  put_down(physics)
  _check_fall(task, physics, ground_contact)


# ---- horizon and divergence -------------------------------------------------
def test_horizon_ends_the_episode_without_a_failure(balance):
  task, physics = _task(balance, horizon=5)
  for step in range(1, 6):
    task.after_step(physics)
    assert task.get_reward(physics) >= 1.0
    assert task.get_termination(physics) == (1.0 if step == 5 else None)
  assert not task.fallen and not task.diverged


@pytest.mark.parametrize('field,index,bad', [
    ('qpos', 0, math.nan), ('qpos', 5, math.inf), ('qvel', 0, math.nan),
    ('qvel', -1, -math.inf)])
def test_non_finite_state_is_a_divergence(balance, field, index, bad):
  task, physics = _task(balance)
  getattr(physics.data, field)[index] = bad
  task.after_step(physics)
  assert task.diverged
  assert task.get_termination(physics) == 0.0
  assert task.get_reward(physics) == 0.0
  assert not task.succeeded()


@pytest.mark.parametrize('warning', WATCHED)
def test_each_watched_mujoco_warning_is_a_divergence(balance, warning):
  task, physics = _task(balance)
  physics.data.warning[getattr(mujoco.mjtWarning, warning)].number = 1
  task.after_step(physics)
  assert task.diverged and task.get_termination(physics) == 0.0
  # A new episode starts from a reset: the old warning does not count.
  task.initialize_episode(physics)
  task.after_step(physics)
  assert not task.diverged and task.get_termination(physics) is None


@pytest.mark.parametrize('seed', [0, 1])
def test_contact_view_lists_the_contacts_mujoco_lists(balance, seed):
  """BikePhysics.contact_geoms reads a view of MuJoCo's contact buffer made
  once per episode; over whole episodes, through resets and falls (a fixed
  steer rate tips the bike over), it lists what `data.contact` lists."""
  task, physics = _task(balance, horizon=300)
  d = physics.data.ptr
  counts = set()
  for episode in range(2):
    task._random = np.random.RandomState(seed + 10 * episode)
    task.initialize_episode(physics)
    for _ in range(300):
      task.before_step(np.array([0.3]), physics)
      task.control.advance()
      task.after_step(physics)
      assert physics.contact_geoms() == d.contact.geom[:d.ncon].tolist()
      counts.add(d.ncon)
      if task.get_termination(physics) is not None:
        break
  assert len(counts) >= 2  # the contacts came and went


def test_advance_raises_on_a_warning_raised_since_the_last_step(balance):
  """RiderControl.advance checks the warning counters against the last
  step's (not a copy made each call): a warning raised since then is an
  invalid state, one counted before the last reset is not, and after the
  counters fall back to 0 (a physics reset) the next warning still counts."""
  from dm_control.rl import control  # pylint: disable=g-import-not-at-top
  task, physics = _task(balance)
  warning = physics.data.warning[mujoco.mjtWarning.mjWARN_CONTACTFULL]
  task.control.advance()
  warning.number = 1
  with pytest.raises(control.PhysicsError, match='mjWARN_CONTACTFULL'):
    task.control.advance()
  task.control.advance()  # already reported: not new
  warning.number = 2
  task.control.reset()  # a hand-made state: what came before does not count
  task.control.advance()
  warning.number = 0  # the counters are reset, then one warning is raised
  task.control.advance()
  warning.number = 1
  with pytest.raises(control.PhysicsError, match='mjWARN_CONTACTFULL'):
    task.control.advance()


class _Scripted:
  """Steers straight; at control step `at` calls `event(physics)`."""

  def __init__(self, physics, at, event):
    self.physics, self.at, self.event = physics, at, event

  def act(self, t, obs):
    if round(t / DT) == self.at:
      self.event(self.physics)
    return np.zeros(1)


def _nan_velocity(physics):
  physics.data.qvel[0] = math.nan


def _nan_position(physics):
  physics.data.qpos[2] = math.nan


def _nan_force(physics):
  physics.named.data.xfrc_applied['bike/frame'] = math.nan


CORRUPT = [_nan_velocity, _nan_position, _nan_force]


@pytest.mark.filterwarnings('ignore:The .warn. function:DeprecationWarning')
@pytest.mark.parametrize('corrupt', CORRUPT)
def test_diverged_episode_returns_failed_return(balance, corrupt):
  """MuJoCo resets a NaN simulation and warns; the task sees the warning and
  the episode ends there with the task's failed_return instead of the
  rewards collected so far. (With dm_control's physics errors suppressed:
  see the xfail below.)"""
  task, physics = _task(balance, horizon=50, failed_return=-5.0)
  with physics.suppress_physics_errors():
    episode = rollout.run_episode(task, physics,
                                  _Scripted(physics, 7, corrupt), seed=0)
  assert episode.diverged and not episode.fallen and not episode.success
  assert episode.steps == 8  # the 8th control step diverged
  assert episode.ret == -5.0
  assert episode.upright_s == pytest.approx(7 * DT)
  assert sum(episode.reward_terms.values()) > 7  # what it would have had


@pytest.mark.parametrize('corrupt', CORRUPT)
def test_diverged_episode_returns_failed_return_as_the_search_runs_it(
    balance, corrupt):
  """Without suppression, dm_control raises PhysicsError inside the
  control step; run_episode ends the episode there as diverged, with the
  task's failed_return, the same as the suppressed path above."""
  task, physics = _task(balance, horizon=50, failed_return=-5.0)
  episode = rollout.run_episode(task, physics, _Scripted(physics, 7, corrupt),
                                seed=0)
  assert episode.diverged and not episode.fallen and not episode.success
  assert episode.ret == -5.0
  assert episode.steps == 8 and episode.upright_s == pytest.approx(7 * DT)


def _knock_over(physics):
  _pose(physics, roll=1.2, z=0.3)


def test_fall_ends_the_episode_with_the_rewards_before_it(balance):
  task, physics = _task(balance, horizon=50, reward=[{'term': 'upright'}])
  episode = rollout.run_episode(task, physics,
                                _Scripted(physics, 9, _knock_over), seed=0)
  assert episode.fallen and not episode.diverged and not episode.success
  assert episode.steps == 10  # fell during the 10th control step
  assert episode.ret == 9.0  # 1 per upright step, 0 for the fallen one
  assert episode.upright_s == pytest.approx(9 * DT)


def test_upright_for_the_whole_horizon(balance):
  task, physics = _task(balance, horizon=20, reward=[{'term': 'upright'}],
                        success=base.Success())
  episode = rollout.run_episode(task, physics,
                                _Scripted(physics, -1, None), seed=0)
  assert not episode.fallen and not episode.diverged and episode.success
  assert episode.steps == 20 and episode.ret == 20.0
  assert episode.upright_s == pytest.approx(20 * DT)


# ---- success ----------------------------------------------------------------
def _steps(task, physics, count, steer=None):
  for _ in range(count):
    if steer is not None:
      physics.named.data.qpos['bike/steer'] = steer
      physics.forward()
    task.after_step(physics)
    assert not task.fallen and not task.diverged


@pytest.mark.parametrize('upright_steps,needed', [(None, 5), (3, 3)])
def test_success_needs_the_upright_steps(balance, upright_steps, needed):
  task, physics = _task(balance, horizon=5, success=base.Success(
      upright_steps=upright_steps))
  _steps(task, physics, needed - 1)
  assert not task.succeeded()
  _steps(task, physics, 1)
  assert task.succeeded()


@pytest.mark.parametrize('fail', ['fall', 'diverge'])
def test_no_success_after_a_fall_or_divergence(balance, fail):
  task, physics = _task(balance, horizon=5, success=base.Success())
  _steps(task, physics, 4)
  if fail == 'fall':
    _pose(physics, roll=1.2, z=1.0)
  else:
    physics.data.qvel[0] = math.nan
  task.after_step(physics)
  assert task.steps == 5 and (task.fallen or task.diverged)
  assert not task.succeeded()


@pytest.mark.parametrize('bound,success', [(0.0626, True), (0.0625, True),
                                           (0.0624, False)])
def test_success_bounds_the_episode_mean_of_a_state(balance, bound, success):
  """|handlebar| 0.125 rad for 2 of 4 steps: a mean of 0.0625 rad (at most
  the bound passes)."""
  task, physics = _task(balance, horizon=4, success=base.Success(
      max_mean_abs={'handlebar': bound}))
  _steps(task, physics, 2, steer=-0.125)
  _steps(task, physics, 2, steer=0.0)
  assert task.mean_abs()['handlebar'] == 0.0625
  assert task.succeeded() is success


@pytest.mark.parametrize('command,steer,bound,ratio,success', [
    (0.25, 0.125, 0.51, 0.5, True),   # error 0.125 of a 0.25 command
    (0.25, 0.125, 0.5, 0.5, True),    # at most the bound passes
    (0.25, 0.125, 0.49, 0.5, False),
    (-0.2, -0.2, 0.0, 0.0, True),     # perfect tracking
    (0.0, 0.0, 0.0, 0.0, True),       # no command, no error
    (0.0, 0.05, 0.1, 0.0, True),      # no command: nothing to track
])
def test_success_bounds_the_command_tracking_ratio(balance, command, steer,
                                                   bound, ratio, success):
  task, physics = _task(balance, horizon=4,
                        commands={'handlebar': base.Schedule(value=command)},
                        success=base.Success(tracking={'handlebar': bound}))
  _steps(task, physics, 4, steer=steer)
  assert task.tracking_ratios()['handlebar'] == ratio
  assert task.succeeded() is success
