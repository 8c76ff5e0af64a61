"""Scores each run's best policy as of a wall-clock time, on fresh starts.

    python tools/budget_curve.py /work/ppo_study/balance_steer \\
        --times 30 60 120 240 360 --episodes 100 --out docs/ppo_vs_search

For every run under the study folder (<algo>/seed_<n>/, as
`bikestunts-train -m experiment=ppo_vs_search` writes them), the best
policy as of time t is the last `history/best_<g>.policy` whose generation
g had ended by t (its `perf/wall_time_s`); it is scored by
`bikestunts-eval`'s own `evaluate` on `--episodes` fresh starts (seed 0).
Writes <out>/budget_curve.json (per algo, seed and time: the generation,
wall time, simulated steps, success rate and mean |handlebar error|) and
<out>/budget_curve.png (success and mean |handlebar error| against wall
time and against simulated control steps, every algorithm on one axis;
`--replot` redraws it from the JSON). A run's mean |error| averages the
episodes while they lasted: a policy that falls early has a small one.
"""

from __future__ import annotations

import argparse
import json
import os
import re

import numpy as np
import yaml

from bikestunts import policies
from bikestunts.framework.apps import evaluate
from bikestunts.framework.apps import plot
from bikestunts.framework.search import evaluators

HISTORY = re.compile(r'^best_(\d+)\.policy$')


def best_as_of(run_dir: str, saved, last_done: int):
  """(generation, policy path) of the best policy once generation
  `last_done` had ended, from the `saved` history generations."""
  kept = [g for g in saved if g <= last_done]
  if not kept:
    return None, None
  return kept[-1], os.path.join(run_dir, 'history',
                                f'best_{kept[-1]:04d}.policy')


def main() -> None:
  parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
  parser.add_argument('root')
  parser.add_argument('--times', type=float, nargs='+', required=True)
  parser.add_argument('--episodes', type=int, default=100)
  parser.add_argument('--workers', type=int, default=2)
  parser.add_argument('--out', required=True)
  parser.add_argument('--replot', action='store_true',
                      help='redraw <out>/budget_curve.png from its JSON')
  args = parser.parse_args()
  os.makedirs(args.out, exist_ok=True)
  if args.replot:
    with open(os.path.join(args.out, 'budget_curve.json')) as f:
      _figure(json.load(f), os.path.join(args.out, 'budget_curve.png'))
    return
  evaluator = evaluators.ProcessEvaluator(workers=args.workers)
  rows = []
  try:
    for algo, seeds in sorted(plot.find_runs(args.root).items()):
      for seed, run_dir in sorted(seeds.items()):
        with open(os.path.join(run_dir, 'run.yaml')) as f:
          cfg = yaml.safe_load(f)
        wall = plot.read_scalars(run_dir, 'perf/wall_time_s')
        steps = plot.read_scalars(run_dir, 'perf/sim_steps')
        saved = sorted(int(m.group(1)) for m in map(
            HISTORY.match, os.listdir(os.path.join(run_dir, 'history'))) if m)
        for t in args.times:
          done = [g for g, w in wall.items() if w <= t]
          generation, path = (best_as_of(run_dir, saved, max(done)) if done
                              else (None, None))
          if path is None:
            continue
          last = max(done)
          summary = evaluate.evaluate(cfg, policies.load(path),
                                      args.episodes, 0, evaluator)
          rows.append(dict(
              algo=algo, seed=seed, time_s=t, generation=generation,
              generations_done=last + 1, wall_time_s=wall[last],
              sim_steps=steps.get(last), success=summary['success_rate'],
              mean_abs_handlebar_error=summary.get(
                  'mean_abs_handlebar_error'),
              mean_upright_s=summary['mean_upright_s']))
          print(json.dumps(rows[-1]), flush=True)
  finally:
    evaluator.close()
  with open(os.path.join(args.out, 'budget_curve.json'), 'w') as f:
    json.dump(rows, f, indent=1)
  _figure(rows, os.path.join(args.out, 'budget_curve.png'))


def _figure(rows, out: str) -> None:
  """Success (top) and mean |handlebar error| (bottom) against wall-clock
  budget (left) and simulated control steps (right), one line per algo."""
  import matplotlib  # pylint: disable=import-outside-toplevel
  matplotlib.use('Agg')
  import matplotlib.pyplot as plt  # pylint: disable=import-outside-toplevel
  metrics = [('success', 'success on 100 fresh starts')]
  if any(r['mean_abs_handlebar_error'] is not None for r in rows):
    metrics.append(('mean_abs_handlebar_error', 'mean |handlebar error| (rad)'))
  fig, axes = plt.subplots(len(metrics), 2, sharey='row', squeeze=False,
                           figsize=(10, 3.6 * len(metrics)))
  for k, algo in enumerate(sorted({r['algo'] for r in rows})):
    mine = [r for r in rows if r['algo'] == algo]
    times = sorted({r['time_s'] for r in mine})
    steps = [np.mean([r['sim_steps'] for r in mine if r['time_s'] == t])
             for t in times]
    for row, (key, _) in zip(axes, metrics):
      mean = [np.mean([r[key] for r in mine if r['time_s'] == t])
              for t in times]
      for r in mine:
        row[0].plot(r['time_s'], r[key], '.', color=f'C{k}', alpha=0.4)
        row[1].plot(r['sim_steps'], r[key], '.', color=f'C{k}', alpha=0.4)
      label = plot.TITLES.get(algo, algo)
      row[0].plot(times, mean, '-o', color=f'C{k}', label=label)
      row[1].plot(steps, mean, '-o', color=f'C{k}', label=label)
  for row, (_, label) in zip(axes, metrics):
    row[0].set_ylabel(label)
    row[1].set_xscale('log')
    for ax in row:
      ax.grid(alpha=0.3)
  axes[-1][0].set_xlabel('wall-clock budget (s, 2 cores)')
  axes[-1][1].set_xlabel('control steps simulated')
  axes[0][0].legend(loc='best', fontsize=8)
  fig.tight_layout()
  fig.savefig(out, dpi=120)
  plt.close(fig)


if __name__ == '__main__':
  main()
