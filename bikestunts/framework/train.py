"""`bikestunts-train`: policy search on a task, from Hydra configs.

    bikestunts-train                                  # balance_steer, NEAT
    bikestunts-train task=wheelie algo=neat_fixed seed=3
    bikestunts-train -m algo=neat,neat_fixed,cma seed=0,1,2 algo.generations=5

Each run writes to outputs/<task>/<algo>/seed_<n>/ (multiruns to
multirun/<date>/<task>/<algo>/seed_<n>/): `tb/` (TensorBoard), `best.policy`,
`run.yaml` (the composed config, read by bikestunts-eval), `checkpoint.pkl`
(every generation; `resume=true` continues exactly) and `result.json`.
Every generation its best candidates are also scored on the same validation
episodes (`validation.*`); the best ever on those is `best.policy`, and
patience counts generations without a better one.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import os
import time
from typing import Any, Dict, Optional

import hydra
import numpy as np
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from bikestunts import policies
from bikestunts.framework import checkpoint
from bikestunts.framework import rollout
from bikestunts.framework import tensorboard as tb_lib

NEAT_ALGOS = ('neat_search',)
FIXED_SIZE_FAMILIES = ('spline', 'mlp', 'linear', 'composite')


# ---- the objective, evaluated in worker processes ------------------------------


@functools.lru_cache(maxsize=4)
def _built(cfg_json: str):
  """(task, physics) for a config, built once per process."""
  return rollout.build(json.loads(cfg_json))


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
    task, physics = _built(self.cfg_json)
    policy = self.policy(candidate)
    episodes = [rollout.run_episode(task, physics, policy, s)
                for s in rollout.episode_seeds(
                    generation_seed, self.episodes or task.spec.episodes)]
    info = dict(steps=sum(e.steps for e in episodes),
                diverged=sum(e.diverged for e in episodes))
    return float(np.mean([e.ret for e in episodes])), info


@functools.lru_cache(maxsize=4)
def _factory(policy_json: str, num_obs: int, num_actions: int):
  return policies.make_policy_factory(json.loads(policy_json), num_obs,
                                      num_actions)


# ---- composition ---------------------------------------------------------


def _algo_kind(cfg) -> str:
  target = cfg.algo._target_.rsplit('.', 1)[-1]
  return 'neat' if target in NEAT_ALGOS else 'cma'


def check_combination(cfg) -> None:
  """Raises ValueError for a policy family the search cannot optimize."""
  family = cfg.policy.family
  if _algo_kind(cfg) == 'neat' and family != 'neat':
    raise ValueError(f'algo={cfg.algo.name} evolves NEAT networks: use '
                     f'policy=neat (got policy={family})')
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
                  genome_params=genome)
    objective = EpisodeObjective(scene_cfg, 'neat', neat_config=search.config)
  else:
    factory = _factory(json.dumps(policy_cfg), num_obs, num_actions)
    search = make(x0=factory.initial_theta, seed=cfg.seed)
    objective = EpisodeObjective(scene_cfg, policy_cfg['family'],
                                 policy_cfg=policy_cfg, num_obs=num_obs,
                                 num_actions=num_actions)
  return search, objective


# ---- the run -------------------------------------------------------------


def _progress(stats, rate, steps_rate, elapsed, generations_left, failures):
  eta = elapsed / max(stats.generation + 1, 1) * generations_left
  validation = ('' if stats.validation is None
                else f'  validation {stats.validation:8.1f}')
  return (f'gen {stats.generation:3d}  best {stats.best:8.1f}  mean '
          f'{stats.mean:8.1f}{validation}  best-ever {stats.best_ever:8.1f}  '
          f'{rate:5.1f} evals/s  {steps_rate / 1e3:6.1f}k steps/s  '
          f'failed {failures}  elapsed {elapsed:5.0f}s  left <= {eta:5.0f}s')


def train(cfg: DictConfig, out_dir: str) -> Dict[str, Any]:
  """Runs (or resumes) a search; returns the result summary."""
  os.makedirs(out_dir, exist_ok=True)
  plain = OmegaConf.to_container(cfg, resolve=True)
  task, _ = rollout.build(plain)  # checks the whole combination first
  num_obs, num_actions = len(task.spec.states), len(task.spec.actions)
  search, objective = make_search(cfg, num_obs, num_actions)
  ckpt_path = os.path.join(out_dir, 'checkpoint.pkl')
  extra = {'wall_time': 0.0}
  if os.path.exists(ckpt_path):
    if not cfg.resume:
      raise ValueError(f'{out_dir} already holds a run; pass resume=true to '
                       'continue it, or choose another seed/output folder')
    state = checkpoint.load(ckpt_path)
    search.load_state_dict(state['search'])
    extra = state['extra']
    print(f'resumed at generation {search.generation}', flush=True)
  with open(os.path.join(out_dir, 'run.yaml'), 'w') as f:
    f.write(OmegaConf.to_yaml(cfg, resolve=True))
  evaluator = hydra.utils.instantiate(cfg.evaluator)
  if os.path.exists(ckpt_path):
    evaluator.load_state_dict(state['evaluator'])
  writer = tb_lib.RunWriter(os.path.join(out_dir, 'tb'), cfg,
                            start_generation=search.generation,
                            input_names=list(task.spec.states),
                            output_names=list(task.spec.actions))
  start = time.time() - extra['wall_time']
  try:
    while not search.done:
      candidates = search.ask()
      t0 = time.time()
      values = evaluator.map(objective, candidates, search.generation_seed)
      eval_time = time.time() - t0
      infos = [i or {} for i in evaluator.last_infos]
      steps = sum(i.get('steps', 0) for i in infos)
      diverged = sum(i.get('diverged', 0) for i in infos)
      failures = evaluator.last_failures
      stats = search.tell(values, validate(cfg, search, objective, evaluator,
                                           candidates, values))
      best_policy = objective.policy(search.best[0])
      best_policy.save(os.path.join(out_dir, 'best.policy'))
      writer.generation(stats, values, eval_time=eval_time, steps=steps,
                        diverged=diverged, failures=failures,
                        policy=best_policy)
      extra['wall_time'] = time.time() - start
      checkpoint.save(ckpt_path, {'search': search.state_dict(),
                                  'evaluator': evaluator.state_dict(),
                                  'extra': extra})
      left = search.generations - search.generation
      print(_progress(stats, len(candidates) / eval_time, steps / eval_time,
                      extra['wall_time'], left, evaluator.failures),
            flush=True)
  finally:
    evaluator.close()
    writer.close()
  result = dict(task=cfg.task.name, algo=cfg.algo.name, seed=cfg.seed,
                best_value=search.best[1], generations=search.generation,
                stopped=search.done_reason,
                best_generation=_best_generation(search),
                wall_time_s=extra['wall_time'],
                failures=evaluator.failures,
                policy=os.path.join(out_dir, 'best.policy'))
  with open(os.path.join(out_dir, 'result.json'), 'w') as f:
    json.dump(result, f, indent=1)
  writer.final(result)
  return result


def validate(cfg, search, objective, evaluator, candidates, values):
  """Scores the generation's best candidates on the run's validation episodes.

  A candidate's value comes from its generation's K initial states and
  command schedules, which differ between generations: an easy draw would
  crown a mediocre policy and stop the search by patience. The top
  `validation.candidates` of each generation are therefore also scored on
  `validation.episodes` episodes that are the same for the whole run.

  Returns:
    (index of the best of them, its validation value) for `Search.tell`, or
    None when validation is off (episodes 0).
  """
  episodes = cfg.validation.episodes
  if not episodes:
    return None
  top = [int(i) for i in np.argsort(-np.asarray(values), kind='stable')
         [:max(1, cfg.validation.candidates)]]
  scores = evaluator.map(dataclasses.replace(objective, episodes=episodes),
                         [candidates[i] for i in top],
                         search.seed ^ VALIDATION_SALT)
  k = int(np.argmax(scores))
  return top[k], float(scores[k])


def _best_generation(search) -> Optional[int]:
  """The generation whose candidate is the best ever (None before any)."""
  improved = [s['generation'] for s in search.history if s['improved']]
  return improved[-1] if improved else None


VALIDATION_SALT = 0x5E1EC7


@hydra.main(version_base=None, config_path='../conf', config_name='train')
def _main(cfg: DictConfig) -> float:
  result = train(cfg, HydraConfig.get().runtime.output_dir)
  print(json.dumps(result))
  return result['best_value']  # the optimized metric, for sweepers


def main() -> None:
  """Console entry point."""
  _main()  # pylint: disable=no-value-for-parameter


if __name__ == '__main__':
  main()
