"""Derives the mass properties in bikestunts/conf/bike/{road,bmx,...}.yaml.

Each estimated assembly is a sum of primitives (point masses, thin rods,
rings) placed at component positions; see docs/bicycles.md for the component
lists and their sources. Coordinates: MuJoCo bicycle axes (x forward, y left,
z up, origin at the rear contact). Run: python tools/derive_bicycle_params.py
"""

import math

import numpy as np


def point(m, p):
  return m, np.asarray(p, float), np.zeros((3, 3))


def rod(m, p1, p2):
  """Thin uniform rod between two points."""
  p1, p2 = np.asarray(p1, float), np.asarray(p2, float)
  d = p2 - p1
  length = np.linalg.norm(d)
  u = d / length
  return m, (p1 + p2) / 2, m * length**2 / 12 * (np.eye(3) - np.outer(u, u))


def pair(fn, m, p1, p2):
  """Two mirrored copies (y and -y) of a primitive, total mass m."""
  q1, q2 = np.array(p1, float), np.array(p2, float)
  r1, r2 = q1.copy(), q2.copy()
  r1[1], r2[1] = -r1[1], -r2[1]
  return [fn(m / 2, q1, q2), fn(m / 2, r1, r2)]


def combine(parts):
  """Mass, COM and inertia about the COM of a list of primitives."""
  flat = []
  for p in parts:
    flat.extend(p if isinstance(p, list) else [p])
  mass = sum(p[0] for p in flat)
  com = sum(p[0] * p[1] for p in flat) / mass
  inertia = np.zeros((3, 3))
  for m, c, i in flat:
    d = c - com
    inertia += i + m * (d @ d * np.eye(3) - np.outer(d, d))
  return mass, com, inertia


def report(name, parts):
  m, c, i = combine(parts)
  print(f'{name}: mass {m:.3f} com [{c[0]:.3f}, {c[2]:.3f}] inertia '
        f'[{i[0, 0]:.4f}, {i[1, 1]:.4f}, {i[2, 2]:.4f}, {i[0, 2]:.4f}]')
  return m, c, i


def wheel(name, ring, spokes, hub):
  """ring: [(mass, radius)], spokes: (mass, r_in, r_out), hub: (m, r, width)."""
  axial = sum(m * r**2 for m, r in ring)
  diam = axial / 2
  ms, r1, r2 = spokes
  s = ms * (r1**2 + r1 * r2 + r2**2) / 3
  axial += s
  diam += s / 2
  mh, rh, wh = hub
  axial += mh * rh**2 / 2
  diam += mh * (3 * rh**2 + wh**2) / 12
  mass = sum(m for m, _ in ring) + ms + mh
  print(f'{name}: mass {mass:.3f} inertia [{diam:.4f}, {axial:.4f}]')


def crank(name, arm_mass, length, pedal_mass, ring_mass=0.0, ring_r=0.0):
  """Crankset axial inertia: two arms as rods, pedals at the arm ends."""
  i = (arm_mass * length**2 / 3 + pedal_mass * length**2
       + ring_mass * ring_r**2)
  print(f'{name}: crank_mass {arm_mass + pedal_mass + ring_mass:.3f} '
        f'crank_inertia {i:.4f}')


def steer_point(wheelbase, trail, tilt_deg, h):
  lam = math.radians(tilt_deg)
  return [wheelbase + trail - h * math.tan(lam), 0.0, h]


def road():
  """Bianchi Pista (Moore 2012): remove the crankset from the rear frame."""
  m_b, c_b = 4.5, np.array([0.383, 0.0, 0.477])
  # Benchmark axes (y right, z down) -> MuJoCo axes: Ixz changes sign.
  i_b = np.array([[0.2900, 0, -0.0502], [0, 0.4758, 0], [-0.0502, 0, 0.2494]])
  bb = np.array([0.391, 0.0, 0.277])
  m_c = 0.8
  m_f = m_b - m_c
  c_f = (m_b * c_b - m_c * bb) / m_f
  # I_B(c_b) = I_f(c_f) + m_f (d_f) + m_c (d_c) parallel-axis terms; the
  # crankset's own inertia about its centre is small and left in the frame.
  inertia = i_b.copy()
  for m, c in ((m_f, c_f), (m_c, bb)):
    d = c - c_b
    inertia -= m * (d @ d * np.eye(3) - np.outer(d, d))
  print(f'road frame: mass {m_f:.3f} com [{c_f[0]:.3f}, {c_f[2]:.3f}] inertia '
        f'[{inertia[0, 0]:.4f}, {inertia[1, 1]:.4f}, {inertia[2, 2]:.4f}, '
        f'{inertia[0, 2]:.4f}]')
  crank('road', 0.45, 0.1725, 0.30, 0.05, 0.09)


