"""Tasks: specs match Table 3, rewards match hand computation, termination."""

import math
import os

import numpy as np
import pytest
import yaml
from hydra import compose, initialize_config_module

from bikestunts.tasks import actions as actions_lib
from bikestunts.tasks import base as task_lib
from bikestunts.tasks import rewards as rewards_lib
from bikestunts.tasks import rollout
from bikestunts.framework import config as config_lib
from bikestunts.tasks import states as states_lib

# Table 3 of the paper, in our names (docs/mdp.md maps them to symbols).
TABLE_3 = {
    'curb': (['time', 'pitch'], ['rear_accel', 'torso_sagittal_target']),
    'endo_lift': (['time', 'pitch'],
                  ['front_brake', 'pelvis_up_target', 'pelvis_forward_target']),
    'pivot': (['time', 'yaw_rate'],
              ['steer_rate', 'front_brake', 'pelvis_up_target',
               'pelvis_forward_target']),
    'bunny_hop': (['time', 'front_tire_height', 'rear_tire_height'],
                  ['pelvis_up_target', 'pelvis_forward_target']),
    'balance_steer': (['handlebar', 'handlebar_error', 'roll', 'roll_rate'],
                      ['steer_rate']),
    'wheelie': (['roll', 'roll_rate', 'pitch', 'pitch_rate', 'pitch_error',
                 'rear_wheel_speed', 'torso_coronal', 'torso_coronal_rate'],
                ['rear_accel', 'torso_coronal_rate']),
    'endo_balance': (['handlebar', 'roll', 'roll_rate', 'pitch', 'pitch_rate',
                      'pitch_error'], ['steer_rate', 'front_brake']),
    'endo': (['handlebar', 'roll', 'roll_rate', 'pitch', 'pitch_rate',
              'pitch_error'], ['steer_rate', 'front_brake']),  # the same row
    'back_hop': (['roll', 'roll_rate', 'pitch', 'pitch_rate', 'pitch_error',
                  'pelvis_forward', 'pelvis_left', 'pelvis_up'],
                 ['pelvis_forward_rate', 'pelvis_left_rate',
                  'pelvis_up_rate']),
    'high_wheeler': (['pitch', 'pitch_rate', 'pitch_error',
                      'front_wheel_speed_error'], ['front_accel']),
    'unicycle': (['roll', 'roll_rate', 'pitch', 'pitch_rate',
                  'rear_wheel_speed', 'rear_wheel_speed_error',
                  'torso_transverse'], ['rear_accel', 'torso_transverse_rate']),
}
# Where a task's searched policy departs from Table 3, and why (docs/stunts.md).
DEPARTURES = {
    # The spline drives brake and pelvis (with a sideways pelvis shift);
    # frozen feedback controllers on roll and yaw rate steer in every phase.
    'pivot': (['time'], ['front_brake', 'pelvis_up_target',
                         'pelvis_forward_target', 'pelvis_left_target']),
    # The wheelie's lateral lever (the torso's coronal lean) and the front
    # wheel's speed: steering alone did not hold the roll on the front wheel.
    'endo': (['handlebar', 'roll', 'roll_rate', 'pitch', 'pitch_rate',
              'pitch_error', 'front_wheel_speed', 'torso_coronal',
              'torso_coronal_rate'],
             ['steer_rate', 'front_brake', 'torso_coronal_rate']),
}
TASKS = config_lib.config_names('task')


