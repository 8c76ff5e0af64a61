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
import math
from typing import Dict, Optional

import numpy as np

from bikestunts.framework import bicycle
from bikestunts.framework import rider as rider_lib

_EX, _EY, _EZ = np.eye(3)


def _rot(axis, angle) -> np.ndarray:
  """Rotation matrix about a unit axis (Rodrigues)."""
  axis = np.asarray(axis, float)
  k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]],
                [-axis[1], axis[0], 0]])
  return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _ry(a):
  return _rot(_EY, a)


def _unit(v):
  return v / math.sqrt(v @ v)


def _cross(a, b):
  return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                   a[0] * b[1] - a[1] * b[0]])


def _yxz(r: np.ndarray):
  """Angles (a, b, c) with r = Ry(a) Rx(b) Rz(c)."""
  b = math.asin(float(np.clip(-r[1, 2], -1.0, 1.0)))
  a = math.atan2(r[0, 2], r[2, 2])
  c = math.atan2(r[1, 0], r[1, 1])
  return a, b, c


def _euler_to_joints(r: np.ndarray, axes):
  """Angles of three hinges with axes ±y, ±x, ±z (in order) giving r."""
  a, b, c = _yxz(r)
  return (a * axes[0][1], b * axes[1][0], c * axes[2][2])


def _quat(r: np.ndarray) -> np.ndarray:
  """Rotation matrix to a unit quaternion (w, x, y, z)."""
  w = math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
  x = math.copysign(math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])) / 2,
                    r[2, 1] - r[1, 2])
  y = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])) / 2,
                    r[0, 2] - r[2, 0])
  z = math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])) / 2,
                    r[1, 0] - r[0, 1])
  return _unit(np.array([w, x, y, z]))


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

  def _steer(self, p, steer):
    return self.steer_point + _rot(self.steer_axis, steer) @ (
        p - self.steer_point)

  def grips(self, steer: float):
    """(left, right) grip positions at handlebar angle `steer`."""
    if self.grip_left is None:
      return None
    right = self.grip_left * [1, -1, 1]
    return self._steer(self.grip_left, steer), self._steer(right, steer)

  def pedals(self, crank: float, steer: float = 0.0):
    """(left, right) pedal positions at crank angle `crank`."""
    c, s = math.cos(crank), math.sin(crank)
    arm = self.crank_length * np.array([c, 0, -s])  # right pedal
    right = self.crank_axle + arm + [0, -self.pedal_offset, 0]
    left = self.crank_axle - arm + [0, self.pedal_offset, 0]
    if self.crank_on_fork:
      left, right = self._steer(left, steer), self._steer(right, steer)
    return left, right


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


@dataclasses.dataclass
class Pose:
  """IK result.

  Attributes:
    joints: Target angle of every rider hinge (= servo), rad.
    pelvis_pos: Pelvis position in the bicycle frame.
    pelvis_quat: Pelvis orientation in the bicycle frame (w, x, y, z).
    reachable: False if a limb had to be stretched short of its target.
    points: Where the IK puts shoulders, elbows, grips, hips, knees, ankles,
      pedals (bicycle frame), for checks and drawing.
  """
  joints: Dict[str, float]
  pelvis_pos: np.ndarray
  pelvis_quat: np.ndarray
  reachable: bool
  points: Dict[str, np.ndarray]

  def out_of_range(self):
    """Names of joints whose target is outside the joint's range."""
    out = []
    for name, _, _, _, (lo, hi) in _JOINTS:
      if not lo - 1e-9 <= self.joints[name] <= hi + 1e-9:
        out.append(name)
    return out


