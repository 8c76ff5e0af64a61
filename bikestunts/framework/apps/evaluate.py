"""`bikestunts-eval`: score a saved policy on fresh initial states.

    bikestunts-eval policy=outputs/balance_steer/neat/seed_0/best.policy \\
        episodes=100 seed=123 [workers=N] [config=<run.yaml>] \\
        [record=<file.npz>] [bike=bmx terrain=bumpy task.horizon=2000 ...]

The task, cycle, terrain and rider come from the `run.yaml` that
bikestunts-train wrote beside the policy (or `config=`). The app's own
options are in conf/eval.yaml; every other argument changes that config
(`terrain=bumpy` loads conf/terrain/bumpy.yaml, `task.horizon=2000` changes
a value; apps/runs.py). The episodes run through an evaluator, as training's
candidates do: `evaluator=process` (the default, all cores; `workers=N`
processes, `workers=1` this process), `serial` or `ray`. The results are
the same for any worker count, and an episode that raises is counted in
`failures` (not a success, 0 s upright, the evaluator's failed_value as its
return). The last line printed is JSON with `success_rate`, `mean_return`,
`mean_upright_s`, `fell`, `diverged`, `failures`, `mean_abs_<state>`, the
stunt outcomes' means over the episodes that ran (`outcome/<name>`,
tasks/outcomes.py) and the fraction of all episodes meeting each of the
task's success criteria (`passed/<criterion>`). `record=<file.npz>` saves
every episode's trajectory (docs/recording.md).
"""

from __future__ import annotations

import dataclasses
import json
import os
import sys
from typing import Any, Dict, Optional, Sequence

import hydra
import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
from bikestunts.framework.apps import runs
from bikestunts.framework.search import checks
from bikestunts.framework.search import evaluators
from bikestunts.tasks import rollout
from bikestunts.tasks import trajectory

APP = 'bikestunts-eval'
OPTIONS = ('policy', 'episodes', 'seed', 'workers', 'config', 'record')

# Evaluation seeds live apart from training's generation seeds.
EVAL_SALT = 0xE7A1


@dataclasses.dataclass
class EpisodeOutcome:
  """One evaluation episode, as an evaluator's objective.

  Its "candidates" are the episodes' seeds. Picklable: the config travels
  as JSON and the scene is built once per worker.
  """
  cfg_json: str
  policy: Any
  record: bool = False

  def __call__(self, seed: int, generation_seed: int):
    del generation_seed  # each episode has its own seed
    task, physics = rollout.build_once(self.cfg_json)
    rows = trajectory.Recorder() if self.record else None
    e = rollout.run_episode(task, physics, self.policy, seed, recorder=rows)
    info = dict(success=e.success, fallen=e.fallen, diverged=e.diverged,
                upright_s=e.upright_s, outcomes=e.outcomes,
                passed=task.criteria(),  # of the episode just run
                **{f'mean_abs_{k}': v for k, v in e.mean_abs.items()})
    if rows is not None:
      info['trajectory'] = rows.arrays()
    return e.ret, info


