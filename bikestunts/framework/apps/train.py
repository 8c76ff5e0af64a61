"""`bikestunts-train`: policy search on a task, from Hydra configs.

    bikestunts-train                                  # balance_steer, NEAT
    bikestunts-train task=wheelie algo=neat_fixed seed=3
    bikestunts-train -m algo=neat,neat_fixed,cma seed=0,1,2 algo.generations=5

Each run writes to outputs/<task>/<algo>/seed_<n>/ (multiruns to
multirun/<date>/<task>/<algo>/seed_<n>/): `tb/` (TensorBoard), `best.policy`,
`history/best_<generation>.policy` (the best as of each generation that
improved it),
`run.yaml` (the composed config, read by bikestunts-eval), `checkpoint.pkl`
(every generation; `resume=true` continues exactly) and `result.json`.
Every generation its best candidates are also scored on the same validation
episodes (`validation.*`); the best ever on those is `best.policy`, and
patience counts generations without a better one. `time_limit_s` stops
a run once its wall time passes it (a budget; a resume may change it).

Before Hydra starts a run (every job of a multirun), the composed config is
checked whole (`check`): bad input prints one line and exits 2, writing
nothing. Ctrl-C stops a run, keeps the last generation's checkpoint, prints
the command that resumes it (`resume=true`) and exits 130; a resumed run
ends exactly as an uninterrupted one (docs/reliability.md).
"""

from __future__ import annotations

import dataclasses
import json
import os
import shlex
import sys
import time
from typing import Any, Dict, Optional, Sequence

import hydra
import numpy as np
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
from bikestunts.framework.search import checkpoint
from bikestunts.framework.search import checks
from bikestunts.framework.search import objective as objective_lib
from bikestunts.tasks import rollout
from bikestunts.framework.search import tensorboard as tb_lib

APP = 'bikestunts-train'

# ---- the run -------------------------------------------------------------


def _progress(stats, rate, steps_rate, elapsed, generations_left, failures,
              limit=None):
  eta = elapsed / max(stats.generation + 1, 1) * generations_left
  if limit:
    eta = min(eta, max(limit - elapsed, 0.0))
  validation = ('' if stats.validation is None
                else f'  validation {stats.validation:8.1f}')
  return (f'gen {stats.generation:3d}  best {stats.best:8.1f}  mean '
          f'{stats.mean:8.1f}{validation}  best-ever {stats.best_ever:8.1f}  '
          f'{rate:5.1f} evals/s  {steps_rate / 1e3:6.1f}k steps/s  '
          f'failed {failures}  elapsed {elapsed:5.0f}s  left <= {eta:5.0f}s')


def check(cfg: DictConfig, out_dir: Optional[str] = None):
  """Checks a composed run before any simulation; returns its task.

  Raises:
    ConfigError: naming the bad key, its value and what is valid; also if
      `out_dir` already holds a run and `resume` is off.
  """
  config_lib.check_int('seed', cfg.get('seed'), 0)
  if cfg.get('time_limit_s') is not None:
    config_lib.check_positive('time_limit_s', cfg.time_limit_s)
  if not isinstance(cfg.get('resume'), bool):
    raise config_lib.ConfigError(
        f"resume={config_lib.show(cfg.get('resume'))}: must be true or false")
  validation = cfg.get('validation') or {}
  for key in ('candidates', 'episodes'):
    config_lib.check_int(f'validation.{key}', validation.get(key, 0), 0)
  plain = cli.plain(cfg)
  task, _ = cli.check(rollout.build, plain)
  cli.check(checks.check_search, plain)
  if (out_dir and not cfg.resume
      and os.path.exists(os.path.join(out_dir, 'checkpoint.pkl'))):
    raise config_lib.ConfigError(
        f'{out_dir} already holds a run; pass resume=true to continue it, or '
        'choose another seed/output folder')
  return task


def train(cfg: DictConfig, out_dir: str) -> Dict[str, Any]:
  """Runs (or resumes) a search; returns the result summary."""
  os.makedirs(out_dir, exist_ok=True)
  task = check(cfg, out_dir)  # the whole combination, first
  num_obs, num_actions = len(task.spec.states), len(task.spec.actions)
  search, objective = objective_lib.make_search(cfg, num_obs, num_actions)
  ckpt_path = os.path.join(out_dir, 'checkpoint.pkl')
  extra = {'wall_time': 0.0, 'sim_steps': 0}
  identity = run_identity(cfg)
  if os.path.exists(ckpt_path):
    state = checkpoint.load(ckpt_path)
    check_same_run(state.get('config'), identity, out_dir)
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
  limit = cfg.get('time_limit_s')
  try:
    while not search.done and not (limit and extra['wall_time'] >= limit):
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
      # Steps the search simulates itself (PPO's own rollouts).
      extra['sim_steps'] = (extra.get('sim_steps', 0) + steps
                            + getattr(search, 'last_train_steps', 0))
      best_policy = objective.policy(search.best[0])
      _save_policy(best_policy, os.path.join(out_dir, 'best.policy'))
      if stats.improved:  # the best as of this generation, kept
        os.makedirs(os.path.join(out_dir, 'history'), exist_ok=True)
        _save_policy(best_policy, os.path.join(
            out_dir, 'history', f'best_{stats.generation:04d}.policy'))
      extra['wall_time'] = time.time() - start
      writer.generation(stats, values, eval_time=eval_time, steps=steps,
                        diverged=diverged, failures=failures,
                        policy=best_policy,
                        rewards=[i.get('reward') for i in infos],
                        wall_time=extra['wall_time'],
                        sim_steps=extra['sim_steps'])
      checkpoint.save(ckpt_path, {'search': search.state_dict(),
                                  'evaluator': evaluator.state_dict(),
                                  'extra': extra, 'config': identity})
      left = search.generations - search.generation
      print(_progress(stats, len(candidates) / eval_time, steps / eval_time,
                      extra['wall_time'], left, evaluator.failures, limit),
            flush=True)
  finally:
    evaluator.close()
    writer.close()
    if hasattr(search, 'close'):
      search.close()
  result = dict(task=cfg.task.name, algo=cfg.algo.name, seed=cfg.seed,
                best_value=search.best[1], generations=search.generation,
                stopped=search.done_reason or 'time_limit_s',
                best_generation=_best_generation(search),
                wall_time_s=extra['wall_time'],
                failures=evaluator.failures,
                policy=os.path.join(out_dir, 'best.policy'))
  with open(os.path.join(out_dir, 'result.json'), 'w') as f:
    json.dump(result, f, indent=1)
  writer.final(result)
  return result