def _cfg(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    return compose('train', overrides=list(overrides))


def test_every_table_3_task_has_a_config():
  assert set(TABLE_3) <= set(TASKS)
  # Table 1's 25 states and our four (the centre of mass), Table 2's 14 actions.
  assert len(states_lib.STATES) == 25 + 4 and len(actions_lib.ACTIONS) == 14


def test_every_task_starts_from_task_base():
  # conf/task_base.yaml holds what the tasks share; it is not a task. A
  # task may start from another task that does (a two-step first step
  # from its stunt).
  assert 'task_base' not in TASKS

  def base(name):
    with open(os.path.join(config_lib.CONF_DIR, 'task', f'{name}.yaml')) as f:
      first = yaml.safe_load(f)['defaults'][0]
    return first if first == '/task_base' else base(
        first[len('/task/'):])

  for name in TASKS:
    assert base(name) == '/task_base', name


@pytest.mark.parametrize('key', ['name', 'states', 'actions', 'reward'])
def test_a_task_must_set_what_task_base_leaves_unset(key):
  cfg = _cfg(f'task.{key}=???')
  with pytest.raises(ValueError,
                     match=rf"missing required key\(s\) \['{key}'\]"):
    task_lib.TaskSpec.from_config(cfg.task)


@pytest.mark.parametrize('name', sorted(TABLE_3))
def test_specs_match_table_3(name):
  task, physics = rollout.build(_cfg(f'task={name}'))
  states, actions = DEPARTURES.get(name, TABLE_3[name])
  assert list(task.spec.states) == states
  assert list(task.spec.actions) == actions
  assert task.action_spec(physics).shape == (len(actions),)
  task.initialize_episode(physics)
  assert list(task.get_observation(physics)) == states


@pytest.mark.parametrize('name', TASKS)
def test_episode_runs_without_nan(name):
  cfg = _cfg(f'task={name}', 'task.horizon=60')
  task, physics = rollout.build(cfg)
  rng = np.random.default_rng(0)

  class Random:
    def act(self, t, obs):
      assert np.isfinite(obs).all()
      return rng.uniform(-1, 1, len(task.spec.actions))

  episode = rollout.run_episode(task, physics, Random(), seed=3)
  assert not episode.diverged
  assert np.isfinite(episode.ret)
  assert 1 <= episode.steps <= 60


def test_reward_terms_by_hand():
  terms = rewards_lib.parse([
      {'term': 'upright'},
      {'term': 'inverse', 'state': 'handlebar_error', 'weight': 0.05,
       'eps': 0.1},
      {'term': 'state', 'state': 'pitch', 'scale': -1.0},
      {'term': 'product', 'states': ['front_tire_height', 'rear_tire_height'],
       'scale': 100.0},
      {'term': 'gated', 'state': 'yaw_rate', 'gate': 'rear_tire_height',
       'above': 0.01},
  ], 'by_hand')
  values = dict(handlebar_error=-0.02, pitch=-0.3, front_tire_height=0.2,
                rear_tire_height=0.05, yaw_rate=1.5)
  expected = (1.0 + 0.05 / (0.02 + 0.1) + 0.3 + 100.0 * 0.2 * 0.05
              + 1.5 * 0.01)
  assert rewards_lib.evaluate(terms, values, dt=0.01) == pytest.approx(
      expected)
  values['rear_tire_height'] = 0.005  # gate closed
  expected -= 1.5 * 0.01 + 100.0 * 0.2 * 0.05 - 100.0 * 0.2 * 0.005
  assert rewards_lib.evaluate(terms, values, dt=0.01) == pytest.approx(
      expected)


def test_reward_on_a_constructed_state():
  """balance_steer's reward from the real physics at a chosen state."""
  task, physics = rollout.build(_cfg())
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  physics.named.data.qpos['bike/steer'] = 0.07
  physics.forward()
  task.context.desired['handlebar'] = 0.1
  task._values = task._measure(physics)
  inverse = [t for t in task.spec.reward if t['term'] == 'inverse'][0]
  assert inverse['state'] == 'handlebar_error'
  assert task.get_reward(physics) == pytest.approx(
      1.0 + inverse['weight'] / (abs(0.07 - 0.1) + inverse['eps']), rel=1e-6)


def test_termination_fall_horizon_and_divergence():
  task, physics = rollout.build(_cfg('task.horizon=5'))
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  for _ in range(5):
    task.before_step(np.zeros(1), physics)
    physics.step(5)
    task.after_step(physics)
  assert task.get_termination(physics) == 1.0  # horizon, not a failure
  # Fallen: lean the frame past the roll limit.
  task.initialize_episode(physics)
  physics.set_rolling(4.0, roll=1.0)
  task.after_step(physics)
  assert task.fallen and task.get_termination(physics) == 0.0
  assert task.get_reward(physics) == 0.0
  # Diverged: a NaN ends the episode with the failed return.
  task.initialize_episode(physics)
  physics.data.qvel[0] = math.nan
  task.after_step(physics)
  assert task.diverged and task.get_termination(physics) == 0.0


def test_ground_contact_of_the_frame_is_a_fall():
  task, physics = rollout.build(_cfg())
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  physics.set_rolling(0.0, roll=0.75)  # below the roll limit, but lying down
  physics.root_qpos()[2] -= 0.3
  physics.forward()
  assert task._has_fallen(physics)


def _initialize(task, physics, seed):
  task._random = np.random.RandomState(seed)
  task.initialize_episode(physics)


def test_same_seed_same_initial_state_and_schedule():
  task, physics = rollout.build(_cfg())
  runs = []
  for seed in (5, 5, 6):
    _initialize(task, physics, seed)
    runs.append((physics.data.qvel.copy(), task._schedules['handlebar']))
  np.testing.assert_array_equal(runs[0][0], runs[1][0])
  assert runs[0][1] == runs[1][1]
  assert not np.array_equal(runs[0][0], runs[2][0])
  assert rollout.episode_seeds(7, 3) == rollout.episode_seeds(7, 3)
  assert rollout.episode_seeds(7, 3) != rollout.episode_seeds(8, 3)


def test_perturbed_start_but_nominal_pedalling_speed():
  task, physics = rollout.build(_cfg())
  starts = []
  for seed in (1, 2, 3):
    _initialize(task, physics, seed)
    starts.append(physics.rear_wheel_speed())
    assert task.targets.wheel_speed == task.spec.initial.speed == 4.0
  assert np.ptp(starts) > 0.1  # D still perturbs the initial speed


def test_environment_and_fast_loop_agree():
  cfg = _cfg('task.horizon=200')

  class Steer:
    def act(self, t, obs):
      return np.array([np.clip(-2.0 * obs[2] - 0.5 * obs[3] - obs[0], -1, 1)])

  task, physics = rollout.build(cfg)
  fast = rollout.run_episode(task, physics, Steer(), seed=11)
  env = rollout.environment(cfg, seed=11, decorate=False)
  step = env.reset()
  total = 0.0
  while not step.last():
    obs = np.concatenate([step.observation[k] for k in cfg.task.states])
    step = env.step(Steer().act(0.0, obs))
    total += step.reward
  assert total == pytest.approx(fast.ret, rel=1e-12)


@pytest.mark.parametrize('override,message', [
    ('task.states=[roll,wobble]', "unknown state(s) ['wobble']"),
    ('task.actions=[steer_rate,fly]', "unknown action(s) ['fly']"),
    ('bike=unicycle', "action 'steer_rate' needs a cycle with steer"),
])
def test_bad_config_fails_before_simulation(override, message):
  with pytest.raises(ValueError, match=None) as err:
    rollout.build(_cfg(override))
  assert message in str(err.value)
  assert 'valid' in str(err.value) or 'supports' in str(err.value)


def test_the_unicycle_is_ridden_by_the_clown_with_table_4s_unicycle_row():
  """The clown is the adult model with its own size and colours; the task
  sets the unicycle's torque limits (Table 4)."""
  _, physics = rollout.build(_cfg('task=unicycle'))
  rider = physics.scene.rider
  assert (rider.height, rider.mass) == (1.70, 65.0)
  frc = physics.named.model.actuator_forcerange
  for joint, limit in (('wrist_left_flex', 10.0), ('shoulder_right_abd', 150.0),
                       ('knee_left', 100.0), ('ankle_right', 60.0),
                       ('pelvis_transverse', 2000.0)):
    assert frc[f'rider/{joint}'][1] == pytest.approx(limit), joint
  model = physics.model
  rider_mass = sum(model.body_mass[i] for i in range(model.nbody)
                   if model.id2name(i, 'body').startswith('rider/'))
  assert rider_mass == pytest.approx(65.0, rel=1e-6)