def evaluate(cfg: Dict[str, Any], policy, episodes: int, seed: int,
             evaluator: Optional[evaluators.Evaluator] = None,
             record: Optional[str] = None) -> Dict[str, Any]:
  """Runs `episodes` episodes from initial states drawn with `seed`.

  Args:
    cfg: The run's config (plain data).
    policy: The policy.
    episodes: Number of episodes.
    seed: Draws the episodes' initial states (salted with EVAL_SALT).
    evaluator: Runs the episodes (default: this process, serially).
    record: If given, the .npz path of every episode's trajectory (the
      episodes that raised have none).

  Returns:
    The summary; a failed episode (it raised) is not a success, was 0 s
    upright and returns the evaluator's failed_value; `mean_abs_*` average
    the episodes that ran.
  """
  evaluator = evaluator or evaluators.SerialEvaluator()
  seeds = rollout.episode_seeds(seed ^ EVAL_SALT, episodes)
  cfg_json = json.dumps(cfg, sort_keys=True)
  values = evaluator.map(EpisodeOutcome(cfg_json, policy, bool(record)),
                         seeds, seed ^ EVAL_SALT)
  ran = [info for info in evaluator.last_infos if info is not None]
  infos = [info or dict(success=False, upright_s=0.0, fallen=False,
                        diverged=False) for info in evaluator.last_infos]
  summary = dict(
      task=cfg['task']['name'], bike=cfg['bike']['name'],
      terrain=cfg['terrain']['name'], episodes=episodes, seed=seed,
      success_rate=float(np.mean([r['success'] for r in infos])),
      mean_return=float(np.mean(values)),
      mean_upright_s=float(np.mean([r['upright_s'] for r in infos])),
      fell=int(sum(r['fallen'] for r in infos)),
      diverged=int(sum(r['diverged'] for r in infos)),
      failures=evaluator.last_failures)
  for key in (ran[0] if ran else ()):
    if key.startswith('mean_abs_'):
      summary[key] = float(np.mean([r[key] for r in ran]))
  for key in (ran[0]['outcomes'] if ran else ()):
    summary[f'outcome/{key}'] = float(np.mean([r['outcomes'][key]
                                               for r in ran]))
  for key in (ran[0]['passed'] if ran else ()):
    summary[f'passed/{key}'] = float(np.mean(
        [bool(r and r['passed'][key]) for r in evaluator.last_infos]))
  if record:
    parts = []
    for k, info in enumerate(evaluator.last_infos):
      if info is not None:
        rows = dict(info['trajectory'])
        rows['episode'] = np.full(len(rows['episode']), k)
        parts.append(rows)
    task, _ = rollout.build_once(cfg_json)
    trajectory.save(record, parts, task.action_names)
  return summary


def make_evaluator(node: Dict[str, Any], workers: Optional[int]
                   ) -> evaluators.Evaluator:
  """The evaluator of `node` (conf/evaluator/*), with `workers=` applied:
  N processes of evaluator=process, 1 meaning this process."""
  checks.check_evaluator(node)
  process = node['_target_'].endswith('.ProcessEvaluator')
  if workers is not None:
    config_lib.check_int('workers', workers, 1)
    if not process:
      raise config_lib.ConfigError(
          f'workers={workers}: sets the processes of evaluator=process, not '
          f"of {node['_target_'].rsplit('.', 1)[-1]}")
    node = dict(node, workers=workers)
  if process and (node.get('workers') or evaluators.default_workers()) == 1:
    return evaluators.SerialEvaluator(node.get('failed_value', 0.0))
  return hydra.utils.instantiate(node)


def load_scored_run(opts, overrides, options: Sequence[str]):
  """(policy path, policy, run config, evaluator) of an app that scores a
  saved policy (eval, robustness): `opts.policy`, `opts.config` and
  `opts.workers` with the run-config `overrides`, all checked before any
  simulation."""
  path, policy = runs.load_policy(opts.policy)
  cfg = runs.run_config(path, opts.config)
  cfg.evaluator = config_lib.load_config('evaluator', 'process')
  cfg = cli.plain(runs.apply(cfg, overrides, options))
  task, _ = cli.check(rollout.build, cfg)
  runs.check_fits(policy, path, task)
  evaluator = cli.check(make_evaluator, cfg['evaluator'], opts.workers)
  return path, policy, cfg, evaluator


def main(argv: Optional[Sequence[str]] = None) -> int:
  """CLI entry point."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    mine, overrides = cli.split(
        cli.parse(argv, help_text=cli.usage(__doc__, 'eval')), OPTIONS)
    opts = cli.options('eval', mine)
    episodes = config_lib.check_int('episodes', opts.episodes, 1)
    seed = config_lib.check_int('seed', opts.seed, 0)
    path, policy, cfg, evaluator = load_scored_run(opts, overrides, OPTIONS)
    with evaluator:
      record = None
      if opts.record is not None:
        if not isinstance(opts.record, str):
          raise config_lib.ConfigError(
              f'record={config_lib.show(opts.record)}: must be a file path '
              '(.npz)')
        record = os.path.abspath(os.path.expanduser(opts.record))
      result = evaluate(cfg, policy, episodes, seed, evaluator, record)
      if record:
        result['record'] = record
  print(json.dumps(dict(policy=path, **result)))
  return 0


if __name__ == '__main__':
  sys.exit(main())
