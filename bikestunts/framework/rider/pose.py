"""Closed-form inverse kinematics of the rider on a cycle.

`solve` maps a compact pose target (the paper's action space: pelvis
position and torso orientation relative to the bicycle frame, plus the
handlebar and crank angles) to a target angle for every rider servo, so
that the hands reach the grips and the feet the pedals. Each limb is a
two-link chain solved in closed form (law of cosines) in a plane chosen by
a swivel angle; the wrists stay straight, so the grip lies on the forearm's
line, and each foot keeps a chosen pitch, so the ankle target follows from
the pedal. Everything is expressed in the bicycle frame (x forward, y left,
z up, origin at the rear contact point). Pure numpy, no MuJoCo.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Dict, Mapping, Optional

import numba
import numpy as np

from bikestunts.framework.sim import bicycle
from bikestunts.framework.rider import model as rider_lib

_EX, _EY, _EZ = np.eye(3)


def _rot(axis, angle) -> np.ndarray:
  """Rotation matrix about a unit axis (Rodrigues)."""
  axis = np.asarray(axis, float)
  k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]],
                [-axis[1], axis[0], 0]])
  return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _ry(a):
  return _rot(_EY, a)


# ---- float 3-vector math for the solver's hot path. numpy's per-call
# overhead dominates on 3-vectors, so `solve` works on tuples of floats.
# A matrix is the tuple of its three columns (a frame's x, y, z axes).
# The solve (`solve_into`) and what it calls are compiled with numba
# (no fastmath: IEEE arithmetic and the C library's math functions, the
# same floats as the interpreter gives; cached on disk after the first run).
_jit = numba.njit(cache=True)


def _vec(a):
  """A 3-vector (array, list or tuple) as a tuple of floats."""
  if type(a) is np.ndarray:
    return tuple(a.tolist())
  return (float(a[0]), float(a[1]), float(a[2]))


@_jit
def _add(a, b):
  return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@_jit
def _sub(a, b):
  return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@_jit
def _scale(k, a):
  return (k * a[0], k * a[1], k * a[2])


@_jit
def _dot(a, b):
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@_jit
def _cross(a, b):
  return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
          a[0] * b[1] - a[1] * b[0])


@_jit
def _norm(a):
  return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


@_jit
def _unit(a):
  n = _norm(a)
  return (a[0] / n, a[1] / n, a[2] / n)


@_jit
def _direction(a, b):
  """Unit vector from point a to point b."""
  x, y, z = b[0] - a[0], b[1] - a[1], b[2] - a[2]
  n = math.sqrt(x * x + y * y + z * z)
  return (x / n, y / n, z / n)


@_jit
def _reject(v, d):
  """Component of v normal to the unit vector d."""
  k = _dot(v, d)
  return (v[0] - k * d[0], v[1] - k * d[1], v[2] - k * d[2])


@_jit
def _clip(x, lo, hi):
  return lo if x < lo else hi if x > hi else x


@_jit
def _mul(m, v):
  """Matrix (columns) times vector."""
  x, y, z = m
  return (x[0] * v[0] + y[0] * v[1] + z[0] * v[2],
          x[1] * v[0] + y[1] * v[1] + z[1] * v[2],
          x[2] * v[0] + y[2] * v[1] + z[2] * v[2])


@_jit
def _matmul(a, b):
  """Product of two matrices given by columns."""
  return (_mul(a, b[0]), _mul(a, b[1]), _mul(a, b[2]))


@_jit
def _rotate(axis, angle, v):
  """`_rot(axis, angle) @ v` with float tuples: v + s K v + (1 - c) K K v."""
  ax, ay, az = axis
  vx, vy, vz = v
  kx, ky, kz = ay * vz - az * vy, az * vx - ax * vz, ax * vy - ay * vx
  s, c1 = math.sin(angle), 1 - math.cos(angle)
  return (vx + s * kx + c1 * (ay * kz - az * ky),
          vy + s * ky + c1 * (az * kx - ax * kz),
          vz + s * kz + c1 * (ax * ky - ay * kx))


@_jit
def _ry_cols(a):
  """Ry(a) as columns."""
  c, s = math.cos(a), math.sin(a)
  return ((c, 0.0, -s), (0.0, 1.0, 0.0), (s, 0.0, c))


@_jit
def _rx_cols(a):
  """Rx(a) as columns."""
  c, s = math.cos(a), math.sin(a)
  return ((1.0, 0.0, 0.0), (0.0, c, s), (0.0, -s, c))


@_jit
def _rz_cols(a):
  """Rz(a) as columns."""
  c, s = math.cos(a), math.sin(a)
  return ((c, s, 0.0), (-s, c, 0.0), (0.0, 0.0, 1.0))


@_jit
def relative_joints(parent, child, signs=(1.0, 1.0, 1.0)):
  """Angles of three hinges (axes ±y, ±x, ±z, in order) turning the parent
  frame into the child frame.

  With r = parentᵀ child = Ry(a) Rx(b) Rz(c), returns (a, b, c) times the
  axes' signs.
  """
  p0, p1, p2 = parent
  x, y, z = child
  r12 = p1[0] * z[0] + p1[1] * z[1] + p1[2] * z[2]  # r[i, j] = p_i . child_j
  r02 = p0[0] * z[0] + p0[1] * z[1] + p0[2] * z[2]
  r22 = p2[0] * z[0] + p2[1] * z[1] + p2[2] * z[2]
  r10 = p1[0] * x[0] + p1[1] * x[1] + p1[2] * x[2]
  r11 = p1[0] * y[0] + p1[1] * y[1] + p1[2] * y[2]
  b = math.asin(_clip(-r12, -1.0, 1.0))
  return (math.atan2(r02, r22) * signs[0], b * signs[1],
          math.atan2(r10, r11) * signs[2])


def _quat(r) -> np.ndarray:
  """Rotation matrix (columns) to a unit quaternion (w, x, y, z)."""
  (r00, r10, r20), (r01, r11, r21), (r02, r12, r22) = r
  w = math.sqrt(max(0.0, 1 + r00 + r11 + r22)) / 2
  x = math.copysign(math.sqrt(max(0.0, 1 + r00 - r11 - r22)) / 2, r21 - r12)
  y = math.copysign(math.sqrt(max(0.0, 1 - r00 + r11 - r22)) / 2, r02 - r20)
  z = math.copysign(math.sqrt(max(0.0, 1 - r00 - r11 + r22)) / 2, r10 - r01)
  n = math.sqrt(w * w + x * x + y * y + z * z)
  return np.array([w / n, x / n, y / n, z / n])


@dataclasses.dataclass
class BikeGeometry:
  """What the IK needs of a cycle, in frame coordinates at zero steer/crank.

  Attributes:
    steer_point: A point of the steer axis.
    steer_axis: Unit steer axis (up and back).
    grip_left: Left grip (the right one is mirrored), or None (unicycle).
    crank_axle: Crank axle position.
    crank_length: Crank arm length.
    pedal_offset: Lateral distance of the pedals from the centre plane.
    crank_on_fork: Whether the crank turns with the handlebar.
    seat: Saddle top centre.
  """
  steer_point: np.ndarray
  steer_axis: np.ndarray
  grip_left: Optional[np.ndarray]
  crank_axle: np.ndarray
  crank_length: float
  pedal_offset: float
  crank_on_fork: bool
  seat: np.ndarray

  @classmethod
  def from_spec(cls, spec: bicycle.BicycleSpec) -> 'BikeGeometry':
    drive = spec.drive
    if drive.kind == 'none':
      raise ValueError(f'bike {spec.name!r}: a rider needs pedals '
                       '(drive.kind is none)')
    if drive.kind == 'chain':
      axle = np.array([drive.bottom_bracket[0], 0, drive.bottom_bracket[1]])
    elif drive.wheel == 'rear':
      axle = np.array([0, 0, spec.rear_wheel.radius])
    else:
      axle = np.array([spec.wheelbase, 0, spec.front_wheel.radius])
    grip = None
    if not spec.is_unicycle:
      if spec.grips is not None:
        grip = np.array(spec.grips, float)
      else:  # bicycle.build's default
        seat_z = spec.seat[1]
        low = spec.steer_axis_point(2 * spec.front_wheel.radius + 0.03)
        high = spec.steer_axis_point(max(seat_z - 0.05, low[2] + 0.1))
        grip = high + [0.05, 0.22, 0.05]
    return cls(steer_point=spec.steer_axis_point(0.0),
               steer_axis=spec.steer_axis, grip_left=grip, crank_axle=axle,
               crank_length=drive.crank_length,
               pedal_offset=drive.pedal_offset,
               crank_on_fork=(drive.kind == 'direct' and drive.wheel == 'front'),
               seat=np.array([spec.seat[0], 0, spec.seat[1]], float))

  @functools.cached_property
  def _floats(self):
    """The fields as floats and float tuples, made once (the solver's hot
    path reads them every call; treat a `BikeGeometry` as immutable)."""
    return (_vec(self.steer_point), _vec(self.steer_axis),
            None if self.grip_left is None else _vec(self.grip_left),
            _vec(self.crank_axle), float(self.crank_length),
            float(self.pedal_offset))

  def _steer_all(self, points, steer):
    """Points (float tuples) turned by `steer` about the steer axis."""
    c, axis = self._floats[:2]
    return tuple(_add(c, _rotate(axis, steer, _sub(p, c))) for p in points)

  def _grips(self, steer: float):
    """`grips` as float tuples."""
    grip = self._floats[2]
    if grip is None:
      return None
    x, y, z = grip
    return self._steer_all(((x, y, z), (x, -y, z)), steer)

  def _pedals(self, crank: float, steer: float = 0.0):
    """`pedals` as float tuples."""
    _, _, _, axle, k, off = self._floats
    arm = (k * math.cos(crank), 0.0, k * -math.sin(crank))  # right pedal
    right = _add(_add(axle, arm), (0.0, -off, 0.0))
    left = _add(_sub(axle, arm), (0.0, off, 0.0))
    if self.crank_on_fork:
      left, right = self._steer_all((left, right), steer)
    return left, right

  def grips(self, steer: float):
    """(left, right) grip positions at handlebar angle `steer`."""
    grips = self._grips(steer)
    return None if grips is None else tuple(np.array(g) for g in grips)

  def pedals(self, crank: float, steer: float = 0.0):
    """(left, right) pedal positions at crank angle `crank`."""
    return tuple(np.array(p) for p in self._pedals(crank, steer))


@dataclasses.dataclass
class PoseTarget:
  """A compact rider pose relative to the bicycle frame.

  Attributes:
    pelvis: Pelvis origin (the hip centres' midpoint) (x̃, ỹ, z̃), m.
    torso: Torso orientation (φ̃, ψ̃, χ̃), rad: R = Ry(φ̃) Rx(ψ̃) Rz(χ̃), i.e.
      forward bend, right lean, left turn.
    pelvis_pitch: Forward tilt of the pelvis about y, rad.
    steer: Handlebar angle, rad.
    crank: Crank angle, rad.
    elbow_out: Swivel of each elbow about its shoulder-grip line, rad (0:
      elbow straight down, > 0 outwards).
    knee_out: Swivel of each knee about its hip-pedal line, rad (0: knee
      straight forward, > 0 outwards).
    foot_pitch: Preferred foot angle below the bicycle's horizontal, rad
      (> 0 toe down); the foot pitches further when the ankle would
      otherwise leave its range.
  """
  pelvis: np.ndarray
  torso: np.ndarray
  pelvis_pitch: float = 0.2
  steer: float = 0.0
  crank: float = 0.0
  elbow_out: float = 0.6
  knee_out: float = 0.1
  foot_pitch: float = 0.15


class _Points(Mapping):
  """Read-only name -> np.ndarray map built by `make()` on first use.

  `solve` runs every control step and its caller rarely reads the points, so
  the arrays are only made when asked for.
  """

  def __init__(self, names, make):
    self._names, self._make, self._arrays = names, make, None

  def _dict(self):
    if self._arrays is None:
      self._arrays = dict(zip(self._names, np.array(self._make())))
    return self._arrays

  def __getitem__(self, name):
    return self._dict()[name]

  def __iter__(self):
    return iter(self._names)

  def __len__(self):
    return len(self._names)

  def __repr__(self):
    return repr(self._dict())


@dataclasses.dataclass
class Pose:
  """IK result.

  Attributes:
    joints: Target angle of every rider hinge (= servo), rad.
    pelvis_pos: Pelvis position in the bicycle frame.
    pelvis_quat: Pelvis orientation in the bicycle frame (w, x, y, z).
    reachable: False if a limb had to be stretched short of its target.
    points: Where the IK puts shoulders, elbows, grips, hips, knees, ankles,
      pedals (bicycle frame), for checks and drawing (name -> array).
  """
  joints: Dict[str, float]
  pelvis_pos: np.ndarray
  pelvis_quat: np.ndarray
  reachable: bool
  points: Mapping[str, np.ndarray]

  def out_of_range(self):
    """Names of joints whose target is outside the joint's range."""
    out = []
    for name, _, _, _, (lo, hi) in _JOINTS:
      if not lo - 1e-9 <= self.joints[name] <= hi + 1e-9:
        out.append(name)
    return out


@_jit
def _two_link(root, target, l1, l2, bow):
  """Middle joint of a 2-link chain root -> target bowing towards `bow`.

  Returns (middle point, reachable). Out of reach: the chain is stretched
  towards the target (or folded if too close).
  """
  # Scalar arithmetic: this runs several times per solve.
  dx, dy, dz = target[0] - root[0], target[1] - root[1], target[2] - root[2]
  dist = math.sqrt(dx * dx + dy * dy + dz * dz)
  dx, dy, dz = dx / dist, dy / dist, dz / dist
  k = bow[0] * dx + bow[1] * dy + bow[2] * dz
  bx, by, bz = bow[0] - k * dx, bow[1] - k * dy, bow[2] - k * dz
  nb = math.sqrt(bx * bx + by * by + bz * bz)
  bx, by, bz = bx / nb, by / nb, bz / nb
  reachable = abs(l1 - l2) <= dist <= l1 + l2
  dc = _clip(dist, abs(l1 - l2) + 1e-9, l1 + l2 - 1e-9)
  cos_a = (l1 * l1 + dc * dc - l2 * l2) / (2 * l1 * dc)  # x * x: exact, as compiled
  a = math.acos(_clip(cos_a, -1.0, 1.0))
  ca, sa = l1 * math.cos(a), l1 * math.sin(a)
  return (root[0] + ca * dx + sa * bx, root[1] + ca * dy + sa * by,
          root[2] + ca * dz + sa * bz), reachable


@_jit
def _limb_frame(direction, child_dir, bend_sign, fallback_x):
  """Frame (columns) of a proximal segment lying along `direction` (its -z).

  x is the component of the distal segment's direction normal to the
  proximal one, times `bend_sign` (+1: the distal segment bends towards +x).
  """
  zx, zy, zz = z = (-direction[0], -direction[1], -direction[2])
  px, py, pz = _reject(child_dir, direction)
  n = math.sqrt(px * px + py * py + pz * pz)
  if n < 1e-9:
    px, py, pz = _reject(fallback_x, z)
    bend_sign = 1.0
    n = math.sqrt(px * px + py * py + pz * pz)
  k = bend_sign / n
  xx, xy, xz = k * px, k * py, k * pz
  return (xx, xy, xz), (zy * xz - zz * xy, zz * xx - zx * xz,
                        zx * xy - zy * xx), z


_JOINTS = rider_lib.joints()
_AXES = {}
for _name, _, _, _axis, _ in _JOINTS:
  _prefix = _name.rsplit('_', 1)[0] + '_'
  _AXES.setdefault(_prefix, []).append(_axis)


def _joint_axes(prefix):
  """Axes of the hinges named `prefix`* (e.g. 'hip_left_'), in order."""
  return _AXES[prefix]


def _signs(prefix):
  """Signs of the y, x, z components of a ±y, ±x, ±z hinge triple."""
  axes = _joint_axes(prefix)
  return (axes[0][1], axes[1][0], axes[2][2])


_ANKLE_RANGE, _KNEE_RANGE = ([rng for name, _, _, _, rng in _JOINTS
                               if name == joint][0]
                              for joint in ('ankle_left', 'knee_left'))
_PELVIS_SIGNS = _signs('pelvis_')
# Per side: (side, y sign, shoulder signs, hip signs, joint and point names).
_SIDES = tuple(
    (side, sgn, _signs(f'shoulder_{side}_'), _signs(f'hip_{side}_'),
     tuple(f'{j}_{side}' + ('' if j in ('knee', 'ankle', 'elbow') else f'_{k}')
           for j, k in (('scapula', 'elevation'), ('scapula', 'protraction'),
                        ('wrist', 'flex'), ('wrist', 'dev'),
                        ('shoulder', 'flex'), ('shoulder', 'abd'),
                        ('shoulder', 'rot'), ('elbow', ''), ('hip', 'flex'),
                        ('hip', 'abd'), ('hip', 'rot'), ('knee', ''),
                        ('ankle', ''))),
     tuple(f'{p}_{side}' for p in ('shoulder', 'elbow', 'grip', 'hip', 'knee',
                                   'ankle', 'pedal')))
    for side, sgn in (('left', 1.0), ('right', -1.0)))


@_jit
def _leg_plane(hip, pedal, knee_out, sgn):
  """The leg plane for a hip and pedal: (knee bow b, normal n, foot x0).

  b is the direction the knee bows in, normal to the hip-pedal line; n the
  plane normal (every leg frame's y); x0 the foot's x at zero pitch.
  """
  d = _direction(hip, pedal)
  bow = (math.cos(knee_out), math.sin(knee_out) * sgn, 0.0)
  b = _unit(_reject(bow, d))
  n = _unit(_cross(b, d))
  x0 = _unit(_reject((1.0, 0.0, 0.0), n))
  return b, n, x0


@_jit
def _leg_chain(hip, pedal, plane, ball, thigh, shank, foot_pitch):
  """Thigh frame, knee and ankle angles with the foot at `foot_pitch`.

  Returns (thigh frame, knee angle, ankle angle, knee point, ankle point,
  reachable).
  """
  b, n, x0 = plane
  x_f = _rotate(n, foot_pitch, x0)
  z_f = _cross(x_f, n)
  bx, by, bz = ball  # ankle -> pedal site in the foot frame
  ankle = (pedal[0] - x_f[0] * bx - n[0] * by - z_f[0] * bz,
           pedal[1] - x_f[1] * bx - n[1] * by - z_f[1] * bz,
           pedal[2] - x_f[2] * bx - n[2] * by - z_f[2] * bz)
  knee, ok = _two_link(hip, ankle, thigh, shank, b)
  t = _direction(hip, knee)
  s = _direction(knee, ankle) if ok else t
  r_th = _limb_frame(t, s, -1.0, b)
  (xx, xy, xz), _, (zx, zy, zz) = r_th
  kn = math.atan2(-(s[0] * xx + s[1] * xy + s[2] * xz),
                  -(s[0] * zx + s[1] * zy + s[2] * zz))
  # The foot's x in the shank frame r_th Ry(kn).
  fx = xx * x_f[0] + xy * x_f[1] + xz * x_f[2]
  fz = zx * x_f[0] + zy * x_f[1] + zz * x_f[2]
  c, sn = math.cos(kn), math.sin(kn)
  ank = math.atan2(sn * fx + c * fz, c * fx - sn * fz)
  return r_th, kn, ank, knee, ankle, ok


# The limb joints in the order `solve_into` returns them (left side, then right).
_LIMB_JOINTS = tuple(n for side in _SIDES for n in side[4])
# Rows of `solve_into`'s points and their names, with and without a handlebar.
_POINT_ROWS = {True: (0, 1, 2, 3, 4, 5, 6), False: (0, 3, 4, 5, 6)}
_POINT_NAMES = {grips: [side[5][k] for side in _SIDES for k in rows]
                for grips, rows in _POINT_ROWS.items()}
# Layout of `ik_constants` (offsets into the array).
_C_STEER_POINT, _C_STEER_AXIS, _C_GRIP, _C_AXLE = 0, 3, 6, 9
_C_CRANK, _C_PEDAL_OFFSET, _C_HAS_GRIPS, _C_ON_FORK = 12, 13, 14, 15
_C_LUMBAR, _C_SHOULDER, _C_HIP, _C_BALL = 16, 19, 22, 25
_C_THIGH, _C_SHANK, _C_UPPER_ARM, _C_FOREARM = 28, 29, 30, 31
_C_ANKLE, _C_PELVIS_SIGNS, _C_SIDES = 32, 34, 37  # sides: 2 x (sgn, arm 3, leg 3)
_C_SIZE = _C_SIDES + 14


def ik_constants(bike: BikeGeometry, geo: rider_lib.RiderGeometry
                 ) -> np.ndarray:
  """What `solve_into` needs of the cycle, the rider and the joint axes, as one
  array (one argument for the compiled code; make it once per scene)."""
  point, axis, grip, axle, length, offset = bike._floats
  lumbar, shoulder, hip, ball, thigh, shank, upper_arm, forearm = (
      geo.ik_floats)
  sides = []
  for side in _SIDES:
    sides += [side[1], *side[2], *side[3]]
  c = np.array([*point, *axis, *(grip or (0.0, 0.0, 0.0)), *axle, length,
                offset, grip is not None, bool(bike.crank_on_fork), *lumbar,
                *shoulder, *hip, *ball, thigh, shank, upper_arm, forearm,
                *_ANKLE_RANGE, *_PELVIS_SIGNS, *sides], float)
  assert len(c) == _C_SIZE
  return c


@_jit
def _v3(c, k):
  return (c[k], c[k + 1], c[k + 2])


@_jit
def solve_into(c, px, py, pz, phi, psi, chi, pelvis_pitch, steer, crank,  # pylint: disable=too-many-arguments
               elbow_out, knee_out, pitch0, out, points):
  """The whole solve, compiled, on floats.

  c is `ik_constants`; then come the `PoseTarget` fields, pelvis and torso
  as three floats each. Writes the joint targets into out (29: the pelvis's
  3, then the 13 limb joints of each side, left then right, in
  `_LIMB_JOINTS` order) and points[side, k] (k = shoulder, elbow, grip, hip,
  knee, ankle, pedal; elbow and grip NaN without a handlebar). Returns
  whether every limb reached its target.
  """
  # ---- trunk: the pelvis pitched forward, the torso turned on it.
  pelvis = (px, py, pz)
  r_pel = _ry_cols(pelvis_pitch)
  r_torso = _matmul(_matmul(_ry_cols(phi), _rx_cols(psi)), _rz_cols(chi))
  p_torso = _add(pelvis, _mul(r_pel, _v3(c, _C_LUMBAR)))
  sx, sy, sz = _v3(c, _C_SHOULDER)
  hx, hy, hz = _v3(c, _C_HIP)
  shoulders = (_add(p_torso, _mul(r_torso, (sx, 1.0 * sy, sz))),
               _add(p_torso, _mul(r_torso, (sx, -1.0 * sy, sz))))
  hips = (_add(pelvis, _mul(r_pel, (hx, 1.0 * hy, hz))),
          _add(pelvis, _mul(r_pel, (hx, -1.0 * hy, hz))))
  q0, q1, q2 = relative_joints(r_pel, r_torso, _v3(c, _C_PELVIS_SIGNS))
  out[0], out[1], out[2] = q0, q1, q2
  # ---- where the hands and feet go.
  point, axis = _v3(c, _C_STEER_POINT), _v3(c, _C_STEER_AXIS)
  gx, gy, gz = _v3(c, _C_GRIP)
  grips = (_add(point, _rotate(axis, steer, _sub((gx, gy, gz), point))),
           _add(point, _rotate(axis, steer, _sub((gx, -gy, gz), point))))
  axle, length, offset = _v3(c, _C_AXLE), c[_C_CRANK], c[_C_PEDAL_OFFSET]
  arm = (length * math.cos(crank), 0.0, length * -math.sin(crank))  # right
  right = _add(_add(axle, arm), (0.0, -offset, 0.0))
  left = _add(_sub(axle, arm), (0.0, offset, 0.0))
  if c[_C_ON_FORK] != 0.0:
    left = _add(point, _rotate(axis, steer, _sub(left, point)))
    right = _add(point, _rotate(axis, steer, _sub(right, point)))
  pedals = (left, right)
  has_grips = c[_C_HAS_GRIPS] != 0.0
  ball = _v3(c, _C_BALL)
  thigh, shank = c[_C_THIGH], c[_C_SHANK]
  upper_arm, l2 = c[_C_UPPER_ARM], c[_C_FOREARM]
  lo, hi = c[_C_ANKLE], c[_C_ANKLE + 1]
  points[:] = np.nan
  reachable = True
  for k in range(2):
    base = _C_SIDES + 7 * k
    sgn = c[base]
    arm_signs, leg_signs = _v3(c, base + 1), _v3(c, base + 4)
    # ---- arm: scapula fixed at 0, wrist straight.
    shoulder = shoulders[k]
    q = (0.0, 0.0, 0.0)
    e = 0.0
    if has_grips:
      grip_k = grips[k]
      bow = (0.0, math.sin(elbow_out) * sgn, -math.cos(elbow_out))
      elbow, ok = _two_link(shoulder, grip_k, upper_arm, l2, bow)
      reachable = reachable and ok
      u = _direction(shoulder, elbow)
      f = _direction(elbow, grip_k) if ok else u
      r_ua = _limb_frame(u, f, 1.0, r_torso[0])
      e = math.atan2(_dot(f, r_ua[0]), -_dot(f, r_ua[2]))
      q = relative_joints(r_torso, r_ua, arm_signs)
      points[k, 1] = elbow
      points[k, 2] = _add(elbow, _scale(l2, f))
    # ---- leg: the foot keeps its pitch in the leg plane, or pitches further
    # (toe down or up) when the ankle would leave its range.
    hip = hips[k]
    pedal = pedals[k]
    plane = _leg_plane(hip, pedal, knee_out, sgn)
    pitch = pitch0
    chain = _leg_chain(hip, pedal, plane, ball, thigh, shank, pitch)
    for _ in range(19):
      excess = chain[2] - _clip(chain[2], lo, hi)
      if abs(excess) < 1e-9:
        break
      pitch += excess
      chain = _leg_chain(hip, pedal, plane, ball, thigh, shank, pitch)
    r_th, kn, ank, knee, ankle, ok = chain
    q_hip = relative_joints(r_pel, r_th, leg_signs)
    reachable = reachable and ok
    j = 3 + 13 * k
    out[j:j + 4] = 0.0
    out[j + 4], out[j + 5], out[j + 6], out[j + 7] = q[0], q[1], q[2], e
    out[j + 8], out[j + 9], out[j + 10] = q_hip
    out[j + 11], out[j + 12] = kn, ank
    points[k, 0] = shoulder
    points[k, 3] = hip
    points[k, 4] = knee
    points[k, 5] = ankle
    points[k, 6] = pedal
  return reachable


def joint_targets(bike: BikeGeometry, geo: rider_lib.RiderGeometry,
                  target: PoseTarget, constants: Optional[np.ndarray] = None,
                  out: Optional[np.ndarray] = None,
                  points: Optional[np.ndarray] = None) -> np.ndarray:
  """`solve(...).joints`' values as one array, in the same order (the
  control layer's hot path: no `Pose` is built).

  Args:
    bike: The cycle's geometry.
    geo: The rider's geometry.
    target: The pose target.
    constants: `ik_constants(bike, geo)`, if the caller keeps it.
    out: A float array of 29 to write into (a new one if None).
    points: A (2, 7, 3) array for the limb points (scratch if None).
  """
  if out is None:
    out = np.empty(3 + len(_LIMB_JOINTS))
  if points is None:
    points = np.empty((2, 7, 3))
  _solve_target(bike, geo, target, constants, out, points)
  return out


def _solve_target(bike, geo, target: PoseTarget, constants, out, points
                  ) -> bool:
  """`solve_into` for a `PoseTarget`; returns reachable."""
  if constants is None:
    constants = ik_constants(bike, geo)
  px, py, pz = _vec(target.pelvis)
  phi, psi, chi = _vec(target.torso)
  return solve_into(constants, px, py, pz, phi, psi, chi,
                    float(target.pelvis_pitch), float(target.steer),
                    float(target.crank), float(target.elbow_out),
                    float(target.knee_out), float(target.foot_pitch), out,
                    points)


def solve(bike: BikeGeometry, geo: rider_lib.RiderGeometry,
          target: PoseTarget) -> Pose:
  """Joint targets that put hands on grips and feet on pedals."""
  out, points = np.empty(3 + len(_LIMB_JOINTS)), np.empty((2, 7, 3))
  reachable = _solve_target(bike, geo, target, None, out, points)
  values = out.tolist()
  joints = dict(pelvis_sagittal=values[0], pelvis_coronal=values[1],
                pelvis_transverse=values[2])
  joints.update(zip(_LIMB_JOINTS, values[3:]))
  has_grips = bike.grip_left is not None
  rows = _POINT_ROWS[has_grips]
  return Pose(joints=joints,
              pelvis_pos=np.asarray(target.pelvis, float),
              pelvis_quat=_quat(_ry_cols(float(target.pelvis_pitch))),
              reachable=bool(reachable),
              points=_Points(_POINT_NAMES[has_grips],
                             lambda: points[:, rows].reshape(-1, 3)))


def _shoulder_z(geo):
  return geo.lumbar + geo.sc_joint + geo.clavicle


def _max_knee(bike: BikeGeometry, geo: rider_lib.RiderGeometry,
              target: PoseTarget) -> float:
  """Largest knee angle of either leg over a whole stroke, rad (half a turn
  covers both legs' strokes)."""
  return max(max(pose.joints['knee_left'], pose.joints['knee_right'])
             for pose in (solve(bike, geo, dataclasses.replace(
                 target, crank=a)) for a in np.linspace(
                     0, math.pi, 12, endpoint=False)))


def default_target(bike: BikeGeometry, geo: rider_lib.RiderGeometry,
                   steer: float = 0.0, crank: float = 0.0) -> PoseTarget:
  """A seated riding pose: pelvis on the saddle, arms at 85% of their reach.

  The pelvis sits 0.06 H / 1.75 above and 0.03 m ahead of the saddle top;
  higher if needed so that the knee stays 0.05 rad inside its range over
  the whole stroke (a low saddle, as on the BMX); lower if needed so that
  the leg at the bottom of the stroke is at most 95% extended (this wins).
  The torso leans forward until the grips are within reach.
  """
  k = geo.height / 1.75
  tgt = PoseTarget(pelvis=bike.seat + [0.03 * k, 0, 0.06 * k],
                   torso=np.zeros(3), steer=steer, crank=crank)
  for _ in range(30):  # raise the pelvis until the knees fit the stroke
    if _max_knee(bike, geo, tgt) <= _KNEE_RANGE[1] - 0.05:
      break
    tgt.pelvis = tgt.pelvis + [0, 0, 0.01]
  for _ in range(30):  # lower the pelvis until the bottom of the stroke fits
    probe = dataclasses.replace(tgt, crank=math.pi / 2)
    pose = solve(bike, geo, probe)
    worst = max(np.linalg.norm(pose.points[f'ankle_{s}']
                               - pose.points[f'hip_{s}'])
                for s in ('left', 'right'))
    if worst <= 0.95 * geo.leg_reach:
      break
    tgt.pelvis = tgt.pelvis - [0, 0, 0.01]
  grips = bike.grips(steer)
  if grips is None:
    return tgt
  reach = 0.85 * geo.arm_reach
  sh = _shoulder_z(geo)

  def gap(phi):
    r = _ry(phi)
    p = tgt.pelvis + _ry(tgt.pelvis_pitch) @ geo.lumbar
    shoulder = p + r @ (sh - geo.lumbar)
    return np.linalg.norm(grips[0] - shoulder) - reach
  lo, hi = 0.0, 1.4
  if gap(lo) > 0 and gap(hi) < 0:
    for _ in range(40):
      mid = (lo + hi) / 2
      lo, hi = (mid, hi) if gap(mid) > 0 else (lo, mid)
    tgt.torso = np.array([lo, 0.0, 0.0])
  return tgt
