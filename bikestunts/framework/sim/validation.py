"""Validation of the `whipple` bicycle against Meijaard et al. (2007).

`bikestunts-validate` (apps/validate.py) regenerates docs/validation.md and
the eigenvalue plot from `report`; the test suite calls the same functions.
"""

from __future__ import annotations

import dataclasses
import datetime
import math
import os
import platform
from typing import Callable, Dict, List, Optional, Sequence

import mujoco
import numpy as np

from bikestunts.framework.sim import bicycle as bicycle_lib
from bikestunts.framework.sim import linearize
from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.framework import config as config_lib

# Benchmark canonical matrices, M q'' + v C1 q' + (g K0 + v^2 K2) q = f
# (docs/reference/whipple-benchmark.md).
BENCH_M = np.array([[80.81722, 2.31941332208709],
                    [2.31941332208709, 0.29784188199686]])
BENCH_C1 = np.array([[0, 33.86641391492494],
                     [-0.85035641456978, 1.68540397397560]])
BENCH_K0 = np.array([[-80.95, -2.59951685249872],
                     [-2.59951685249872, -0.80329488458618]])
BENCH_K2 = np.array([[0, 76.59734589573222], [0, 2.65431523794604]])
BENCH_G = 9.81
WEAVE_SPEED = 4.29238253634111
CAPSIZE_SPEED = 6.02426201538837

# The benchmark check runs with stiffer, better-damped tire contacts and a
# finer timestep than everyday simulation (see docs/validation.md).
STRICT_TIMESTEP = 0.0005
STRICT_SOLREF = (-1e6, -3000.0)
STRICT_SIM = dict(timestep=STRICT_TIMESTEP, tolerance=1e-12, iterations=200)
DEFAULT_SIM = dict(tolerance=1e-12, iterations=200)

# An eigenvalue passes if |error| <= 2% of max(|reference|, FLOOR): the
# capsize root crosses zero near 6 m/s, where a relative error means nothing.
REL_TOL = 0.02
FLOOR = 0.05


def benchmark_eigenvalues(speed: float) -> np.ndarray:
  """The four eigenvalues of the benchmark's linear model at `speed`."""
  minv = np.linalg.inv(BENCH_M)
  a = np.block([[np.zeros((2, 2)), np.eye(2)],
                [-minv @ (BENCH_G * BENCH_K0 + speed**2 * BENCH_K2),
                 -minv @ (speed * BENCH_C1)]])
  return np.sort_complex(np.linalg.eigvals(a))


def benchmark_modes(speed: float) -> Dict[str, Optional[complex]]:
  """Weave (Im > 0 root), capsize and castering of the benchmark."""
  lam = benchmark_eigenvalues(speed)
  pair = [z for z in lam if z.imag > 1e-9]
  reals = sorted(z.real for z in lam if abs(z.imag) <= 1e-9)
  if pair:
    return dict(weave=complex(pair[0]), capsize=reals[-1], castering=reals[0])
  return dict(weave=None, capsize=None, castering=reals[0])


def whipple_physics(strict: bool = True) -> physics_lib.BikePhysics:
  """The `whipple` bicycle on flat ground.

  Args:
    strict: Benchmark-grade contacts and timestep (else the defaults used
      in everyday simulation, 2 ms).
  """
  cfg = config_lib.load_config('bike', 'whipple')
  if strict:
    cfg['contact']['solref'] = list(STRICT_SOLREF)
  sim = STRICT_SIM if strict else DEFAULT_SIM
  scene = scene_lib.build(cfg, config_lib.load_config('terrain', 'flat'),
                          sim=sim)
  return physics_lib.BikePhysics.from_scene(scene)


def simulated_modes(speed: float, strict: bool = True) -> linearize.Modes:
  """Weave, capsize and castering of the simulated `whipple` at `speed`."""
  return linearize.rolling_modes(whipple_physics(strict), speed)


def eigenvalue_error(simulated: complex, reference: complex) -> float:
  """|simulated - reference| / max(|reference|, FLOOR)."""
  return abs(simulated - reference) / max(abs(reference), FLOOR)


