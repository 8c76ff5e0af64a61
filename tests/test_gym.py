"""Every task as a Gymnasium environment: registered, passes check_env, the
same episode as the search's loop, seeded as bikestunts-eval seeds it, a
diverged episode ends with the failed return, rendered headless."""

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from bikestunts import policies   # importing bikestunts registers the tasks
from bikestunts.framework import config as config_lib
from bikestunts.framework import gym_env
from bikestunts.policies import zoo
from bikestunts.tasks import rollout


def test_every_task_config_is_registered():
  ids = {k for k in gymnasium.registry if k.startswith('bikestunts/')}
  assert ids == {gym_env.env_id(t) for t in gym_env.task_names()}
  assert 'bikestunts/BalanceSteer-v0' in ids and len(ids) >= 12


@pytest.mark.parametrize('task', gym_env.task_names())
def test_every_task_passes_gymnasiums_env_checker(task):
  env = gymnasium.make(gym_env.env_id(task), render_mode='rgb_array')
  try:
    with warnings.catch_warnings():
      # Unbounded Box observations (the states are scaled, not bounded) and
      # the wrappers around shimmy's environment draw warnings, not errors.
      warnings.simplefilter('ignore')
      check_env(env, skip_render_check=task != 'balance_steer')
    cfg = gym_env.compose(task)
    assert env.observation_space.shape == (len(cfg['task']['states']),)
    assert env.action_space.shape == (len(cfg['task']['actions']),)
    assert (env.action_space.low == -1).all() and (
        env.action_space.high == 1).all()
  finally:
    env.close()


@pytest.fixture(scope='module')
def balance():
  env = gym_env.make('balance_steer')
  task, physics = rollout.build(gym_env.compose('balance_steer'))
  yield env, task, physics
  env.close()


def test_reset_with_a_seed_draws_the_initial_state_of_that_episode_seed(
    balance):
  env, task, physics = balance
  for seed in (3, 17):
    obs, _ = env.reset(seed=seed)
    task._random = np.random.RandomState(seed)  # pylint: disable=protected-access
    task.initialize_episode(physics)
    np.testing.assert_array_equal(obs, task.observation_vector())
    np.testing.assert_array_equal(env.unwrapped.physics.data.qpos,
                                  physics.data.qpos)
  first, _ = env.reset(seed=3)
  again, _ = env.reset(seed=3)
  other, _ = env.reset(seed=4)
  np.testing.assert_array_equal(first, again)
  assert not np.array_equal(first, other)


def test_an_episode_through_gymnasium_is_the_searchs_episode(balance):
  # The zoo's balance_steer, stepped through shimmy and dm_control's
  # Environment, earns the return rollout.run_episode gives it.
  env, task, physics = balance
  policy = policies.load(zoo.path('balance_steer'))
  seed = rollout.episode_seeds(11, 1)[0]
  expected = rollout.run_episode(task, physics, policy, seed)
  obs, _ = env.reset(seed=seed)
  policy.reset()
  total, steps, t = 0.0, 0, 0.0
  while True:
    obs, reward, terminated, truncated, info = env.step(policy.act(t, obs))
    total += reward
    steps += 1
    t += 0.01
    if terminated or truncated:
      break
  assert steps == expected.steps == task.spec.horizon
  assert total == pytest.approx(expected.ret, rel=1e-9)
  assert truncated and not terminated and not info['diverged']


def test_a_fall_terminates_the_episode(balance):
  env, _, _ = balance
  env.reset(seed=1)
  for _ in range(1000):
    _, _, terminated, truncated, _ = env.step(np.array([1.0]))  # bars full left
    if terminated or truncated:
      break
  assert terminated and not truncated


def test_a_diverged_episode_ends_with_the_failed_return(balance):
  env, task, _ = balance
  env.reset(seed=2)
  total = 0.0
  for _ in range(5):
    total += env.step(np.zeros(1))[1]
  env.unwrapped.physics.data.qvel[:] = np.nan   # the state blows up
  _, reward, terminated, truncated, info = env.step(np.zeros(1))
  total += reward
  assert info['diverged'] and terminated and not truncated
  assert total == pytest.approx(task.spec.failed_return)
  obs, _ = env.reset(seed=2)                     # and the next one is fine
  assert np.isfinite(obs).all()


def test_rgb_array_renders_the_rider_headless():
  env = gymnasium.make('bikestunts/BalanceSteer-v0', render_mode='rgb_array',
                       width=160, height=120)
  env.reset(seed=0)
  image = env.render()
  env.close()
  assert image.shape == (120, 160, 3) and image.dtype == np.uint8
  assert image.reshape(-1, 3).std(axis=0).min() > 10   # a scene, not blank


def test_overrides_compose_as_on_the_train_command_line():
  env = gymnasium.make('bikestunts/BalanceSteer-v0',
                       overrides=['bike=bmx', 'task.horizon=50'])
  assert env.unwrapped.task.spec.horizon == 50
  assert env.unwrapped.physics.scene.bike.name == 'bmx'
  env.close()


@pytest.mark.parametrize('kwargs, message', [
    (dict(task='balance'), "task='balance': unknown task; valid: ["),
    (dict(overrides=['bike=tandem']), 'tandem'),
    (dict(render_mode='human'), "render_mode='human': valid: None, rgb_array"),
])
def test_bad_input_is_a_config_error_before_any_simulation(kwargs, message):
  with pytest.raises(config_lib.ConfigError) as error:
    gym_env.make(**kwargs)
  assert message in str(error.value)
