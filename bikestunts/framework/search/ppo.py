"""PPO (Stable-Baselines3) as a search of generations, for `algo=ppo`.

One generation: the current actor (as an `mlp` policy with a linear output
clipped to [-1, 1], `policy=sb3_mlp`: PPO's deterministic action) is the
generation's one candidate, scored like a CMA candidate on the generation's
K episodes and the run's validation episodes (best-ever, patience and
best.policy as for every algorithm); then `iterations` PPO iterations run,
each `n_steps` x `n_envs` control steps of the task's Gymnasium environment
(`gym_env`, vectorized across processes with `vec_env=subproc`) and its
`n_epochs` of minibatch updates.

Exact resume: each generation's iterations start from environments reset
with seeds drawn from (run seed, generation), and with the global torch,
numpy and Python generators (SB3 samples actions from torch and shuffles
minibatches with numpy's) seeded from it and restored afterwards; a
checkpoint holds the parameters, Adam's state and the step counters. So a
resumed run ends exactly as an uninterrupted one, with `dummy` or `subproc`
environments alike.
"""

from __future__ import annotations

import contextlib
import functools
import inspect
import json
import random
from typing import Any, Mapping, Sequence

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.search import algorithms

VEC_ENVS = ('subproc', 'dummy')
PPO_SALT = 0x9F0
# The settings `check` checks (the rest of the algo node: `checks.check_algo`).
INTS = {'n_steps': 2, 'batch_size': 2, 'n_epochs': 1, 'n_envs': 1,
        'iterations': 1}                       # name: minimum
POSITIVE = ('learning_rate', 'clip_range')
NONNEGATIVE = ('ent_coef', 'vf_coef', 'max_grad_norm')
FRACTIONS = ('gamma', 'gae_lambda')            # in [0, 1]


@contextlib.contextmanager
def _global_rngs(seed: int):
  """Seeds torch, numpy and Python's global generators; restores them."""
  import torch  # pylint: disable=import-outside-toplevel
  saved = (random.getstate(), np.random.get_state(),
           torch.random.get_rng_state())
  random.seed(seed)
  np.random.seed(seed)
  torch.manual_seed(seed)
  try:
    yield
  finally:
    random.setstate(saved[0])
    np.random.set_state(saved[1])
    torch.random.set_rng_state(saved[2])


def _make_env(cfg_json: str):
  from bikestunts.framework import gym_env  # pylint: disable=import-outside-toplevel
  return gym_env.make(cfg=json.loads(cfg_json))


def check(algo: Mapping[str, Any]) -> None:
  """Raises ConfigError for a bad PPO setting (conf/algo/ppo.yaml); an
  unset one takes `PpoSearch`'s default."""
  settings = {name: p.default for name, p in inspect.signature(
      PpoSearch.__init__).parameters.items()
              if p.default is not inspect.Parameter.empty}
  settings.update({k: v for k, v in algo.items() if v is not None})
  for name, minimum in INTS.items():
    config_lib.check_int(f'algo.{name}', settings[name], minimum)
  for name in POSITIVE:
    config_lib.check_positive(f'algo.{name}', settings[name])
  for name in NONNEGATIVE + FRACTIONS:
    value = config_lib.check_number(f'algo.{name}', settings[name])
    if value < 0 or (name in FRACTIONS and value > 1):
      bound = 'in [0, 1]' if name in FRACTIONS else 'a number >= 0'
      raise config_lib.ConfigError(
          f'algo.{name}={config_lib.show(settings[name])}: must be {bound}')
  if settings['vec_env'] not in VEC_ENVS:
    raise config_lib.ConfigError(
        f"algo.vec_env={config_lib.show(settings['vec_env'])}: valid: "
        f'{list(VEC_ENVS)}')
  rollout = settings['n_steps'] * settings['n_envs']
  if settings['batch_size'] > rollout:
    raise config_lib.ConfigError(
        f"algo.batch_size={settings['batch_size']}: must be at most "
        f'algo.n_steps x algo.n_envs = {rollout}')


