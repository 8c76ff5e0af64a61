"""`bikestunts-robustness`: the lowest torque limits a policy still works
with (the paper's Table 4, the values in parentheses, and its ratio).

    bikestunts-robustness policy=zoo:curb [episodes=20] [seed=1] \\
        [iterations=6] [keep=0.9] [groups=[knee,hip]] [workers=N] \\
        [out=curb.json] [run-config overrides ...]

The paper lowers each task's torque limits for simulation only, keeping the
learned policy, "until the rider can no longer maintain balance". Here a
setting *works* while its success rate on `episodes` fresh episodes (the
same initial states at every setting, drawn as bikestunts-eval draws them)
is at least `keep` times the rate at the learning limits. Each joint group
in turn is bisected between 0 and its learning limit with the others at
their learning values (`iterations` steps); then all groups are lowered
together: first to their own lowest values at once and, if that fails, by
bisecting a blend between those and the learning limits. The ratio is the
paper's: 1 - mean(lowest limits) / mean(learning limits) over the eight
groups. An episode that diverges at a low limit fails; it does not stop the
study.

Prints a line per setting tried, the Table 4 row (`learning (lowest)` per
group, then the ratio) and, last, a JSON line: `baseline_success`,
`threshold`, `learning`, `lowest`, `ratio`, `lowest_together`,
`ratio_together`, `trials` (every setting with its success rate).
"""

from __future__ import annotations

import json
import os
import sys
from typing import Callable, Dict, List, Mapping, Optional, Sequence

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
from bikestunts.framework.apps import evaluate
from bikestunts.framework.rider import model as rider_model

APP = 'bikestunts-robustness'
OPTIONS = ('policy', 'episodes', 'seed', 'iterations', 'keep', 'groups',
           'workers', 'config', 'out')
GROUPS = rider_model.GROUPS

Limits = Dict[str, float]


def ratio(learning: Mapping[str, float], lowest: Mapping[str, float]) -> float:
  """Table 4's ratio: 1 - mean(lowest) / mean(learning) over all groups
  (a group not lowered keeps its learning limit)."""
  total = sum(learning[g] for g in GROUPS)
  return 1.0 - sum(lowest.get(g, learning[g]) for g in GROUPS) / total


def lowest_limits(learning: Mapping[str, float],
                  works: Callable[[Limits], bool], groups: Sequence[str],
                  iterations: int) -> Dict[str, Limits]:
  """Bisects the torque limits at which `works` still holds.

  Args:
    learning: The learning limit of every group (assumed to work).
    works: Whether the policy works with these limits (every group given).
    groups: The groups to lower one by one.
    iterations: Bisection steps per group, and for the blend.

  Returns:
    'lowest': each of `groups` -> the lowest limit that worked with the
    others at their learning values (learning / 2^iterations if every
    step worked); 'together': every group's limit when all are lowered at
    once (the lowest values if they work together, else the lowest working
    blend toward the learning limits found by bisection).
  """
  learning = {g: float(learning[g]) for g in GROUPS}
  lowest = {}
  for group in groups:
    low, high = 0.0, learning[group]
    for _ in range(iterations):
      mid = 0.5 * (low + high)
      if works({**learning, group: mid}):
        high = mid
      else:
        low = mid
    lowest[group] = high

  def blend(alpha: float) -> Limits:
    return {g: lowest.get(g, v) + alpha * (v - lowest.get(g, v))
            for g, v in learning.items()}

  low, high = 0.0, 1.0
  if not works(blend(0.0)):
    for _ in range(iterations):
      mid = 0.5 * (low + high)
      if works(blend(mid)):
        high = mid
      else:
        low = mid
  else:
    high = 0.0
  return dict(lowest=lowest, together=blend(high))


def table_row(task: str, learning: Mapping[str, float],
              lowest: Mapping[str, float], value: float) -> str:
  """A Markdown row in Table 4's form: `learning (lowest)` per group."""
  cells = [f'{learning[g]:g} ({lowest[g]:.4g})' if g in lowest
           else f'{learning[g]:g} (-)' for g in GROUPS]
  return f'| {task} | ' + ' | '.join(cells) + f' | {value:.2f} |'


