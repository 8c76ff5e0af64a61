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
import json
import os
import time
from typing import Any, Dict, Optional

import hydra
import numpy as np
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from bikestunts.framework.search import checkpoint
from bikestunts.framework.search import objective as objective_lib
from bikestunts.tasks import rollout
from bikestunts.framework.search import tensorboard as tb_lib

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
  search, objective = objective_lib.make_search(cfg, num_obs, num_actions)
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
                        policy=best_policy,
                        rewards=[i.get('reward') for i in infos])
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


@hydra.main(version_base=None, config_path='pkg://bikestunts.conf', config_name='train')
def _main(cfg: DictConfig) -> float:
  result = train(cfg, HydraConfig.get().runtime.output_dir)
  print(json.dumps(result))
  return result['best_value']  # the optimized metric, for sweepers


def main() -> None:
  """Console entry point."""
  _main()  # pylint: disable=no-value-for-parameter


if __name__ == '__main__':
  main()
