"""Speed of the simulation: bare bicycles, and bicycle + rider control steps.

For each ``conf/bike/*.yaml``, on flat ground with the default
`scene.SimOptions`, the bike is set rolling at `speed` and stepped with
`mujoco.mj_step` in a single process; it is reset to the rolling start every
`segment` steps so that a falling bike does not skew the figures (resets
are not timed). Reports steps per second (one core) and the real-time factor
(steps/s x timestep).

The rider section times bicycle + rider: every bike a rider can ride, with
`control.RiderControl` turning a constant command (handlebar 0, driven
wheel at `speed`) into servo targets through the IK once per control step,
then `RiderControl.advance` (`substeps` physics steps), timed in segments
of `rider_segment` control steps from a rolling start, the bikes taking
turns. Reports control steps per second (best and median segment), the
real-time factor at the control rate, the split of a control step (IK, the
rest of the control layer, physics) and the ratio to a bare
`mujoco.mj_step(m, d, substeps)` loop. `bikestunts-bench` (apps/bench.py)
runs these and `bench.rollout` and rewrites docs/performance.md.
"""

from __future__ import annotations

import contextlib
import glob
import os
import platform
import re
import time
from typing import List, Sequence

import mujoco
import numpy as np
from omegaconf import OmegaConf

from bikestunts.framework import config as config_lib
from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import pose as pose_lib
from bikestunts.framework.rider import control as rider_control
from bikestunts.framework.sim import scene as scene_lib

CONF_DIR = config_lib.CONF_DIR
# docs/performance.md of a source checkout (bikestunts/framework/bench/ -> root).
REPO_DOCS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))), 'docs', 'performance.md')
SECTION = 'bench:bicycles'
RIDER_SECTION = 'bench:rider'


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


def load_rider(name: str = 'adult') -> dict:
  path = os.path.join(CONF_DIR, 'rider', f'{name}.yaml')
  return OmegaConf.to_container(OmegaConf.load(path), resolve=True)


def rider_bikes() -> List[str]:
  """Bike configs a rider can ride (those with pedals)."""
  return [n for n in bike_configs() if load_bike(n)['drive']['kind'] != 'none']


@contextlib.contextmanager
def _timed_solve(totals: list):
  """Adds the time of every `pose.solve_into` call (the IK) made by the
  control layer to totals[0] while active."""
  solve = pose_lib.solve_into

  def timed(*args, **kwargs):
    t0 = time.perf_counter()
    try:
      return solve(*args, **kwargs)
    finally:
      totals[0] += time.perf_counter() - t0
  rider_control.pose_lib.solve_into = timed
  try:
    yield
  finally:
    rider_control.pose_lib.solve_into = solve


class _RiderBench:
  """Times control steps of bike `name` + rider riding on flat ground.

  Each call of `segment()` runs one segment of `segment` control steps from
  the rolling start three times: (1) the plain control loop
  (`RiderControl.step`) for the rate; (2) the same loop with the control
  layer (`apply`, with `pose.solve_into` timed inside it) and the physics
  (`advance`) timed apart, for the split; (3) a bare
  `mujoco.mj_step(m, d, substeps)` loop from the same start, for the
  framework's overhead. Every segment does the same work, so their spread
  is the machine's.
  """

  def __init__(self, name: str, speed: float, segment: int):
    scene = scene_lib.build(load_bike(name), {'kind': 'flat'}, load_rider(),
                            decorate=False)
    self.name, self.speed, self.steps = name, speed, segment
    self.physics = physics_lib.BikePhysics.from_scene(scene)
    self.control = rider_control.RiderControl(self.physics)
    self.command = rider_control.Command(handlebar=0.0, wheel_speed=speed)
    self.samples = {k: [] for k in ('loop', 'ik', 'control', 'physics',
                                    'bare')}

  def _start(self) -> None:
    rider_control.start_riding(self.physics, self.speed)
    self.control.reset()

  def segment(self) -> None:
    """Times one segment of each kind; appends per-step seconds."""
    control, command, n = self.control, self.command, self.steps
    m, d = self.physics.model.ptr, self.physics.data.ptr
    self._start()
    t0 = time.perf_counter()
    for _ in range(n):
      control.step(command)
    loop = time.perf_counter() - t0
    self._start()
    t_ik, t_ctl, t_phys = [0.0], 0.0, 0.0
    with _timed_solve(t_ik):
      for _ in range(n):
        t0 = time.perf_counter()
        control.apply(command)
        t1 = time.perf_counter()
        control.advance()
        t_ctl += t1 - t0
        t_phys += time.perf_counter() - t1
    self._start()
    control.apply(command)  # servo targets of the riding pose, held
    nsub = control.substeps
    t0 = time.perf_counter()
    for _ in range(n):
      mujoco.mj_step(m, d, nsub)
    bare = time.perf_counter() - t0
    for key, value in (('loop', loop), ('ik', t_ik[0]),
                       ('control', t_ctl - t_ik[0]), ('physics', t_phys),
                       ('bare', bare)):
      self.samples[key].append(value / n)

  def result(self) -> dict:
    """Best and median rate, median split, median framework / bare."""
    s = {k: np.asarray(v) for k, v in self.samples.items()}
    m, control = self.physics.model.ptr, self.control
    best, median = float(s['loop'].min()), float(np.median(s['loop']))
    return dict(bike=self.name, timestep=m.opt.timestep,
                substeps=control.substeps, control_dt=control.control_dt,
                steps=self.steps * len(s['loop']), nv=m.nv,
                rate=1.0 / best, median_rate=1.0 / median,
                rtf=control.control_dt / best,
                ik_us=float(np.median(s['ik'])) * 1e6,
                control_us=float(np.median(s['control'])) * 1e6,
                physics_us=float(np.median(s['physics'])) * 1e6,
                bare_rate=1.0 / float(np.median(s['bare'])),
                ratio=float(np.median(s['loop'] / s['bare'])))


