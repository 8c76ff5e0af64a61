"""`bikestunts-plot`: learning curves of a study, Figure 12 style.

    bikestunts-plot root=multirun/<date>/balance_steer out=fig12.png
    bikestunts-plot root=/tmp/study/balance_steer tag=value/best_ever \
        spread=std out=study.png 'title="balance_steer, 3 seeds"'

Reads the TensorBoard event files of every run under `root`, laid out as
<root>/<algo>/seed_<n>/tb/ (what `bikestunts-train -m` writes; the `tb/`
level is optional), groups the runs by algorithm (the folder above
seed_<n>) and draws one panel per algorithm on a shared y axis: the policy
value against generation, each seed a thin line, the mean across seeds a
thick line with the spread (min-max or +-std) shaded.

    bikestunts-plot root=/tmp/ppo_study x=wall_time tag=value/best_ever

`x=wall_time` or `x=sim_steps` instead puts every algorithm on one axis of
the run's wall time (s) or control steps simulated (evaluation and PPO's
own rollouts): each seed a thin step line, each algorithm's mean across
seeds (of the last value reached by then) a thick one.
"""

from __future__ import annotations

import dataclasses
import os
import re
import sys
from typing import Dict, List, Optional, Sequence

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli

APP = 'bikestunts-plot'
SEED_DIR = re.compile(r'^seed_(\d+)$')

# Panel titles as in the paper's Figure 12; unknown algos keep their name.
TITLES = {
    'cma': 'CMA',
    'neat_fixed': 'NEAT without augmenting topology',
    'neat': 'NEAT',
    'ppo': 'PPO (Stable-Baselines3)',
}
ORDER = ('cma', 'neat_fixed', 'neat')  # left to right, as in the paper
# x axes: the tag each run's x values come from (None: the generation).
X_TAGS = {'generation': None, 'wall_time': 'perf/wall_time_s',
          'sim_steps': 'perf/sim_steps'}
X_LABELS = {'generation': 'generation', 'wall_time': 'wall time (s)',
            'sim_steps': 'control steps simulated'}


@dataclasses.dataclass
class AlgoCurves:
  """One algorithm's curves, aligned on generation.

  Attributes:
    algo: Algorithm folder name.
    seeds: Seed of each row of `values`.
    generations: Generation of each column (the generations every seed has).
    values: [num_seeds, num_generations] scalar values.
    x: [num_seeds, num_generations] each seed's x value (wall time or
      steps) at each generation; None on the generation axis.
  """
  algo: str
  seeds: List[int]
  generations: np.ndarray
  values: np.ndarray
  x: Optional[np.ndarray] = None

  def mean_at(self, grid: np.ndarray) -> np.ndarray:
    """The mean across seeds of each seed's last value at x <= grid
    (NaN where a seed has none yet)."""
    rows = []
    for xs, vs in zip(self.x, self.values):
      k = np.searchsorted(xs, grid, side='right') - 1
      rows.append(np.where(k >= 0, vs[np.maximum(k, 0)], np.nan))
    return np.nanmean(np.asarray(rows), axis=0)

  @property
  def mean(self) -> np.ndarray:
    return self.values.mean(axis=0)

  @property
  def std(self) -> np.ndarray:
    return self.values.std(axis=0)

  @property
  def min(self) -> np.ndarray:
    return self.values.min(axis=0)

  @property
  def max(self) -> np.ndarray:
    return self.values.max(axis=0)

  @property
  def final(self) -> np.ndarray:
    """Last-generation value of each seed."""
    return self.values[:, -1]


