"""`bikestunts-bench`: simulation speed, written into docs/performance.md.

Three sections (`bench.cycles` and `bench.rollout` hold the measurements):
bare bicycles stepped with `mujoco.mj_step`; bicycle + rider control steps
(IK, control layer, physics); and the framework's episode loop against a
bare loop with the same policy, plus one generation under `mujoco.batch`
against the process pool.

Usage (options in conf/bench.yaml)::

  bikestunts-bench [steps=20000] [rider_steps=2000] [sections=[rider]] \
      [repeats=3] [out=docs/performance.md]
"""

from __future__ import annotations

import os
import platform
import shlex
import sys
from typing import Optional, Sequence

import mujoco

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
from bikestunts.framework.bench import baseline
from bikestunts.framework.bench import cycles
from bikestunts.framework.bench import rollout as bench_rollout

APP = 'bikestunts-bench'
SECTIONS = ('bicycles', 'rider', 'rollout')


def check(args) -> None:
  """The options of conf/bench.yaml; raises ConfigError."""
  for key in ('steps', 'segment', 'repeats', 'rider_segment', 'rollout_seeds',
              'batch_steps', 'batch_workers', 'baseline_rounds'):
    config_lib.check_int(key, args[key], 1)
  for key in ('rider_steps', 'rollout_steps', 'rollout_check',
              'batch_candidates'):
    config_lib.check_int(key, args[key], 0)
  config_lib.check_positive('speed', args.speed)
  unknown = sorted(set(args.sections) - set(SECTIONS))
  if unknown:
    raise config_lib.ConfigError(f'sections={list(args.sections)}: unknown '
                                 f'{unknown}; valid: {list(SECTIONS)}')
  if isinstance(args.bikes, str):
    args.bikes = [args.bikes]
  unknown = sorted(set(args.bikes or ()) - set(cycles.bike_configs()))
  if unknown:
    raise config_lib.ConfigError(f'bikes={list(args.bikes)}: unknown bike(s) '
                                 f'{unknown}; valid: {cycles.bike_configs()}')
  if args.baseline is not None and not isinstance(args.baseline, str):
    raise config_lib.ConfigError(
        f'baseline={config_lib.show(args.baseline)}: must be a git ref (a '
        'commit, tag or branch of this repository); a commit hash that reads '
        "as a number (368e637 is 368 x 10^637) goes in quotes, "
        "baseline=\"'368e637'\", or with more of its digits")
  if args.out is not None and not isinstance(args.out, str):
    raise config_lib.ConfigError(f'out={config_lib.show(args.out)}: must be '
                                 'a markdown file path')


def main(argv: Optional[Sequence[str]] = None) -> int:
  """Console entry point."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    args = cli.options('bench', cli.parse(
        argv, help_text=cli.usage(__doc__, 'bench')))
    check(args)
    _run(args, argv)
  return 0


def _run(args, argv: Sequence[str]) -> None:
  """Runs the asked sections and rewrites them in `args.out`."""
  names = list(args.bikes or cycles.bike_configs())
  out = args.out or cycles.REPO_DOCS
  results = []
  for name in names if 'bicycles' in args.sections else []:
    r = cycles.bench_bike(name, args.steps, args.speed, args.segment, args.repeats)
    print(f"{name:>14s}: {r['rate']:10,.0f} steps/s  RTF {r['rtf']:7.1f}  "
          f"(dt {r['timestep']:g} s)")
    results.append(r)
  rider_results = []
  if args.rider_steps > 0 and 'rider' in args.sections:
    rider_results = cycles.bench_riders([n for n in names if n in cycles.rider_bikes()],
                                 args.rider_steps, args.speed,
                                 args.rider_segment, args.repeats)
    for r in rider_results:
      print(f"{r['bike'] + ' + rider':>22s}: {r['rate']:8,.0f} control "
            f"steps/s best, {r['median_rate']:6,.0f} median  RTF "
            f"{r['rtf']:5.1f}  IK {r['ik_us']:5.0f} us  control "
            f"{r['control_us']:4.0f} us  physics {r['physics_us']:5.0f} us  "
            f"framework/bare {r['ratio']:.2f}")
  command = ' '.join([APP] + [shlex.quote(a) for a in argv])
  if results:
    cycles.update_doc(out, cycles.render_section(results, command, args.speed,
                                        args.segment, args.repeats))
  if rider_results:
    cycles.update_doc(out, cycles.render_rider_section(
        rider_results, command, args.speed, args.rider_segment),
        cycles.RIDER_SECTION)
  if args.rollout_steps > 0 and 'rollout' in args.sections:
    _rollout_section(args, command, out)
  if args.baseline is not None:
    _baseline_section(args, names, command, out)
  print(f'updated {os.path.abspath(out)}')


def _rollout_section(args, command: str, out: str) -> None:
  """Runs and writes the framework vs bare loop (and batch) section."""
  cfg = bench_rollout.default_config()
  loops = bench_rollout.bench_loops(cfg, args.rollout_steps,
                                    list(range(args.rollout_seeds)),
                                    args.repeats, args.rollout_check)
  print(f"rollout: framework {loops['framework']:,.0f}  bare "
        f"{loops['bare']:,.0f}  physics only {loops['physics']:,.0f} "
        f"control steps/s; framework/bare {loops['ratio']:.2f} (wall), "
        f"{loops['ratio_cpu']:.2f} (CPU); max obs diff "
        f"{loops['max_obs_diff']:.1e}")
  generation = None
  if args.batch_candidates > 0:
    generation = bench_rollout.bench_generation(
        cfg, args.batch_candidates, args.batch_steps, args.repeats,
        args.batch_workers)
    print('generation: ' + '  '.join(
        f'{k} {generation[k]:,.0f}'
        for k in ('batch', 'batch_1thread', 'process', 'serial'))
          + ' candidate control steps/s')
  versions = (f'- Python {platform.python_version()}, '
              f'MuJoCo {mujoco.__version__}')
  cycles.update_doc(out, bench_rollout.render_section(
      loops, generation, command, cycles.machine_line(), versions),
             bench_rollout.SECTION)


def _baseline_section(args, names, command: str, out: str) -> None:
  """Times this code against `args.baseline`, interleaved, and writes it."""
  try:
    results = baseline.compare(
        args.baseline, [n for n in names if n in cycles.rider_bikes()],
        rounds=args.baseline_rounds, rider_steps=args.rider_segment,
        rollouts=args.rollout_seeds if args.rollout_steps > 0 else 0,
        speed=args.speed)
  except ValueError as e:
    raise config_lib.ConfigError(str(e)) from e
  for name, r in results.items():
    print(f"{name:>24s}: baseline {r['old_median']:7,.0f}  this code "
          f"{r['new_median']:7,.0f} control steps/s (median)  speed-up "
          f"{r['ratio']:.2f}x  same result: {r['same']}")
  cycles.update_doc(out, baseline.render_section(results, args.baseline,
                                                 command), baseline.SECTION)


if __name__ == '__main__':
  sys.exit(main())
