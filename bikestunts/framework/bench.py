"""`bikestunts-bench`: simulation speed of every bicycle config.

For each ``conf/bike/*.yaml``, on flat ground with the default
`scene.SimOptions`, the bike is set rolling at `--speed` and stepped with
`mujoco.mj_step` in a single process; it is reset to the rolling start every
`--segment` steps so that a falling bike does not skew the figures (resets
are not timed). Reports steps per second (one core) and the real-time factor
(steps/s x timestep), and rewrites the marked section of `docs/performance.md`.

Usage::

  bikestunts-bench --steps 20000 [--out docs/performance.md]
"""

from __future__ import annotations

import argparse
import glob
import os
import platform
import re
import shlex
import sys
import time
from typing import List, Optional, Sequence

import mujoco
import numpy as np
from omegaconf import OmegaConf

from bikestunts.framework import physics as physics_lib
from bikestunts.framework import scene as scene_lib

CONF_DIR = os.path.join(os.path.dirname(os.path.dirname(__file__)), 'conf')
REPO_DOCS = os.path.join(os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__)))), 'docs', 'performance.md')
SECTION = 'bench:bicycles'


def bike_configs() -> List[str]:
  """Names of the bike configs in conf/bike/, sorted."""
  return sorted(os.path.splitext(os.path.basename(p))[0]
                for p in glob.glob(os.path.join(CONF_DIR, 'bike', '*.yaml')))


def load_bike(name: str) -> dict:
  path = os.path.join(CONF_DIR, 'bike', f'{name}.yaml')
  return OmegaConf.to_container(OmegaConf.load(path), resolve=True)


def bench_bike(name: str, steps: int, speed: float, segment: int,
               repeats: int = 3) -> dict:
  """Times `steps` mj_step calls of bike `name` rolling on flat ground.

  The reported rate is the median over `repeats` runs.
  """
  scene = scene_lib.build(load_bike(name), {'kind': 'flat'}, decorate=False)
  physics = physics_lib.BikePhysics.from_scene(scene)
  m, d = physics.model.ptr, physics.data.ptr
  rates = []
  for _ in range(repeats):
    elapsed, done = 0.0, 0
    while done < steps:
      physics.set_rolling(speed)
      n = min(segment, steps - done)
      t0 = time.perf_counter()
      for _ in range(n):
        mujoco.mj_step(m, d)
      elapsed += time.perf_counter() - t0
      done += n
    rates.append(steps / elapsed)
  rate = float(np.median(rates))
  return dict(bike=name, timestep=m.opt.timestep, steps=steps, nv=m.nv,
              rate=rate, rtf=rate * m.opt.timestep)


def cpu_model() -> str:
  try:
    with open('/proc/cpuinfo') as f:
      for line in f:
        if line.startswith('model name'):
          return line.split(':', 1)[1].strip()
  except OSError:
    pass
  return platform.processor() or 'unknown'


def render_section(results: Sequence[dict], command: str, speed: float,
                   segment: int, repeats: int) -> str:
  lines = [
      f'<!-- {SECTION} -->',
      '## Bicycle simulation speed',
      '',
      f'Each bike config on flat ground, rolling at {speed:g} m/s, no rider, no decorative geometry (as in training), '
      'default `SimOptions` (implicitfast, elliptic cones, Newton); single '
      'process, `mujoco.mj_step` on one core, reset to the rolling start '
      f'every {segment} steps (resets untimed); median of {repeats} runs.',
      '',
      f'- Machine: {cpu_model()}, {os.cpu_count()} cores (shared with other '
      'jobs, so figures are indicative)',
      f'- Python {platform.python_version()}, MuJoCo {mujoco.__version__}',
      f'- Command: `{command}`',
      '',
      '| bike | nv | timestep (s) | steps | steps/s (1 core) '
      '| real-time factor |',
      '|---|---:|---:|---:|---:|---:|',
  ]
  for r in results:
    lines.append(f"| {r['bike']} | {r['nv']} | {r['timestep']:g} | "
                 f"{r['steps']} | {r['rate']:,.0f} | {r['rtf']:,.1f} |")
  lines.append(f'<!-- /{SECTION} -->')
  return '\n'.join(lines) + '\n'


def update_doc(path: str, section: str) -> None:
  """Replaces the marked section of `path` (appends it if absent)."""
  text = ''
  if os.path.exists(path):
    with open(path) as f:
      text = f.read()
  if not text:
    text = '# Performance\n\nMeasured figures; each section is rewritten by ' \
           'the tool named in it.\n\n'
  pattern = re.compile(rf'<!-- {re.escape(SECTION)} -->.*?'
                       rf'<!-- /{re.escape(SECTION)} -->\n?', re.S)
  if pattern.search(text):
    text = pattern.sub(lambda _: section, text, count=1)
  else:
    text = text.rstrip('\n') + '\n\n' + section
  os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
  with open(path, 'w') as f:
    f.write(text)


def main(argv: Optional[Sequence[str]] = None) -> None:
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
  parser.add_argument('--out', default=REPO_DOCS,
                      help='markdown file whose bench section is rewritten')
  args = parser.parse_args(argv)
  names = args.bikes or bike_configs()
  unknown = sorted(set(names) - set(bike_configs()))
  if unknown:
    parser.error(f'unknown bike(s) {unknown}; valid: {bike_configs()}')
  results = []
  for name in names:
    r = bench_bike(name, args.steps, args.speed, args.segment, args.repeats)
    print(f"{name:>14s}: {r['rate']:10,.0f} steps/s  RTF {r['rtf']:7.1f}  "
          f"(dt {r['timestep']:g} s)")
    results.append(r)
  argv_shown = list(sys.argv[1:] if argv is None else argv)
  command = ' '.join(['bikestunts-bench']
                     + [shlex.quote(a) for a in argv_shown])
  update_doc(args.out, render_section(results, command, args.speed,
                                      args.segment, args.repeats))
  print(f'updated {os.path.abspath(args.out)}')


if __name__ == '__main__':
  main()
