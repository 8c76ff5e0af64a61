"""Episode bookkeeping the other unit tests leave open: the initial-state
distribution D, the control period, the rider's command, the reward's
once-per-step accounting, and error states without a command."""

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework import config as config_lib
from bikestunts.tasks import actions as actions_lib
from bikestunts.tasks import rollout


def _build(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=list(overrides))
  return rollout.build(OmegaConf.to_container(cfg, resolve=True))


def test_initial_states_fill_value_plus_minus_noise():
  """D: speed and lean drawn uniformly from value ± noise, both sides."""
  task, physics = _build('task.initial.speed=4.0',
                         'task.initial.speed_noise=0.5',
                         '+task.initial.roll=0.02',
                         'task.initial.roll_noise=0.03')
  speeds, rolls = [], []
  for seed in range(40):
    task._random = np.random.RandomState(seed)
    task.initialize_episode(physics)
    speeds.append(physics.forward_speed())
    rolls.append(physics.roll())
  speeds, rolls = np.array(speeds), np.array(rolls)
  assert ((speeds > 3.5 - 1e-6) & (speeds < 4.5 + 1e-6)).all()
  assert speeds.min() < 3.6 and speeds.max() > 4.4
  assert ((rolls > -0.01 - 1e-9) & (rolls < 0.05 + 1e-9)).all()
  assert rolls.min() < -0.005 and rolls.max() > 0.045
  assert abs(rolls.mean() - 0.02) < 0.01


def test_one_physics_step_per_control_step_when_they_are_equal():
  task, physics = _build('task.control_dt=0.002', 'sim.timestep=0.002')
  assert rollout.substeps(physics, task) == 1
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  t0 = physics.data.time
  task.control.advance()
  assert physics.data.time - t0 == pytest.approx(0.002)


def test_the_default_control_step_is_three_physics_steps():
  task, physics = _build()
  assert rollout.substeps(physics, task) == 3
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  t0 = physics.data.time
  task.control.advance()
  assert physics.data.time - t0 == pytest.approx(0.01, abs=1e-12)


def test_the_suggested_control_dt_is_accepted():
  """The suggestion in the message is printed precisely enough to pass."""
  with pytest.raises(config_lib.ConfigError) as e:
    rollout.check_control_dt(0.002, 1 / 300)
  suggested = float(str(e.value).rsplit('task.control_dt=', 1)[1])
  assert rollout.check_control_dt(suggested, 1 / 300) == 1


@pytest.mark.parametrize('control_dt,timestep,message', [
    (0.003, 0.002, 'task.control_dt=0.003 is 1.5 physics steps of '
     'sim.timestep=0.002; it must be a whole number of them, e.g. '
     'task.control_dt=0.002 or task.control_dt=0.004'),
    (0.001, 0.002, 'e.g. task.control_dt=0.002'),
    (0.0100001, 0.002, 'task.control_dt=0.0100001 is 5.00005'),
])
def test_control_dt_must_be_whole_timesteps(control_dt, timestep, message):
  with pytest.raises(config_lib.ConfigError) as e:
    rollout.check_control_dt(control_dt, timestep)
  assert message in str(e.value)
  assert str(e.value).count(' or ') <= 1


def test_whole_timesteps_pass_and_bad_timesteps_name_their_key():
  assert rollout.check_control_dt(0.002, 0.002) == 1
  assert rollout.check_control_dt(0.01, 0.002) == 5
  assert rollout.check_control_dt(0.03, 0.0005) == 60
  with pytest.raises(config_lib.ConfigError, match=r'^sim\.timestep=0.0:'):
    rollout.check_control_dt(0.01, 0.0)
  with pytest.raises(config_lib.ConfigError, match=r'^task\.control_dt=-1:'):
    rollout.check_control_dt(-1, 0.002)


def test_targets_become_the_riders_command():
  t = actions_lib.Targets(handlebar=0.1, wheel_speed=3.0, front_brake=5.0,
                          rear_brake=7.0, pelvis=[0.01, 0.02, 0.03],
                          torso=[0.1, 0.2, 0.3], seated=False)
  c = t.command()
  assert (c.handlebar, c.wheel_speed, c.front_brake, c.rear_brake) == (
      0.1, 3.0, 5.0, 7.0)
  assert tuple(c.pelvis) == (0.01, 0.02, 0.03)
  assert tuple(c.torso) == (0.1, 0.2, 0.3)
  assert c.seated is False