def find_runs(root: str) -> Dict[str, Dict[int, str]]:
  """Run folders under `root`, by algo then seed.

  Args:
    root: Folder searched recursively for seed_<n> folders.

  Returns:
    {algo: {seed: run_dir}}, algo being the name of seed_<n>'s parent.
  """
  runs: Dict[str, Dict[int, str]] = {}
  for dirpath, dirnames, _ in os.walk(root):
    match = SEED_DIR.match(os.path.basename(dirpath))
    if match:
      algo = os.path.basename(os.path.dirname(dirpath))
      runs.setdefault(algo, {})[int(match.group(1))] = dirpath
      dirnames[:] = []  # no runs inside a run
  return runs


def read_scalars(run_dir: str, tag: str) -> Dict[int, float]:
  """{step: value} of one tag in a run's event files (`tb/` or the run dir).

  On repeated steps (a resumed run) the last written value wins.
  """
  # pylint: disable=import-outside-toplevel
  from tensorboard.backend.event_processing import event_accumulator
  log_dir = os.path.join(run_dir, 'tb')
  if not os.path.isdir(log_dir):
    log_dir = run_dir
  acc = event_accumulator.EventAccumulator(
      log_dir, size_guidance={event_accumulator.SCALARS: 0})
  acc.Reload()
  if tag not in acc.Tags().get('scalars', []):
    return {}
  return {e.step: float(e.value) for e in acc.Scalars(tag)}


def load_curves(root: str, tag: str = 'value/best',
                x: str = 'generation') -> Dict[str, AlgoCurves]:
  """Aggregated curves of every algorithm under `root`.

  Seeds are truncated to the generations all of them have (a run still
  going, or stopped early by `patience`, shortens its algorithm's curves);
  runs without the tag are skipped.

  Args:
    root: Study folder, e.g. multirun/<date>/balance_steer.
    tag: Scalar tag, e.g. value/best or value/best_ever.
    x: 'generation', 'wall_time' or 'sim_steps' (`X_TAGS`).

  Returns:
    {algo: AlgoCurves}, in Figure 12 order (cma, neat_fixed, neat, others).
  """
  curves = {}
  x_tag = X_TAGS[x]
  for algo, seeds in find_runs(root).items():
    series = {s: read_scalars(d, tag) for s, d in sorted(seeds.items())}
    xs = {s: read_scalars(seeds[s], x_tag) if x_tag else v
          for s, v in series.items()}
    series = {s: v for s, v in series.items() if v and xs[s]}
    if not series:
      continue
    common = sorted(set.intersection(*(set(v) & set(xs[s])
                                       for s, v in series.items())))
    if not common:
      continue
    curves[algo] = AlgoCurves(
        algo=algo, seeds=list(series),
        generations=np.asarray(common),
        values=np.asarray([[v[g] for g in common] for v in series.values()]),
        x=None if x_tag is None else np.asarray(
            [[xs[s][g] for g in common] for s in series]))
  rank = {a: i for i, a in enumerate(ORDER)}
  return dict(sorted(curves.items(),
                     key=lambda kv: (rank.get(kv[0], len(ORDER)), kv[0])))