def bench_riders(names: Sequence[str], steps: int, speed: float,
                 segment: int, repeats: int = 3) -> List[dict]:
  """Times `repeats` x `steps` control steps of each bike + rider.

  The bikes take turns segment by segment, so a slow spell of the machine
  falls on all of them alike. Reports the best segment (the code's cost, as
  `timeit` reports its minimum: slower segments are other jobs' doing), the
  median segment, the median split and the median of the per-segment
  framework / bare ratios (each pair timed back to back).
  """
  benches = [_RiderBench(name, speed, segment) for name in names]
  for _ in range(repeats * max(1, steps // segment)):
    for b in benches:
      b.segment()
  return [b.result() for b in benches]


def cpu_model() -> str:
  try:
    with open('/proc/cpuinfo') as f:
      for line in f:
        if line.startswith('model name'):
          return line.split(':', 1)[1].strip()
  except OSError:
    pass
  return platform.processor() or 'unknown'


def machine_line() -> str:
  """The doc's machine line, with the load average when the run ended."""
  try:
    load = ', load average {:.1f} at the end of the run'.format(
        os.getloadavg()[0])
  except OSError:
    load = ''
  return (f'- Machine: {cpu_model()}, {os.cpu_count()} cores (shared with '
          f'other jobs{load}, so figures are indicative)')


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
      machine_line(),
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


def render_rider_section(results: Sequence[dict], command: str,
                         speed: float, segment: int) -> str:
  lines = [
      f'<!-- {RIDER_SECTION} -->',
      '## Bicycle + rider control step',
      '',
      'Each bike config a rider can ride (it needs pedals), with the adult '
      f'rider, on flat ground, started riding at {speed:g} m/s '
      '(`rider_control.start_riding`); every control step '
      '`RiderControl.step` turns a constant command (handlebar 0, driven '
      f'wheel at {speed:g} m/s) into servo targets through '
      '`pose.solve_into` and '
      'advances the physics by `substeps` x timestep. No decorative '
      'geometry, default '
      '`SimOptions`; single process on one core. Timed in segments of '
      f'{segment} control steps from the rolling start (resets untimed), '
      f'{results[0]["steps"] // segment} segments ({results[0]["steps"]} '
      'control steps) per bike; the bikes take turns segment by segment, so '
      'a slow spell of the machine falls on all of them alike.',
      '',
      '- Best: the fastest segment, the code\'s cost on this core (as '
      '`timeit` reports its minimum: a slower run of the same work is other '
      'jobs\' doing). Median: the median segment, what a run at this time '
      'on this machine got.',
      '- Real-time factor: best control steps/s x control period.',
      '- Split (µs per control step, median segment, timed in a separate '
      'pass): IK = '
      '`pose.solve_into` (compiled); control = the rest of '
      '`RiderControl.apply` (targets, '
      'crank reference, servo and brake writes); physics = '
      '`RiderControl.advance()` (dm_control\'s legacy step on the raw '
      'pointers: `mj_step2`, `mj_step` x (substeps - 1), `mj_step1`, '
      'invalid-state check).',
      '- Bare: `mujoco.mj_step(m, d, substeps)` on the raw pointers from '
      'the same start with the servo targets held (median segment); '
      'framework / bare is the median over segments of the ratio of the '
      'time per control step, each pair timed back to back.',
      machine_line(),
      f'- Python {platform.python_version()}, MuJoCo {mujoco.__version__}',
      f'- Command: `{command}`',
      '',
      '| bike | nv | timestep (s) | substeps | control steps '
      '| control steps/s (1 core), best | median '
      '| real-time factor (100 Hz) '
      '| IK (µs) | control (µs) | physics (µs) '
      '| bare mj_step control steps/s | framework / bare |',
      '|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
  ]
  for r in results:
    lines.append(
        f"| {r['bike']} | {r['nv']} | {r['timestep']:g} | {r['substeps']} | "
        f"{r['steps']} | {r['rate']:,.0f} | {r['median_rate']:,.0f} | "
        f"{r['rtf']:,.1f} | {r['ik_us']:,.0f} | {r['control_us']:,.0f} | "
        f"{r['physics_us']:,.0f} | {r['bare_rate']:,.0f} | "
        f"{r['ratio']:.2f} |")
  lines.append(f'<!-- /{RIDER_SECTION} -->')
  return '\n'.join(lines) + '\n'


def update_doc(path: str, section: str, name: str = SECTION) -> None:
  """Replaces section `name` of `path` (appends it if absent)."""
  text = ''
  if os.path.exists(path):
    with open(path) as f:
      text = f.read()
  if not text:
    text = '# Performance\n\nMeasured figures; each section is rewritten by ' \
           'the tool named in it.\n\n'
  pattern = re.compile(rf'<!-- {re.escape(name)} -->.*?'
                       rf'<!-- /{re.escape(name)} -->\n?', re.S)
  if pattern.search(text):
    text = pattern.sub(lambda _: section, text, count=1)
  else:
    text = text.rstrip('\n') + '\n\n' + section
  os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
  with open(path, 'w') as f:
    f.write(text)
