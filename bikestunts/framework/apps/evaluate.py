"""`bikestunts-eval`: score a saved policy on fresh initial states.

    bikestunts-eval policy=outputs/balance_steer/neat/seed_0/best.policy \\
        episodes=100 seed=123

The task, cycle, terrain and rider come from the `run.yaml` that
bikestunts-train wrote beside the policy (override any of them on the
command line, e.g. `terrain=bumpy`). The last line printed is JSON with
`success_rate`, `mean_return` and `mean_upright_s`.
"""

from __future__ import annotations

import json
import os
import sys
from concurrent import futures
import multiprocessing
from typing import Any, Dict, Optional, Sequence

import numpy as np
import yaml
from omegaconf import OmegaConf

from bikestunts import policies
from bikestunts.framework.search import evaluators
from bikestunts.tasks import rollout

# Evaluation seeds live apart from training's generation seeds.
EVAL_SALT = 0xE7A1


def _episodes(cfg_json: str, policy_path: str, seeds: Sequence[int]):
  cfg = json.loads(cfg_json)
  task, physics = rollout.build(cfg)
  policy = policies.load(policy_path)
  out = []
  for seed in seeds:
    e = rollout.run_episode(task, physics, policy, seed)
    out.append(dict(ret=e.ret, steps=e.steps, success=e.success,
                    fallen=e.fallen, diverged=e.diverged,
                    upright_s=e.upright_s,
                    **{f'mean_abs_{k}': v for k, v in e.mean_abs.items()}))
  return out


def evaluate(cfg: Dict[str, Any], policy_path: str, episodes: int, seed: int,
             workers: Optional[int] = None) -> Dict[str, Any]:
  """Runs `episodes` episodes from initial states drawn with `seed`."""
  seeds = rollout.episode_seeds(seed ^ EVAL_SALT, episodes)
  workers = workers or evaluators.default_workers()
  cfg_json = json.dumps(cfg, sort_keys=True)
  chunks = evaluators.chunk(seeds, workers)
  if workers == 1:
    results = _episodes(cfg_json, policy_path, seeds)
  else:
    ctx = multiprocessing.get_context('spawn')
    with futures.ProcessPoolExecutor(len(chunks), mp_context=ctx) as pool:
      parts = pool.map(_episodes, [cfg_json] * len(chunks),
                       [policy_path] * len(chunks), chunks)
      results = [r for part in parts for r in part]
  summary = dict(
      policy=os.path.abspath(policy_path), task=cfg['task']['name'],
      bike=cfg['bike']['name'], terrain=cfg['terrain']['name'],
      episodes=episodes, seed=seed,
      success_rate=float(np.mean([r['success'] for r in results])),
      mean_return=float(np.mean([r['ret'] for r in results])),
      mean_upright_s=float(np.mean([r['upright_s'] for r in results])),
      fell=int(sum(r['fallen'] for r in results)),
      diverged=int(sum(r['diverged'] for r in results)))
  for key in results[0]:
    if key.startswith('mean_abs_'):
      summary[key] = float(np.mean([r[key] for r in results]))
  return summary


def _parse(argv: Sequence[str]):
  args, overrides = {}, []
  for item in argv:
    key, _, value = item.partition('=')
    if key in ('policy', 'episodes', 'seed', 'workers', 'config'):
      args[key] = value
    else:
      overrides.append(item)
  if 'policy' not in args:
    raise SystemExit('bikestunts-eval: missing policy=<file>; usage: '
                     'bikestunts-eval policy=<file> [episodes=100] [seed=0] '
                     '[workers=N] [config=run.yaml] [key=value ...]')
  return args, overrides


def main(argv: Optional[Sequence[str]] = None) -> int:
  """CLI entry point."""
  args, overrides = _parse(sys.argv[1:] if argv is None else argv)
  policy_path = args['policy']
  run_yaml = args.get('config') or os.path.join(
      os.path.dirname(os.path.abspath(policy_path)), 'run.yaml')
  if not os.path.exists(run_yaml):
    raise SystemExit(f'bikestunts-eval: no {run_yaml} beside the policy; '
                     'pass config=<run.yaml> written by bikestunts-train')
  cfg = OmegaConf.load(run_yaml)
  if overrides:
    cfg = _with_group_overrides(cfg, overrides)
  result = evaluate(OmegaConf.to_container(cfg, resolve=True), policy_path,
                    int(args.get('episodes', 100)), int(args.get('seed', 0)),
                    int(args['workers']) if 'workers' in args else None)
  print(json.dumps(result))
  return 0


def _with_group_overrides(cfg, overrides):
  """Applies `group=name` (a config of that group) or `a.b=value` overrides."""
  from bikestunts.framework import config as config_lib  # pylint: disable=import-outside-toplevel
  for item in overrides:
    key, _, value = item.partition('=')
    if '.' not in key and key in ('bike', 'terrain', 'rider'):
      cfg[key] = config_lib.load_config(key, value)
    else:
      OmegaConf.update(cfg, key, yaml.safe_load(value) if value else None,
                       merge=False)
  return cfg


if __name__ == '__main__':
  sys.exit(main())