def plot_curves(curves: Dict[str, AlgoCurves], out: str,
                tag: str = 'value/best', spread: str = 'minmax',
                title: Optional[str] = None, x: str = 'generation') -> str:
  """Draws one panel per algorithm (or, with an `x` of time, one panel of
  all algorithms) into a PNG.

  Args:
    curves: From `load_curves`.
    out: PNG path.
    tag: The plotted tag (y label).
    spread: 'minmax' or 'std' (shaded band around the mean).
    title: Figure title.
    x: The x axis (`X_TAGS`), as `curves` were loaded.

  Returns:
    out.
  """
  import matplotlib  # pylint: disable=import-outside-toplevel
  matplotlib.use('Agg')
  import matplotlib.pyplot as plt  # pylint: disable=import-outside-toplevel
  from matplotlib import ticker  # pylint: disable=import-outside-toplevel
  if not curves:
    raise ValueError('no runs to plot')
  if spread not in ('minmax', 'std'):
    raise ValueError(f"spread must be 'minmax' or 'std' (got {spread!r})")
  if x != 'generation':
    return _plot_on_one_axis(plt, curves, out, tag, title, x)
  fig, axes = plt.subplots(1, len(curves), sharey=True, squeeze=False,
                           figsize=(4.2 * len(curves), 3.6))
  for ax, c in zip(axes[0], curves.values()):
    for row in c.values:
      ax.plot(c.generations, row, color='0.55', lw=0.7)
    if spread == 'std':
      lo, hi, label = c.mean - c.std, c.mean + c.std, 'mean $\\pm$ std'
    else:
      lo, hi, label = c.min, c.max, 'min-max'
    ax.fill_between(c.generations, lo, hi, color='C0', alpha=0.2, lw=0,
                    label=label)
    ax.plot(c.generations, c.mean, color='C0', lw=2, label='mean')
    n = len(c.seeds)
    ax.set_title(f"{TITLES.get(c.algo, c.algo)} ({n} seed{'s' * (n != 1)})")
    ax.set_xlabel('generation')
    ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
    ax.grid(alpha=0.3)
  axes[0][0].set_ylabel(f'policy value ({tag})')
  axes[0][0].legend(loc='lower right', fontsize=8)
  if title:
    fig.suptitle(title)
  fig.tight_layout()
  return _save(plt, fig, out)


def _plot_on_one_axis(plt, curves, out, tag, title, x):
  fig, ax = plt.subplots(figsize=(6.4, 4.0))
  end = min(float(c.x[:, -1].min()) for c in curves.values())
  grid = np.linspace(0.0, end, 200)
  for k, c in enumerate(curves.values()):
    color = f'C{k}'
    for xs, vs in zip(c.x, c.values):
      ax.step(xs, vs, where='post', color=color, lw=0.6, alpha=0.5)
    n = len(c.seeds)
    ax.plot(grid, c.mean_at(grid), color=color, lw=2,
            label=f"{TITLES.get(c.algo, c.algo)} ({n} seed{'s' * (n != 1)})")
  ax.set_xlabel(X_LABELS[x])
  ax.set_ylabel(f'policy value ({tag})')
  ax.grid(alpha=0.3)
  ax.legend(loc='lower right', fontsize=8)
  if title:
    ax.set_title(title)
  fig.tight_layout()
  return _save(plt, fig, out)


def _save(plt, fig, out: str) -> str:
  os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
  fig.savefig(out, dpi=120)
  plt.close(fig)
  return out


def main(argv: Optional[Sequence[str]] = None) -> int:
  """Console entry point; prints the final value per algo and seed."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    args = cli.options('plot', cli.parse(
        argv, help_text=cli.usage(__doc__, 'plot')))
    if args.spread not in ('minmax', 'std'):
      raise config_lib.ConfigError(f'spread={config_lib.show(args.spread)}: '
                                   "must be 'minmax' or 'std'")
    if args.x not in X_TAGS:
      raise config_lib.ConfigError(f'x={config_lib.show(args.x)}: valid: '
                                   f'{list(X_TAGS)}')
    if not isinstance(args.root, str) or not os.path.isdir(args.root):
      raise config_lib.ConfigError(f'root={args.root}: no such folder')
    curves = load_curves(args.root, args.tag, args.x)
    if not curves:
      raise config_lib.ConfigError(f'no runs with tag {args.tag} under '
                                   f'root={args.root}')
    title = None if args.title is None else str(args.title)
    plot_curves(curves, args.out, tag=args.tag, spread=args.spread,
                title=title, x=args.x)
  for c in curves.values():
    finals = ', '.join(f'seed_{s}: {v:.1f}' for s, v in zip(c.seeds, c.final))
    print(f'{c.algo:12s} gen {int(c.generations[-1])}  mean {c.final.mean():.1f}'
          f'  ({finals})')
  print(f'wrote {args.out}')
  return 0


if __name__ == '__main__':
  sys.exit(main())