def _find_root(fn: Callable[[float], float], lo: float, hi: float,
               tol: float = 1e-4) -> float:
  """Bisection followed by a final secant step; fn(lo), fn(hi) differ in sign."""
  f_lo, f_hi = fn(lo), fn(hi)
  if f_lo * f_hi > 0:
    raise ValueError(f'no sign change in [{lo}, {hi}]')
  while hi - lo > tol:
    mid = 0.5 * (lo + hi)
    f_mid = fn(mid)
    if f_mid * f_lo > 0:
      lo, f_lo = mid, f_mid
    else:
      hi, f_hi = mid, f_mid
  return lo - f_lo * (hi - lo) / (f_hi - f_lo)


def critical_speeds(strict: bool = True) -> tuple[float, float]:
  """(weave speed, capsize speed) of the simulated bicycle, m/s."""
  weave = _find_root(lambda v: simulated_modes(v, strict).weave.real, 3.8, 4.8)
  capsize = _find_root(lambda v: simulated_modes(v, strict).capsize, 5.5, 6.6)
  return weave, capsize


@dataclasses.dataclass
class KickResult:
  """An uncontrolled ride after a lateral kick.

  Attributes:
    speed: Initial forward speed, m/s.
    times: Sample times, s.
    roll: Roll angle at those times, rad.
    upright: Whether |roll| stayed below 45° for the whole ride.
  """
  speed: float
  times: np.ndarray
  roll: np.ndarray
  upright: bool