def _save_policy(policy, path: str) -> None:
  """Writes `path` whole or not at all (an interrupt never halves it)."""
  policy.save(path + '.tmp')
  os.replace(path + '.tmp', path)


# What a resumed run may change: the generation limit and patience (to
# extend a run), and the evaluation back-end (results are the same for any).
RESUMABLE = ('resume', 'evaluator', 'time_limit_s', 'algo.generations',
             'algo.patience')


def _flat(node, prefix=''):
  out = {}
  for k, v in node.items():
    key = f'{prefix}{k}'
    if isinstance(v, dict):
      out.update(_flat(v, key + '.'))
    else:
      out[key] = v
  return out


def run_identity(cfg) -> Dict[str, Any]:
  """The composed config, flattened, without what a resume may change."""
  flat = _flat(OmegaConf.to_container(cfg, resolve=True))
  return {k: v for k, v in flat.items()
          if not any(k == r or k.startswith(r + '.') for r in RESUMABLE)}


def check_same_run(saved: Optional[Dict[str, Any]], identity: Dict[str, Any],
                   out_dir: str) -> None:
  """Raises ConfigError if a checkpoint was written with another config.

  Only `RESUMABLE` keys may differ between a run and its resumption.
  """
  if saved is None:  # a checkpoint from before configs were recorded
    return
  differ = sorted(k for k in set(saved) | set(identity)
                  if saved.get(k, '<unset>') != identity.get(k, '<unset>'))
  if differ:
    shown = ', '.join(f'{k}: {config_lib.show(saved.get(k))} -> '
                      f'{config_lib.show(identity.get(k))}'
                      for k in differ[:4])
    more = f' (and {len(differ) - 4} more)' if len(differ) > 4 else ''
    raise config_lib.ConfigError(
        f'{out_dir} holds a run with another config ({shown}{more}); resume '
        f'it with its own settings (only {", ".join(RESUMABLE[2:])} and the '
        'evaluator may change) or start a new run elsewhere')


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


# ---- the command line -----------------------------------------------------


def resume_command(out_dir: str) -> str:
  """The command that continues the run in `out_dir` (inside a job)."""
  hydra_cfg = HydraConfig.get()
  if hydra_cfg.mode == RunMode.MULTIRUN:  # this job alone, in its folder
    args = [*hydra_cfg.overrides.task, f'hydra.run.dir={out_dir}']
  else:
    args = sys.argv[1:]
  args = [a for a in args if a.lstrip('+').partition('=')[0] != 'resume']
  return shlex.join([APP, *args, 'resume=true'])


def interrupted(out_dir: str) -> str:
  """What to tell after Ctrl-C: what is saved and how to resume."""
  path = os.path.join(out_dir, 'checkpoint.pkl')
  if not os.path.exists(path):
    return (f'{APP}: interrupted before the first generation finished; '
            'nothing to resume: run the same command again')
  done = checkpoint.load(path)['search']['generation']
  return (f'{APP}: interrupted; {path} holds the {done} finished '
          f'generation(s). Resume with the same command and resume=true:\n'
          f'  {resume_command(out_dir)}')


@hydra.main(version_base=None, config_path='pkg://bikestunts.conf', config_name='train')
def _main(cfg: DictConfig) -> float:
  out_dir = HydraConfig.get().runtime.output_dir
  with cli.errors(APP):
    try:
      result = train(cfg, out_dir)
    except KeyboardInterrupt:
      if cli.full_error():
        raise
      print(interrupted(out_dir), file=sys.stderr, flush=True)
      sys.exit(cli.INTERRUPTED)
  print(json.dumps(result))
  return result['best_value']  # the optimized metric, for sweepers


def check_args(argv: Sequence[str]) -> None:
  """Composes and checks the run(s) of a command line before Hydra starts
  any: bad input exits 2 with one line, and no folder is written."""
  with cli.errors(APP):
    cli.check_hydra_run('train', argv, check)


def main() -> None:
  """Console entry point."""
  check_args(sys.argv[1:])
  _main()  # pylint: disable=no-value-for-parameter


if __name__ == '__main__':
  main()
