"""`bikestunts-bench`: simulation speed, written into docs/performance.md.

Three sections (`bench.cycles` and `bench.rollout` hold the measurements):
bare bicycles stepped with `mujoco.mj_step`; bicycle + rider control steps
(IK, control layer, physics); and the framework's episode loop against a
bare loop with the same policy, plus one generation under `mujoco.batch`
against the process pool.

Usage::

  bikestunts-bench --steps 20000 --rider-steps 2000 [--out docs/performance.md]
"""

from __future__ import annotations

import argparse
import os
import platform
import shlex
import sys
from typing import Optional, Sequence

import mujoco

from bikestunts.framework.bench import cycles
from bikestunts.framework.bench import rollout as bench_rollout

def main(argv: Optional[Sequence[str]] = None) -> None:
  """Console entry point."""
  parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
  parser.add_argument('--steps', type=int, default=20000,
                      help='timed steps per bike')
  parser.add_argument('--segment', type=int, default=1000,
                      help='steps between resets to the rolling start')
  parser.add_argument('--speed', type=float, default=4.0, help='m/s')
  parser.add_argument('--repeats', type=int, default=3,
                      help='timed runs per bike; the median is reported')
  parser.add_argument('--bikes', nargs='*', default=None,
                      help='bike config names (default: all in conf/bike)')
  parser.add_argument('--rider-steps', type=int, default=2000,
                      help='timed control steps per bike with a rider '
                      '(0: skip the rider section)')
  parser.add_argument('--rider-segment', type=int, default=100,
                      help='control steps between resets to the rolling '
                      'start')
  parser.add_argument('--rollout-steps', type=int, default=1000,
                      help='episode length for the framework vs bare loop '
                      'section (0: skip it)')
  parser.add_argument('--rollout-seeds', type=int, default=3,
                      help='episodes (seeds 0..n-1) per repeat')
  parser.add_argument('--rollout-check', type=int, default=300,
                      help='control steps over which the two loops are '
                      'checked to follow the same trajectory')
  parser.add_argument('--batch-candidates', type=int, default=16,
                      help='candidates of the mujoco.batch vs process pool '
                      'generation (0: skip it)')
  parser.add_argument('--batch-steps', type=int, default=300,
                      help='control steps of each candidate episode')
  parser.add_argument('--batch-workers', type=int, default=2,
                      help='threads (batch) and processes (pool)')
  parser.add_argument('--sections', nargs='*',
                      default=['bicycles', 'rider', 'rollout'],
                      choices=['bicycles', 'rider', 'rollout'],
                      help='sections to run and rewrite (default: all)')
  parser.add_argument('--out', default=cycles.REPO_DOCS,
                      help='markdown file whose bench sections are rewritten')
  args = parser.parse_args(argv)
  names = args.bikes or cycles.bike_configs()
  unknown = sorted(set(names) - set(cycles.bike_configs()))
  if unknown:
    parser.error(f'unknown bike(s) {unknown}; valid: {cycles.bike_configs()}')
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
  argv_shown = list(sys.argv[1:] if argv is None else argv)
  command = ' '.join(['bikestunts-bench']
                     + [shlex.quote(a) for a in argv_shown])
  if results:
    cycles.update_doc(args.out, cycles.render_section(results, command, args.speed,
                                        args.segment, args.repeats))
  if rider_results:
    cycles.update_doc(args.out, cycles.render_rider_section(
        rider_results, command, args.speed, args.rider_segment),
        cycles.RIDER_SECTION)
  if args.rollout_steps > 0 and 'rollout' in args.sections:
    _rollout_section(args, command)
  print(f'updated {os.path.abspath(args.out)}')


def _rollout_section(args, command: str) -> None:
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
  cycles.update_doc(args.out, bench_rollout.render_section(
      loops, generation, command, cycles.machine_line(), versions),
             bench_rollout.SECTION)


if __name__ == '__main__':
  main()