def kick_ride(speed: float, roll_rate: float = 0.5, duration: float = 10.0,
              strict: bool = False) -> KickResult:
  """Rides the uncontrolled `whipple` after a roll-rate kick.

  Args:
    speed: Forward speed, m/s.
    roll_rate: Initial roll rate, rad/s.
    duration: Ride length, s.
    strict: Benchmark-grade contacts (else everyday settings).
  """
  physics = whipple_physics(strict)
  physics.set_rolling(speed, roll_rate=roll_rate)
  m, d = physics.model.ptr, physics.data.ptr
  steps = int(round(duration / m.opt.timestep))
  every = max(1, steps // 1000)
  times, roll = [], []
  for k in range(steps):
    mujoco.mj_step(m, d)
    if k % every == 0:
      times.append(d.time)
      roll.append(physics.roll())
  roll = np.array(roll)
  return KickResult(speed, np.array(times), roll,
                    bool(np.all(np.abs(roll) < math.radians(45))))


def _table_rows(speeds: Sequence[float], strict: bool) -> List[dict]:
  rows = []
  for v in speeds:
    sim = simulated_modes(v, strict)
    ref = benchmark_modes(v)
    row = dict(speed=v, sim=sim, ref=ref)
    row['err'] = {k: eigenvalue_error(getattr(sim, k), ref[k])
                  for k in ('weave', 'capsize', 'castering')}
    rows.append(row)
  return rows


def _fmt(z: Optional[complex]) -> str:
  if z is None:
    return '—'
  z = complex(z)
  if abs(z.imag) < 1e-9:
    return f'{z.real:.4f}'
  return f'{z.real:.4f} ± {abs(z.imag):.4f}i'


def plot(path: str, strict: bool = True) -> None:
  """Eigenvalues against speed: simulation points over benchmark curves."""
  import matplotlib
  matplotlib.use('Agg')
  import matplotlib.pyplot as plt
  fine = np.linspace(0.0, 10.0, 401)
  ref = np.array([benchmark_eigenvalues(v) for v in fine])
  fig, ax = plt.subplots(figsize=(8, 6))
  # Real parts as sorted curves; the weave's imaginary part once.
  for k in range(4):
    ax.plot(fine, np.sort(ref.real, axis=1)[:, k], 'k-', lw=1.2,
            label='benchmark, real parts' if k == 0 else None)
  ax.plot(fine, np.abs(ref.imag).max(axis=1), 'k:', lw=1.2,
          label='benchmark, weave imaginary part')
  speeds = np.arange(0.5, 10.01, 0.5)
  sims = [simulated_modes(v, strict) for v in speeds]
  styles = dict(weave=('o', 'tab:blue'), capsize=('s', 'tab:red'),
                castering=('^', 'tab:green'))
  for name, (marker, color) in styles.items():
    xs, re, im = [], [], []
    for v, s in zip(speeds, sims):
      z = getattr(s, name)
      if z is None:
        continue
      xs.append(v)
      re.append(complex(z).real)
      im.append(abs(complex(z).imag))
    ax.plot(xs, re, marker, color=color, mfc='none', label=f'MuJoCo {name}')
    if name == 'weave':
      ax.plot(xs, im, marker, color=color, mfc=color, ms=4,
              label='MuJoCo weave, imaginary part')
  ax.axvline(WEAVE_SPEED, color='0.6', lw=0.8, ls='--')
  ax.axvline(CAPSIZE_SPEED, color='0.6', lw=0.8, ls='--')
  ax.set_xlim(0, 10)
  ax.set_ylim(-26, 12)
  ax.set_xlabel('forward speed v (m/s)')
  ax.set_ylabel('eigenvalue (1/s)')
  ax.set_title('Whipple benchmark bicycle: linearized MuJoCo model vs '
               'Meijaard et al. 2007')
  ax.grid(alpha=0.3)
  ax.legend(loc='lower left', fontsize=8)
  fig.tight_layout()
  fig.savefig(path, dpi=110)
  plt.close(fig)


def report(docs_dir: str) -> str:
  """Writes docs/validation.md and docs/whipple_eigenvalues.png.

  Returns:
    The path of the markdown report.
  """
  os.makedirs(docs_dir, exist_ok=True)
  plot(os.path.join(docs_dir, 'whipple_eigenvalues.png'))
  speeds = [float(v) for v in range(1, 11)]
  lines = []
  for strict in (True, False):
    rows = _table_rows(speeds, strict)
    weave_v, capsize_v = critical_speeds(strict)
    worst = max(max(r['err'].values()) for r in rows)
    label = (f'benchmark-grade contacts, timestep {STRICT_TIMESTEP * 1e3:g} ms,'
             f' solref {STRICT_SOLREF}' if strict else
             'everyday contacts (bike config defaults), timestep '
             f'{scene_lib.SimOptions().timestep * 1e3:.4g} ms, solref '
             f'{tuple(bicycle_lib.Contact().solref)}')
    lines += [f'### {label}', '',
              '| v (m/s) | weave (sim) | weave (benchmark) | capsize (sim) | '
              'capsize (benchmark) | castering (sim) | castering (benchmark) '
              '| worst error |',
              '|---|---|---|---|---|---|---|---|']
    for r in rows:
      s, ref = r['sim'], r['ref']
      lines.append(
          f"| {r['speed']:g} | {_fmt(s.weave)} | {_fmt(ref['weave'])} | "
          f"{_fmt(s.capsize)} | {_fmt(ref['capsize'])} | "
          f"{_fmt(s.castering)} | {_fmt(ref['castering'])} | "
          f"{100 * max(r['err'].values()):.2f}% |")
    lines += ['',
              f'Weave speed {weave_v:.4f} m/s (benchmark {WEAVE_SPEED:.4f}, '
              f'error {100 * (weave_v / WEAVE_SPEED - 1):+.2f}%); capsize '
              f'speed {capsize_v:.4f} m/s (benchmark {CAPSIZE_SPEED:.4f}, '
              f'error {100 * (capsize_v / CAPSIZE_SPEED - 1):+.2f}%); '
              f'worst eigenvalue error {100 * worst:.2f}%.', '']
  rides = [kick_ride(v) for v in (5.0, 3.0)]
  ride_lines = []
  for ride in rides:
    first = np.abs(ride.roll[ride.times < 2]).max()
    last = np.abs(ride.roll[ride.times > ride.times[-1] - 2]).max()
    ride_lines.append(
        f'| {ride.speed:g} | {"yes" if ride.upright else "no (falls)"} | '
        f'{math.degrees(first):.2f}° | {math.degrees(last):.2f}° |')
  template_path = os.path.join(docs_dir, 'validation.md')
  body = '\n'.join(lines)
  text = _REPORT.format(
      date=datetime.date.today().isoformat(),
      mujoco=mujoco.__version__, python=platform.python_version(),
      tables=body, rides='\n'.join(ride_lines))
  with open(template_path, 'w') as f:
    f.write(text)
  return template_path


_REPORT = """# Physics validation: the Whipple benchmark bicycle

Generated by `bikestunts-validate` on {date} (MuJoCo {mujoco}, Python
{python}). Re-run it to regenerate this page and `whipple_eigenvalues.png`.

The `whipple` bike config is the benchmark bicycle of Meijaard, Papadopoulos,
Ruina & Schwab (2007) with its exact parameters
(`docs/reference/whipple-benchmark.md`): knife-edge wheels (ellipsoids
2 mm wide, so the contact point follows the rim as the wheel leans), no
rolling resistance, no drivetrain.

## Method

1. Build the bicycle on flat ground and set it rolling straight at speed v,
   wheels spinning at v / r.
2. Settle the soft tire contacts for 0.3 s while holding the lateral states
   at zero and the speed at v (the bicycle is unstable at most speeds).
3. Take the one-step transition matrix by centred finite differences
   (`mujoco.mjd_transitionFD`) and change variables so that the free joint's
   linear velocity is expressed in the frame's axes (MuJoCo keeps it in world
   axes, so a yaw perturbation would also be a side-slip). x, y, yaw and the
   two wheel angles are then cyclic and drop out exactly.
4. Continuous eigenvalues are log(eig(A)) / dt. The contact modes (faster
   than 60/s) and the neutral forward-speed mode are set aside; what remains
   are weave, capsize and castering.

An eigenvalue passes if |sim − benchmark| ≤ 2% of max(|benchmark|, 0.05/s):
the floor matters only for the capsize root, which crosses zero at the
capsize speed.

## Results

![eigenvalues against speed](whipple_eigenvalues.png)

{tables}
### Nonlinear rides (everyday settings), kicked with a 0.5 rad/s roll rate

| v (m/s) | upright for 10 s | max roll, first 2 s | max roll, last 2 s |
|---|---|---|---|
{rides}

At 5 m/s (inside the self-stable band 4.29–6.02 m/s) the roll decays; at
3 m/s the weave is unstable and the bicycle falls.

## What the contacts must be, and why

MuJoCo cannot express the benchmark's rolling constraint (a velocity-level,
nonholonomic constraint); no-slip comes from stiff frictional contacts.
What we measured:

* With MuJoCo's default time-constant form of `solref` (e.g. 0.004 s) the
  weave and capsize roots are close but the castering root is too fast, up to
  22% at 10 m/s, and shrinking the time constant, adding no-slip iterations
  or raising `impratio` does not remove it.
* With the direct form (−stiffness, −damping) the error is governed by the
  damping, which also sets how strongly the friction rows resist slip:
  damping 3000 at a 0.5 ms timestep matches every eigenvalue within 0.7%,
  and within 0.25% away from the capsize root's zero crossing at 6 m/s
  (first table); damping 300 leaves castering 10% fast at 10 m/s.
* Damping × timestep must stay below about 1.5 or the contact goes unstable.
  At the everyday 1/300 s timestep (3 physics steps per 10 ms control
  step) the bike configs use (−2·10⁴, −400), damping × timestep 1.33: weave
  and castering stay within 2% (worst 1.7% and 1.4%), capsize within 3%
  except near its zero crossing at 6 m/s, and both critical speeds within
  0.4% (second table).
* The timestep was 2 ms with damping 700 until 2026-12-16 (weave and
  castering within 1%, critical speeds within 0.3%); 1/300 s makes a
  control step 40% cheaper (docs/performance.md). Measured on the way:
  at 1/300 s, damping 300–450 passes (450: castering 0.6%); at 2.5 ms,
  damping 500 passes (weave and castering 1.4%); at 5 ms no damping passes
  (the weave stays 2.0–2.7% off while the contact is stable, and the rider
  diverges).

So the test suite checks the benchmark at 0.5 ms with (−10⁶, −3000) to the
issue's tolerances (2% per eigenvalue, 1% weave speed, 2% capsize speed),
and checks that the everyday settings keep weave and castering within 2% and
the critical speeds within 1%.
"""