def study(cfg: Dict, policy, episodes: int, seed: int, iterations: int,
          keep: float, groups: Sequence[str], evaluator,
          log: Callable[[str], None] = lambda line: None) -> Dict:
  """Runs the study on the run config `cfg` (plain data); see the module
  docstring for what it measures and returns."""
  learning = {g: float(cfg['rider']['torque_limits'][g]) for g in GROUPS}
  trials: List[Dict] = []

  def success(limits: Limits) -> float:
    run = json.loads(json.dumps(cfg))
    run['rider']['torque_limits'] = dict(limits)
    rate = evaluate.evaluate(run, policy, episodes, seed,
                             evaluator)['success_rate']
    trials.append(dict(limits=dict(limits), success_rate=rate))
    return rate

  baseline = success(learning)
  if baseline == 0:
    raise config_lib.ConfigError(
        f'the policy succeeds in none of {episodes} episodes at its learning '
        'torque limits: there is nothing to lower (is it the task it was '
        'trained for?)')
  threshold = keep * baseline
  log(f'learning limits: success {baseline:.2f}; a setting works at '
      f'{threshold:.2f} or more')

  def works(limits: Limits) -> bool:
    rate = success(limits)
    lowered = ', '.join(f'{g} {v:.4g}' for g, v in limits.items()
                        if v != learning[g])
    ok = rate >= threshold - 1e-12
    log(f'{lowered}: success {rate:.2f} ({"works" if ok else "fails"})')
    return ok

  found = lowest_limits(learning, works, groups, iterations)
  return dict(task=cfg['task']['name'], episodes=episodes, seed=seed,
              iterations=iterations, keep=keep, baseline_success=baseline,
              threshold=threshold, learning=learning, lowest=found['lowest'],
              ratio=ratio(learning, found['lowest']),
              lowest_together=found['together'],
              ratio_together=ratio(learning, found['together']),
              trials=trials)


def _check_options(opts) -> tuple:
  episodes = config_lib.check_int('episodes', opts.episodes, 1)
  seed = config_lib.check_int('seed', opts.seed, 0)
  iterations = config_lib.check_int('iterations', opts.iterations, 1)
  keep = float(opts.keep)
  if not 0 < keep <= 1:
    raise config_lib.ConfigError(f'keep={opts.keep}: must be in (0, 1]')
  groups = list(GROUPS) if opts.groups is None else opts.groups
  groups = [groups] if isinstance(groups, str) else list(groups)
  unknown = [g for g in groups if g not in GROUPS]
  if unknown or not groups:
    raise config_lib.ConfigError(
        f'groups={config_lib.show(opts.groups)}: unknown joint group '
        f'{unknown[0] if unknown else "(none given)"!s}; valid: '
        f'{list(GROUPS)}')
  if opts.out is not None and not isinstance(opts.out, str):
    raise config_lib.ConfigError(
        f'out={config_lib.show(opts.out)}: must be a file path (.json)')
  return episodes, seed, iterations, keep, groups


def main(argv: Optional[Sequence[str]] = None) -> int:
  """CLI entry point."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    mine, overrides = cli.split(
        cli.parse(argv, help_text=cli.usage(__doc__, 'robustness')), OPTIONS)
    opts = cli.options('robustness', mine)
    episodes, seed, iterations, keep, groups = _check_options(opts)
    path, policy, cfg, evaluator = evaluate.load_scored_run(opts, overrides,
                                                            OPTIONS)
    with evaluator:
      result = study(cfg, policy, episodes, seed, iterations, keep, groups,
                     evaluator, log=lambda line: print(line, flush=True))
  result = dict(policy=path, **result)
  print(table_row(result['task'], result['learning'], result['lowest'],
                  result['ratio']))
  if opts.out:
    out = os.path.abspath(os.path.expanduser(opts.out))
    with open(out, 'w') as f:
      json.dump(result, f, indent=1)
  print(json.dumps(result))
  return 0


if __name__ == '__main__':
  sys.exit(main())