class PpoSearch(algorithms.Search):
  """Stable-Baselines3's PPO, one generation per `iterations` PPO iterations.

  Args:
    env_cfg: The run's task, bike, terrain, rider and sim config as JSON
      (supplied by the app).
    seed: Run seed.
    hidden: The actor's and the critic's hidden layers (the policy
      config's `hidden`, supplied by the app).
    generations: Generation limit.
    patience: See `Search`.
    iterations: PPO iterations per generation.
    n_envs: Environments stepped together (a setting of the algorithm:
      the result depends on it, not on the machine).
    vec_env: 'subproc' (one process per environment) or 'dummy' (all in
      this process); the same result either way.
    n_steps, batch_size, n_epochs, learning_rate, gamma, gae_lambda,
      clip_range, ent_coef, vf_coef, max_grad_norm: SB3's PPO settings,
      passed as they are.
  """

  def __init__(self, env_cfg: str, seed: int,
               hidden: Sequence[int] = (64, 64), generations: int = 50,
               patience=None, iterations: int = 1, n_envs: int = 2,
               vec_env: str = 'subproc', n_steps: int = 1024,
               batch_size: int = 64, n_epochs: int = 10,
               learning_rate: float = 3e-4, gamma: float = 0.99,
               gae_lambda: float = 0.95, clip_range: float = 0.2,
               ent_coef: float = 0.0, vf_coef: float = 0.5,
               max_grad_norm: float = 0.5):
    super().__init__(seed, generations, patience)
    # pylint: disable=import-outside-toplevel
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common import env_util, vec_env as vec_env_lib
    torch.set_num_threads(1)   # the environments' processes use the cores
    self.iterations, self.n_steps, self.n_envs = (int(iterations),
                                                  int(n_steps), int(n_envs))
    vec_cls = (vec_env_lib.SubprocVecEnv if vec_env == 'subproc'
               else vec_env_lib.DummyVecEnv)
    env = env_util.make_vec_env(
        functools.partial(_make_env, env_cfg), n_envs=self.n_envs,
        vec_env_cls=vec_cls,
        vec_env_kwargs={'start_method': 'spawn'} if vec_env == 'subproc'
        else None)
    with _global_rngs(self.seed):  # PPO(seed=) would reseed them for good
      self.model = PPO(
          'MlpPolicy', env, n_steps=self.n_steps, batch_size=int(batch_size),
          n_epochs=int(n_epochs), learning_rate=float(learning_rate),
          gamma=float(gamma), gae_lambda=float(gae_lambda),
          clip_range=float(clip_range), ent_coef=float(ent_coef),
          vf_coef=float(vf_coef), max_grad_norm=float(max_grad_norm),
          policy_kwargs={'net_arch': {'pi': list(hidden),
                                      'vf': list(hidden)}},
          device='cpu', verbose=0)
    self.last_train_steps = 0

  def actor_params(self) -> np.ndarray:
    """The actor's weights in `MLPPolicy` order (per layer weight, bias)."""
    from torch import nn  # pylint: disable=import-outside-toplevel
    policy = self.model.policy
    layers = [m for m in policy.mlp_extractor.policy_net
              if isinstance(m, nn.Linear)] + [policy.action_net]
    return np.concatenate([np.concatenate([
        m.weight.detach().numpy().ravel(), m.bias.detach().numpy().ravel()])
                           for m in layers]).astype(np.float64)

  def _ask(self):
    return [self.actor_params()]

  def _tell(self, candidates, values, best_index):
    seed = self.generation_seed ^ PPO_SALT
    steps = self.iterations * self.n_steps * self.n_envs
    with _global_rngs(seed):
      self.model.env.seed(seed)
      self.model._last_obs = None  # pylint: disable=protected-access
      self.model.learn(total_timesteps=steps, reset_num_timesteps=False)
    self.last_train_steps = steps
    return {}

  def _algo_state(self):
    model = self.model
    return {'parameters': model.get_parameters(),
            'num_timesteps': model.num_timesteps,
            'n_updates': model._n_updates}  # pylint: disable=protected-access

  def _load_algo_state(self, state):
    self.model.set_parameters(state['parameters'], exact_match=True)
    self.model.num_timesteps = state['num_timesteps']
    self.model._n_updates = state['n_updates']  # pylint: disable=protected-access

  def close(self) -> None:
    """Stops the environments' processes."""
    self.model.env.close()
