"""The `whipple` bicycle against the Meijaard et al. (2007) benchmark.

The oracle is `bicycleparameters`, computed from the benchmark's physical
parameters, independently of the constants in `validation.py`.
"""

import math
import os
import re

import numpy as np
import pytest
from bicycleparameters import bicycle as bp

from bikestunts.framework.sim import validation

SPEEDS = [float(v) for v in range(1, 11)]

BENCHMARK_PARAMETERS = dict(  # Meijaard et al. 2007, Table 1 (z down).
    w=1.02, c=0.08, lam=math.pi / 10, g=9.81, rR=0.3, mR=2.0, IRxx=0.0603,
    IRyy=0.12, xB=0.3, zB=-0.9, mB=85.0, IBxx=9.2, IByy=11.0, IBzz=2.8,
    IBxz=2.4, xH=0.9, zH=-0.7, mH=4.0, IHxx=0.05892, IHyy=0.06,
    IHzz=0.00708, IHxz=-0.00756, rF=0.35, mF=3.0, IFxx=0.1405, IFyy=0.28)


def oracle_modes(speed):
  """Weave (Im > 0), capsize and castering from bicycleparameters."""
  m, c1, k0, k2 = bp.benchmark_par_to_canonical(BENCHMARK_PARAMETERS)
  a, _ = bp.ab_matrix(m, c1, k0, k2, speed, BENCHMARK_PARAMETERS['g'])
  lam = np.linalg.eigvals(np.asarray(a, dtype=float))
  weave = [z for z in lam if z.imag > 1e-9][0]
  reals = sorted(z.real for z in lam if abs(z.imag) <= 1e-9)
  return dict(weave=weave, capsize=reals[-1], castering=reals[0])


REFERENCE = os.path.join(os.path.dirname(__file__), '..', 'docs', 'reference',
                         'whipple-benchmark.md')


def _reference_table():
  """{speed: (weave, capsize, castering)} from the project's copy of the
  benchmark's eigenvalue table (Meijaard et al. 2007, Table 2)."""
  number = r'(-?\d+\.\d+)'
  row = re.compile(rf'^\| (\d+) \| {number} ± {number}i \| {number} \| '
                   rf'{number} \|$'.replace('-?', '[−-]?'), re.M)
  text = open(REFERENCE, encoding='utf-8').read()
  table = {}
  for m in row.finditer(text):
    v, *parts = [float(x.replace('−', '-')) for x in m.groups()]
    table[v] = (complex(parts[0], parts[1]), parts[2], parts[3])
  return text, table


def test_the_cited_reference_is_the_one_tested():
  """docs/reference/whipple-benchmark.md, which the docs and configs cite,
  holds the benchmark table and critical speeds the validation uses."""
  text, table = _reference_table()
  assert sorted(table) == SPEEDS
  for v, (weave, capsize, castering) in table.items():
    ours = validation.benchmark_modes(v)
    assert abs(ours['weave'] - weave) < 1e-9, v
    assert abs(ours['capsize'] - capsize) < 1e-9, v
    assert abs(ours['castering'] - castering) < 1e-9, v
  assert f'v_w = {validation.WEAVE_SPEED}' in text
  assert f'v_c = {validation.CAPSIZE_SPEED}' in text


def test_reference_constants_match_oracle():
  for v in SPEEDS:
    ours, oracle = validation.benchmark_modes(v), oracle_modes(v)
    for name in oracle:
      assert abs(ours[name] - oracle[name]) < 1e-8, (v, name)


@pytest.mark.parametrize('speed', SPEEDS)
def test_eigenvalues_within_two_percent(speed):
  sim = validation.simulated_modes(speed, strict=True)
  for name, ref in oracle_modes(speed).items():
    err = validation.eigenvalue_error(getattr(sim, name), ref)
    assert err < 0.02, f'{name} at {speed} m/s: {getattr(sim, name)} vs {ref}'


def test_critical_speeds():
  weave, capsize = validation.critical_speeds(strict=True)
  assert weave == pytest.approx(4.29238253634111, rel=0.01)
  assert capsize == pytest.approx(6.02426201538837, rel=0.02)


def test_everyday_settings_keep_the_benchmark_modes():
  """The default timestep (1/300 s) and contacts that riders and tasks use."""
  for v in SPEEDS:
    sim = validation.simulated_modes(v, strict=False)
    ref = oracle_modes(v)
    for name in ('weave', 'castering'):
      err = validation.eigenvalue_error(getattr(sim, name), ref[name])
      assert err < 0.02, f'{name} at {v} m/s'
  weave, capsize = validation.critical_speeds(strict=False)
  assert weave == pytest.approx(4.29238253634111, rel=0.01)
  assert capsize == pytest.approx(6.02426201538837, rel=0.01)


def test_self_stable_at_5_mps_roll_decays():
  ride = validation.kick_ride(5.0, roll_rate=0.5, duration=10.0)
  assert ride.upright
  early = np.abs(ride.roll[ride.times < 2.0]).max()
  late = np.abs(ride.roll[ride.times > 8.0]).max()
  assert early > math.radians(2)  # the kick really tipped it
  assert late < 0.2 * early


def test_falls_at_3_mps():
  ride = validation.kick_ride(3.0, roll_rate=0.5, duration=10.0)
  assert not ride.upright
  assert abs(ride.roll[-1]) > math.radians(60)