def _two_link(root, target, l1, l2, bow):
  """Middle joint of a 2-link chain root -> target bowing towards `bow`.

  Returns (middle point, reachable). Out of reach: the chain is stretched
  towards the target (or folded if too close).
  """
  d = target - root
  dist = math.sqrt(d @ d)
  dhat = d / dist
  b = bow - (bow @ dhat) * dhat
  b = _unit(b)
  reachable = abs(l1 - l2) <= dist <= l1 + l2
  dc = float(np.clip(dist, abs(l1 - l2) + 1e-9, l1 + l2 - 1e-9))
  cos_a = (l1**2 + dc**2 - l2**2) / (2 * l1 * dc)
  a = math.acos(float(np.clip(cos_a, -1, 1)))
  return root + l1 * (math.cos(a) * dhat + math.sin(a) * b), reachable


def _limb_frame(direction, child_dir, bend_sign, fallback_x):
  """Frame of a proximal segment lying along `direction` (its -z).

  x is the component of the distal segment's direction normal to the
  proximal one, times `bend_sign` (+1: the distal segment bends towards +x).
  """
  z = -direction
  perp = child_dir - (child_dir @ direction) * direction
  if np.linalg.norm(perp) < 1e-9:
    perp = fallback_x - (fallback_x @ z) * z
    bend_sign = 1.0
  x = _unit(bend_sign * perp)
  y = _cross(z, x)
  return np.column_stack([x, y, z])


_JOINTS = rider_lib.joints()
_AXES = {}
for _name, _, _, _axis, _ in _JOINTS:
  _prefix = _name.rsplit('_', 1)[0] + '_'
  _AXES.setdefault(_prefix, []).append(_axis)


def _joint_axes(prefix):
  """Axes of the hinges named `prefix`* (e.g. 'hip_left_'), in order."""
  return _AXES[prefix]


_ANKLE_RANGE = [rng for name, _, _, _, rng in _JOINTS
                if name == 'ankle_left'][0]


def _leg(hip, pedal, r_pel, geo, knee_out, foot_pitch, sgn, side):
  """Hip, knee and ankle angles putting the foot's pedal site on `pedal`."""
  d = _unit(pedal - hip)
  bow = math.cos(knee_out) * _EX + math.sin(knee_out) * sgn * _EY
  b = _unit(bow - (bow @ d) * d)
  n = _unit(_cross(b, d))  # leg plane normal = every leg frame's y
  x0 = _unit(_EX - (_EX @ n) * n)
  x_f = _rot(n, foot_pitch) @ x0
  z_f = _cross(x_f, n)
  r_foot = np.column_stack([x_f, n, z_f])
  ankle = pedal - r_foot @ geo.ball
  knee, ok = _two_link(hip, ankle, geo.thigh, geo.shank, b)
  t = _unit(knee - hip)
  s = _unit(ankle - knee) if ok else t
  r_th = _limb_frame(t, s, -1.0, b)
  kn = math.atan2(-s @ r_th[:, 0], -s @ r_th[:, 2])
  q = _euler_to_joints(r_pel.T @ r_th, _joint_axes(f'hip_{side}_'))
  local = (r_th @ _ry(kn)).T @ x_f
  joints = {f'hip_{side}_flex': q[0], f'hip_{side}_abd': q[1],
            f'hip_{side}_rot': q[2], f'knee_{side}': kn,
            f'ankle_{side}': math.atan2(local[2], local[0])}
  points = {f'hip_{side}': hip, f'knee_{side}': knee,
            f'ankle_{side}': ankle, f'pedal_{side}': pedal}
  return joints, points, ok


