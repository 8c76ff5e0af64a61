"""What the search optimizes: a candidate's mean return on the task.

`make_search` turns a composed config into the search algorithm (neat,
cma or ppo, from `algo._target_`) and the `EpisodeObjective` that scores its
candidates: the same `rollout.run_episode` over the same `BikeTask` that
`bikestunts-eval` and the dm_control Environment run.
"""

from __future__ import annotations

import dataclasses
import functools
import json
from typing import Any, Dict, Optional

import hydra
import numpy as np
from omegaconf import OmegaConf

from bikestunts import policies
from bikestunts.framework.search import algorithms
from bikestunts.tasks import rollout

NEAT_ALGOS = ('neat_search',)
PPO_ALGOS = ('PpoSearch',)
FIXED_SIZE_FAMILIES = ('spline', 'mlp', 'linear', 'composite')


@dataclasses.dataclass
class EpisodeObjective:
  """Mean return of a candidate over the generation's K initial states.

  Picklable: holds the composed config as JSON and builds the scene once per
  worker. A diverged episode scores the task's failed return; the counts of
  steps and diverged episodes come back as info for logging.
  """
  cfg_json: str
  family: str
  neat_config: Any = None
  policy_cfg: Optional[Dict[str, Any]] = None
  num_obs: int = 0
  num_actions: int = 0
  episodes: Optional[int] = None  # None: the task's K

  def policy(self, candidate):
    if self.family == 'neat':
      return policies.NeatPolicy(candidate.genome if hasattr(
          candidate, 'genome') else candidate, self.neat_config)
    factory = _factory(json.dumps(self.policy_cfg), self.num_obs,
                       self.num_actions)
    return factory.build(candidate)

  def __call__(self, candidate, generation_seed: int):
    task, physics = rollout.build_once(self.cfg_json)
    policy = self.policy(candidate)
    episodes = [rollout.run_episode(task, physics, policy, s,
                                    report_outcomes=False)
                for s in rollout.episode_seeds(
                    generation_seed, self.episodes or task.spec.episodes)]
    info = dict(steps=sum(e.steps for e in episodes),
                diverged=sum(e.diverged for e in episodes),
                reward={k: float(np.mean([e.reward_terms[k] for e in episodes]))
                        for k in episodes[0].reward_terms})
    return float(np.mean([e.ret for e in episodes])), info


@functools.lru_cache(maxsize=4)
def _factory(policy_json: str, num_obs: int, num_actions: int):
  return policies.make_policy_factory(json.loads(policy_json), num_obs,
                                      num_actions)


# ---- composition ---------------------------------------------------------


def _algo_kind(cfg) -> str:
  target = cfg.algo._target_.rsplit('.', 1)[-1]
  if target in PPO_ALGOS:
    return 'ppo'
  return 'neat' if target in NEAT_ALGOS else 'cma'


def check_combination(cfg) -> None:
  """Raises ValueError for a policy family the search cannot optimize."""
  family = cfg.policy.family
  if _algo_kind(cfg) == 'neat' and family != 'neat':
    raise ValueError(f'algo={cfg.algo.name} evolves NEAT networks: use '
                     f'policy=neat (got policy={family})')
  if _algo_kind(cfg) == 'ppo' and (family != 'mlp'
                                   or cfg.policy.get('output') != 'clip'):
    raise ValueError(f'algo={cfg.algo.name} trains the actor of SB3\'s PPO: '
                     'use policy=sb3_mlp (an mlp with output: clip; got '
                     f'policy={family}, output '
                     f"{cfg.policy.get('output', 'tanh')})")
  if _algo_kind(cfg) == 'cma' and family not in FIXED_SIZE_FAMILIES:
    raise ValueError(f'algo={cfg.algo.name} optimizes a fixed-size parameter '
                     f'vector: use policy= one of {list(FIXED_SIZE_FAMILIES)} '
                     f'(got policy={family})')


def make_search(cfg, num_obs: int, num_actions: int):
  """The search for a config, and the objective that scores its candidates."""
  check_combination(cfg)
  algo = OmegaConf.to_container(cfg.algo, resolve=True)
  algo.pop('name')
  make = hydra.utils.instantiate(algo)
  plain = OmegaConf.to_container(cfg, resolve=True)
  scene_cfg = json.dumps({k: plain[k] for k in ('task', 'bike', 'terrain',
                                                'rider', 'sim')},
                         sort_keys=True)
  policy_cfg = dict(plain['policy'])
  if _algo_kind(cfg) == 'neat':
    genome = {k: v for k, v in policy_cfg.items() if k != 'family'}
    search = make(num_inputs=num_obs, num_outputs=num_actions, seed=cfg.seed,
                  genome_params=genome,
                  state_names=list(plain['task']['states']),
                  action_names=list(plain['task']['actions']))
    # Sent to the workers with every chunk: not the search's own config
    # (neat draws a node key from it on each pickle).
    objective = EpisodeObjective(
        scene_cfg, 'neat',
        neat_config=algorithms.candidate_config(search.config))
  elif _algo_kind(cfg) == 'ppo':
    search = make(env_cfg=scene_cfg, seed=cfg.seed,
                  hidden=list(policy_cfg['hidden']))
    objective = EpisodeObjective(scene_cfg, 'mlp', policy_cfg=policy_cfg,
                                 num_obs=num_obs, num_actions=num_actions)
  else:
    factory = _factory(json.dumps(policy_cfg), num_obs, num_actions)
    start = {}
    if 'initial' in algo:  # a warm start, checked against the task
      start = dict(family=policy_cfg['family'],
                   state_names=list(plain['task']['states']),
                   action_names=list(plain['task']['actions']))
    search = make(x0=factory.initial_theta, seed=cfg.seed, **start)
    objective = EpisodeObjective(scene_cfg, policy_cfg['family'],
                                 policy_cfg=policy_cfg, num_obs=num_obs,
                                 num_actions=num_actions)
  return search, objective
