"""The tasks as Gymnasium environments.

After `import bikestunts`, every task config (conf/task/<name>.yaml) is
registered as `bikestunts/<Name>-v0` (`balance_steer` -> `BalanceSteer`):

    env = gymnasium.make('bikestunts/BalanceSteer-v0')
    env = gymnasium.make('bikestunts/BunnyHop-v0', overrides=['seed=3'])
    env = gymnasium.make('bikestunts/Wheelie-v0', render_mode='rgb_array')
    env = make(cfg=<a run.yaml, composed>)          # the factory itself

The environment is the task's dm_control `control.Environment`
(`rollout.environment`, the same `BikeTask` the search and bikestunts-eval
run) converted by shimmy, with dm_control's flat observation: one Box of
the task's normalized states in the task's order (what NEAT, CMA and the
zoo policies see), actions the task's normalized actions in [-1, 1], its
reward, `terminated` on a fall and `truncated` at the horizon or when the
last phase ends. `reset(seed=s)` draws the initial state that
`rollout.run_episode(..., seed=s)` draws (bikestunts-eval's episode k runs
seed `rollout.episode_seeds(seed ^ evaluate.EVAL_SALT, n)[k]`).

A simulation that diverges (NaN, MuJoCo's instability warning) ends the
episode as terminated, `info['diverged']` True, with a last reward that
makes the episode's return the task's `failed_return` (what the search and
bikestunts-eval score it).
"""

from __future__ import annotations

from typing import Any, Mapping, Optional, Sequence

import gymnasium
import numpy as np

from bikestunts.framework import config as config_lib

NAMESPACE = 'bikestunts'


def env_id(task: str) -> str:
  """The Gymnasium id of a task config (balance_steer: BalanceSteer-v0)."""
  return f"{NAMESPACE}/{''.join(p.title() for p in task.split('_'))}-v0"


def task_names() -> list:
  """The task configs (conf/task/*.yaml)."""
  return config_lib.config_names('task')


class BikeEnv(gymnasium.Wrapper):
  """shimmy's environment, with the render modes it supports here and the
  task's failed return for a diverged episode (see the module docstring)
  instead of dm_control's PhysicsError escaping."""

  def __init__(self, env: gymnasium.Env, task):
    super().__init__(env)
    self.metadata = {'render_modes': ['rgb_array'],
                     'render_fps': round(1.0 / task.spec.control_dt)}
    from dm_control.rl import control  # pylint: disable=import-outside-toplevel
    self._physics_error = control.PhysicsError
    self._task = task
    self._return = 0.0

  def reset(self, **kwargs):
    self._return = 0.0
    return self.env.reset(**kwargs)

  def step(self, action):
    try:
      obs, reward, terminated, truncated, info = self.env.step(action)
    except self._physics_error:
      obs, reward, terminated, truncated, info = (
          np.zeros(self.observation_space.shape,
                   self.observation_space.dtype), 0.0, False, False, {})
      self._task.diverged = True
    info['diverged'] = bool(self._task.diverged)
    if self._task.diverged:
      reward = self._task.spec.failed_return - self._return
      terminated, truncated = True, False
      obs = np.nan_to_num(obs, nan=0.0, posinf=0.0, neginf=0.0)
    self._return += float(reward)
    return obs, float(reward), terminated, truncated, info


def compose(task: str = 'balance_steer', overrides: Sequence[str] = ()
            ) -> dict:
  """The run config of `bikestunts-train task=<task> <overrides>`, plain."""
  from bikestunts.framework.apps import cli  # pylint: disable=import-outside-toplevel
  return cli.plain(cli.compose('train', [f'task={task}', *overrides]))


def make(task: str = 'balance_steer', overrides: Sequence[str] = (),
         cfg: Optional[Mapping[str, Any]] = None,
         render_mode: Optional[str] = None, width: int = 320,
         height: int = 240) -> gymnasium.Env:
  """A task as a Gymnasium environment.

  Args:
    task: A task config name (conf/task), composed as bikestunts-train
      composes it; ignored when `cfg` is given.
    overrides: Hydra overrides, as on bikestunts-train's command line
      (`bike=bmx`, `task.horizon=500`).
    cfg: A composed run config (e.g. a run's run.yaml) instead.
    render_mode: None or 'rgb_array' (the follow camera, headless through
      EGL).
    width: Rendered image width, pixels.
    height: Rendered image height, pixels.

  Raises:
    ConfigError: for an unknown task, a bad override or combination (before
      any simulation).
  """
  # pylint: disable=import-outside-toplevel
  from shimmy import dm_control_compatibility as shimmy_dmc
  from bikestunts.framework.sim import scene as scene_lib
  from bikestunts.tasks import rollout
  if render_mode not in (None, 'rgb_array'):
    raise config_lib.ConfigError(
        f'render_mode={render_mode!r}: valid: None, rgb_array')
  if cfg is None:
    if task not in task_names():
      raise config_lib.ConfigError(
          f'task={task!r}: unknown task; valid: {task_names()}')
    cfg = compose(task, overrides)
  dm_env = rollout.environment(cfg, decorate=render_mode is not None,
                               flat_observation=True)
  env = shimmy_dmc.DmControlCompatibilityV0(
      dm_env, render_mode=render_mode,
      render_kwargs=dict(width=width, height=height,
                         camera_id=scene_lib.FOLLOW_CAMERA))
  env = gymnasium.wrappers.FlattenObservation(env)
  return BikeEnv(env, dm_env.task)


def register_all() -> None:
  """Registers every task config as `bikestunts/<Name>-v0` (idempotent)."""
  for name in task_names():
    if env_id(name) not in gymnasium.registry:
      gymnasium.register(env_id(name), entry_point=f'{__name__}:make',
                         kwargs={'task': name})