def test_reward_counts_once_per_step():
  """A second get_reward in the same control step returns the same value
  and does not add to the term sums."""
  task, physics = _build('task.horizon=5')
  task._random = np.random.RandomState(1)
  task.initialize_episode(physics)
  task.before_step(np.zeros(1), physics)
  task.control.advance()
  task.after_step(physics)
  first = task.get_reward(physics)
  assert task.get_reward(physics) == first
  assert sum(task.reward_terms().values()) == pytest.approx(first)


def test_error_states_without_a_command_are_the_state_itself():
  """With no command given, the desired value is 0: handlebar_error equals
  the handlebar angle, and tracking sees a zero command."""
  # (An override `task.commands={}` would merge into balance_steer's
  # schedule and keep it: replace the node in the composed config.)
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = OmegaConf.to_container(compose('train'), resolve=True)
  cfg['task']['commands'] = {}
  task, physics = rollout.build(cfg)
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  assert task.context.desired == {}
  physics.named.data.qpos['bike/steer'] = 0.07
  physics.forward()
  task.after_step(physics)
  assert task._values['handlebar_error'] == pytest.approx(0.07)
  assert task._abs_commands['handlebar'] == 0.0


@pytest.mark.parametrize('task_name,terrain,pitch,up,down', [
    ('wheelie', 'flat', 0.3, 'front_wheel', 'rear_wheel'),
    ('endo_balance', 'flat', -0.25, 'rear_wheel', 'front_wheel'),
    ('endo_balance', 'slope', -0.25, 'rear_wheel', 'front_wheel'),
])
def test_a_start_pitch_lifts_one_wheel(task_name, terrain, pitch, up, down):
  """initial.pitch tilts the cycle about the grounded wheel's axle: that
  tire stays on the ground, the other rises by wheelbase · sin|pitch|
  (about), and the pitch state reads the tilt plus the slope."""
  task, physics = _build(f'task={task_name}', f'terrain={terrain}',
                         f'+task.initial.pitch={pitch}',
                         '+task.initial.pitch_noise=0.05')
  slope = -np.radians(2.5) if terrain == 'slope' else 0.0
  pitches = []
  for seed in range(12):
    task._random = np.random.RandomState(seed)
    task.initialize_episode(physics)
    tilt = physics.pitch() - slope
    pitches.append(tilt)
    assert abs(physics.tire_height(down)) < 0.002
    hubs = [physics.named.data.xpos['bike/' + w] for w in
            ('rear_wheel', 'front_wheel')]
    wheelbase = np.linalg.norm(hubs[1] - hubs[0])
    assert physics.tire_height(up) == pytest.approx(
        wheelbase * np.sin(abs(tilt)), abs=0.03)
    assert task.observation_vector() is not None
  pitches = np.array(pitches)
  assert (abs(pitches - pitch) <= 0.05 + 1e-9).all()
  assert pitches.max() - pitches.min() > 0.05   # the noise is drawn


def test_a_unicycle_start_pitch_leans_about_the_hub():
  """The unicycle leans about its hub (its tire stays on the ground, the
  pitch state reads the lean), and unicycle_start starts at rest at static
  balance: the centre of mass of clown and unicycle over the contact (it
  is 6.9 cm ahead upright), to 1 mm at the nominal lean."""
  def com_ahead(task, physics):
    hub = physics.named.data.xpos['bike/rear_wheel']
    return physics.data.subtree_com[0][0] - hub[0]

  task, physics = _build('task=unicycle', '+task.initial.pitch=0.0')
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  assert com_ahead(task, physics) == pytest.approx(0.069, abs=0.002)
  task, physics = _build('task=unicycle_start', 'task.initial.pitch_noise=0')
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  assert physics.pitch() == pytest.approx(0.0857, abs=1e-6)
  assert abs(com_ahead(task, physics)) < 0.001
  assert abs(physics.tire_height('rear_wheel')) < 0.002
  assert abs(physics.forward_speed()) < 1e-5


def test_an_episode_does_not_depend_on_the_episodes_before_it():
  """The brakes (hinge frictionloss) and the chain's offset are model
  fields: an episode left them set, and the next one's first physics step
  used them (endo_balance's return differed in the 5th digit between a
  process's first episode and the same episode later)."""
  class Brake:
    def act(self, t, obs):
      del t, obs
      return np.array([0.3, 0.3])   # steer rate and front brake

  task, physics = _build('task=endo_balance')
  first = rollout.run_episode(task, physics, Brake(), 123).ret
  assert physics.model.dof_frictionloss.max() > 0   # a brake left on
  again = rollout.run_episode(task, physics, Brake(), 123).ret
  assert again == first