def solve(bike: BikeGeometry, geo: rider_lib.RiderGeometry,
          target: PoseTarget) -> Pose:
  """Joint targets that put hands on grips and feet on pedals."""
  joints = {}
  points = {}
  reachable = True
  r_pel = _ry(target.pelvis_pitch)
  p_pel = np.asarray(target.pelvis, float)
  phi, psi, chi = target.torso
  r_torso = _ry(phi) @ _rot(_EX, psi) @ _rot(_EZ, chi)
  q = _euler_to_joints(r_pel.T @ r_torso, _joint_axes('pelvis_'))
  joints.update(pelvis_sagittal=q[0], pelvis_coronal=q[1],
                pelvis_transverse=q[2])
  p_torso = p_pel + r_pel @ geo.lumbar
  grips = bike.grips(target.steer)
  pedals = bike.pedals(target.crank, target.steer)
  for k, (side, sgn) in enumerate((('left', 1.0), ('right', -1.0))):
    mirror = np.array([1.0, sgn, 1.0])
    # ---- arm: scapula fixed at 0, wrist straight.
    joints[f'scapula_{side}_elevation'] = 0.0
    joints[f'scapula_{side}_protraction'] = 0.0
    joints[f'wrist_{side}_flex'] = 0.0
    joints[f'wrist_{side}_dev'] = 0.0
    r_parent = r_torso
    shoulder = p_torso + r_torso @ (geo.sc_joint * mirror
                                    + geo.clavicle * mirror)
    points[f'shoulder_{side}'] = shoulder
    l2 = geo.forearm + geo.grip
    if grips is not None:
      grip = grips[k]
      bow = (math.cos(target.elbow_out) * -_EZ
             + math.sin(target.elbow_out) * sgn * _EY)
      elbow, ok = _two_link(shoulder, grip, geo.upper_arm, l2, bow)
      reachable &= ok
      u = _unit(elbow - shoulder)
      f = _unit(grip - elbow) if ok else u
      r_ua = _limb_frame(u, f, 1.0, r_parent[:, 0])
      e = math.atan2(f @ r_ua[:, 0], -f @ r_ua[:, 2])
      q = _euler_to_joints(r_parent.T @ r_ua,
                           _joint_axes(f'shoulder_{side}_'))
      points[f'elbow_{side}'] = elbow
      points[f'grip_{side}'] = elbow + l2 * f
    else:  # no handlebar: arms hang
      q, e = (0.0, 0.0, 0.0), 0.0
    joints[f'shoulder_{side}_flex'] = q[0]
    joints[f'shoulder_{side}_abd'] = q[1]
    joints[f'shoulder_{side}_rot'] = q[2]
    joints[f'elbow_{side}'] = e
    # ---- leg: the foot keeps its pitch in the leg plane, or pitches further
    # (toe down or up) when the ankle would leave its range.
    hip = p_pel + r_pel @ (geo.hip * mirror)
    pedal = pedals[k]
    lo, hi = _ANKLE_RANGE
    pitch = target.foot_pitch
    for _ in range(20):
      leg = _leg(hip, pedal, r_pel, geo, target.knee_out, pitch, sgn, side)
      excess = leg[0][f'ankle_{side}'] - float(np.clip(
          leg[0][f'ankle_{side}'], lo, hi))
      if abs(excess) < 1e-9:
        break
      pitch += excess
    leg_joints, leg_points, ok = leg
    reachable &= ok
    joints.update(leg_joints)
    points.update(leg_points)
  return Pose(joints=joints, pelvis_pos=p_pel, pelvis_quat=_quat(r_pel),
              reachable=bool(reachable), points=points)


def _shoulder_z(geo):
  return geo.lumbar + geo.sc_joint + geo.clavicle


def default_target(bike: BikeGeometry, geo: rider_lib.RiderGeometry,
                   steer: float = 0.0, crank: float = 0.0) -> PoseTarget:
  """A seated riding pose: pelvis on the saddle, arms at 85% of their reach.

  The pelvis sits 0.06 H / 1.75 above and 0.03 m ahead of the saddle top,
  lower if needed so that the leg at the bottom of the stroke is at most
  95% extended; the torso leans forward until the grips are within reach.
  """
  k = geo.height / 1.75
  tgt = PoseTarget(pelvis=bike.seat + [0.03 * k, 0, 0.06 * k],
                   torso=np.zeros(3), steer=steer, crank=crank)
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