def bmx():
  wb, trail, tilt, r = 0.99, 0.038, 14.5, 0.26
  hub, bb = [0, 0, r], [0.335, 0, 0.295]
  cluster, seat = [0.26, 0, 0.51], [0.16, 0, 0.79]
  head_lo, head_hi = (steer_point(wb, trail, tilt, 0.56),
                      steer_point(wb, trail, tilt, 0.68))
  report('bmx frame', [
      rod(0.40, cluster, head_hi), rod(0.50, bb, head_lo),
      rod(0.30, bb, cluster), rod(0.30, head_lo, head_hi),
      *pair(rod, 0.35, [0, 0.05, r], [0.335, 0.03, 0.295]),
      *pair(rod, 0.30, [0, 0.05, r], [0.26, 0.02, 0.51]),
      point(0.10, bb), point(0.05, hub),
      rod(0.15, cluster, seat), point(0.30, seat),       # seat post, saddle
      rod(0.40, hub, bb),                                  # chain
      point(0.20, bb),                                     # BB bearings
      point(0.25, [0.22, 0, 0.48]),                        # rear U-brake
  ])
  front = [wb, 0, r]
  clamp = [head_hi[0] + 0.03, 0, 0.72]
  grip = [0.76, 0.33, 0.95]
  report('bmx fork', [
      *pair(rod, 0.60, [wb, 0.05, r], [head_lo[0], 0.05, 0.56]),
      rod(0.35, head_lo, head_hi),                         # crown + steerer
      rod(0.30, head_hi, clamp),                           # stem
      *pair(rod, 0.45, [clamp[0], 0.10, 0.72], [0.78, 0.28, 0.95]),
      rod(0.25, [0.78, 0.33, 0.95], [0.78, -0.33, 0.95]),  # bar crossbar/grips
      rod(0.15, [0.79, 0.2, 0.85], [0.79, -0.2, 0.85]),    # bar brace
      point(0.20, [front[0] - 0.05, 0, 0.55]),             # front caliper
      point(0.15, grip),                                   # lever + cable
  ])
  # 20 x 2.25" tire on a 406 mm rim: rim 0.55 kg at 0.205 m, tire and tube
  # 0.85 kg at 0.235 m, 36 spokes 0.25 kg, hubs 0.35 (front) / 0.55 (rear).
  wheel('bmx front', [(0.55, 0.205), (0.85, 0.235)], (0.25, 0.03, 0.2),
        (0.35, 0.025, 0.1))
  wheel('bmx rear', [(0.55, 0.205), (0.85, 0.235)], (0.25, 0.03, 0.2),
        (0.55, 0.03, 0.11))
  crank('bmx', 0.75, 0.175, 0.45, 0.15, 0.05)


def high_wheeler():
  wb, trail, tilt, rf, rr = 0.85, 0.65 * math.tan(math.radians(5.0)), 5.0, \
      0.65, 0.2
  print(f'high wheeler trail {trail:.4f}')
  head = steer_point(wb, trail, tilt, 1.37)
  seat = [0.62, 0, 1.35]
  report('high wheeler frame', [
      rod(1.4, [head[0] - 0.05, 0, 1.36], [0.45, 0, 1.2]),  # backbone
      rod(1.0, [0.45, 0, 1.2], [0.12, 0, 0.6]),
      rod(0.6, [0.12, 0, 0.6], [0.02, 0, 0.3]),
      *pair(rod, 0.6, [0.02, 0.04, 0.3], [0, 0.04, rr]),  # rear fork
      point(1.5, seat),                                     # saddle + spring
      point(0.2, [0.25, 0, 0.9]),                           # mounting step
  ])
  grip = [0.80, 0.25, 1.45]  # at the rider's hips: an upright seat
  report('high wheeler fork', [
      *pair(rod, 1.8, [wb, 0.07, rf], [head[0], 0.07, 1.3]),
      point(1.2, head),                                     # steering head
      *pair(rod, 0.8, [head[0] + 0.03, 0.05, 1.4], grip),   # handlebar
      point(0.4, [wb - 0.12, 0, 1.34]),                     # spoon brake
  ])
  # Steel crescent rim 2.0 kg at 0.615 m, solid rubber tire 1.8 kg at 0.635,
  # 60 steel spokes 0.9 kg, large-flange hub 1.5 kg.
  wheel('high wheeler front', [(2.0, 0.615), (1.8, 0.635)], (0.9, 0.06, 0.6),
        (1.5, 0.06, 0.15))
  wheel('high wheeler rear', [(0.4, 0.18), (0.45, 0.19)], (0.2, 0.02, 0.17),
        (0.35, 0.02, 0.08))
  crank('high wheeler', 0.8, 0.13, 0.7)


def unicycle():
  r = 0.25
  crown, seat = 2 * r + 0.03, [0, 0, 0.94]
  report('unicycle frame', [
      *pair(rod, 0.55, [0, 0.05, r], [0, 0.05, crown]),  # legs
      point(0.25, [0, 0, crown]),                          # crown
      point(0.10, [0, 0, r]),                              # bearing holders
      rod(0.30, [0, 0, crown], [0, 0, 0.88]),              # seat post
      point(0.55, seat),                                   # saddle
  ])
  # 20 x 1.95" tire: rim 0.5 kg at 0.2 m, tire + tube 0.75 kg at 0.225 m,
  # 36 spokes 0.22 kg, hub with splined axle 0.55 kg.
  wheel('unicycle', [(0.5, 0.2), (0.75, 0.225)], (0.22, 0.04, 0.2),
        (0.55, 0.03, 0.1))
  crank('unicycle', 0.4, 0.114, 0.4)


if __name__ == '__main__':
  road()
  bmx()
  high_wheeler()
  unicycle()
