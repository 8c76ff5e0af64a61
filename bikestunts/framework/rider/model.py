"""An articulated adult rider, built with `dm_control.mjcf`.

Segment lengths, masses, centre-of-mass positions and radii of gyration are
the male values of de Leva (1996), "Adjustments to Zatsiorsky-Seluyanov's
segment inertia parameters", J. Biomechanics 29(9):1223-1230, Table 4,
scaled to the rider's height (lengths, by height / 1.741 m, de Leva's
reference stature) and mass (by mass fractions). See docs/rider.md.

Zero pose: standing upright, arms hanging, feet forward. Axes as the
bicycle's: x forward, y left, z up. Positive angles are anatomical
flexion / abduction / internal rotation / elevation / protraction /
dorsiflexion (axes are mirrored left to right); the pelvis-torso joint is
sagittal φ (about +y, > 0 bends forward), coronal ψ (about +x, > 0 leans
right), transverse χ (about +z, > 0 turns left).

Named elements (``rider/`` prefix in a scene): body ``pelvis`` (the root; the
scene adds the free joint on its attachment frame), sites ``grip_left``,
``grip_right`` (in the palms), ``pedal_left``, ``pedal_right`` (under the
balls of the feet), one hinge and one position servo of the same name per
degree of freedom (`JOINTS`).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Any, Mapping, Optional

import numpy as np
from dm_control import mjcf

from bikestunts.framework.sim import names
from bikestunts.framework import config as config_lib

# Rider geoms touch the terrain (contype 1, conaffinity 3) and nothing else:
# not the wheels (1, 1), the frame parts (2, 0) nor each other.
RIDER_CONTYPE, RIDER_CONAFFINITY = 2, 0

DE_LEVA_STATURE = 1.741  # m, mean stature of de Leva's male sample

# de Leva (1996) Table 4, males: length (mm), mass (% body mass), COM (% of
# length from the proximal end), radii of gyration (% of length) about the
# sagittal (x), transverse (y) and longitudinal (z) axes.
DE_LEVA_MALE = {
    #               length  mass   com    r_sag r_trans r_long
    'head':        (203.3,  6.94, 59.76, 36.2, 37.6, 31.2),   # VERT-CERV
    'upper_trunk': (242.1, 15.96, 50.66, 50.5, 32.0, 46.5),   # CERV-XYPH
    'mid_trunk':   (215.5, 16.33, 45.02, 48.2, 38.3, 46.8),   # XYPH-OMPH
    'lower_trunk': (145.7, 11.17, 61.15, 61.5, 55.1, 58.7),   # OMPH-MIDH
    'upper_arm':   (281.7,  2.71, 57.72, 28.5, 26.9, 15.8),   # SJC-EJC
    'forearm':     (268.9,  1.62, 45.74, 27.6, 26.5, 12.1),   # EJC-WJC
    'hand':        ( 86.2,  0.61, 79.00, 62.8, 51.3, 40.1),   # WJC-MET3
    'thigh':       (422.2, 14.16, 40.95, 32.9, 32.9, 14.9),   # HJC-KJC
    'shank':       (434.0,  4.33, 44.59, 25.5, 24.9, 10.3),   # KJC-LMAL
    'foot':        (258.1,  1.37, 44.15, 25.7, 24.5, 12.4),   # HEEL-TTIP
}
# The shoulder girdle is part of de Leva's upper trunk; each clavicle/scapula
# segment takes this fraction of body mass out of it (our assumption).
SCAPULA_MASS_PERCENT = 0.5

# Table 4 of Tan et al. 2014, "balance and steering (flat)" row, N m.
GROUPS = ('wrist', 'elbow', 'scapula', 'shoulder', 'pelvis', 'hip', 'knee',
           'ankle')


@dataclasses.dataclass
class TorqueLimits:
  """Torque limit of each joint group, N m (Tan et al. 2014, Table 4)."""
  wrist: float = 50.0
  elbow: float = 150.0
  scapula: float = 200.0
  shoulder: float = 550.0
  pelvis: float = 2000.0
  hip: float = 500.0
  knee: float = 500.0
  ankle: float = 500.0


@dataclasses.dataclass
class RiderSpec:
  """Parameters of the adult rider.

  Attributes:
    kind: Must be 'adult'.
    height: Standing height, m.
    mass: Total mass, kg.
    torque_limits: Servo force range per joint group, N m.
    servo_saturation: kp = torque limit / this angle (rad): the servo
      saturates at this tracking error.
    damping_ratio: kv = 2 ζ sqrt(kp I), I the distal inertia about the joint.
    armature: Joint armature, kg m^2 (regularizes the light distal joints).
    seated: Initial state of the pelvis-seat weld.
    skin_color: RGBA of head and hands.
    shirt_color: RGBA of torso and arms.
    shorts_color: RGBA of pelvis and thighs.
    shoe_color: RGBA of the feet.
  """
  kind: str = 'adult'
  height: float = 1.75
  mass: float = 70.0
  torque_limits: TorqueLimits = dataclasses.field(default_factory=TorqueLimits)
  servo_saturation: float = 0.25
  damping_ratio: float = 1.0
  armature: float = 0.04
  seated: bool = True
  skin_color: tuple = (0.87, 0.70, 0.58, 1.0)
  shirt_color: tuple = (0.85, 0.25, 0.15, 1.0)
  shorts_color: tuple = (0.12, 0.12, 0.16, 1.0)
  shoe_color: tuple = (0.92, 0.92, 0.92, 1.0)

  @classmethod
  def from_config(cls, cfg: Mapping[str, Any]) -> 'RiderSpec':
    cfg = config_lib.to_plain(cfg)
    spec = config_lib.from_mapping(cls, cfg, context='rider')
    if spec.kind != 'adult':
      raise ValueError(f"rider: kind must be 'adult', got {spec.kind!r}")
    if spec.height <= 0 or spec.mass <= 0:
      raise ValueError('rider: height and mass must be positive')
    return spec


# Joints: name -> (group, body, axis for the left side (right side mirrored
# by `_mirror`), range in degrees). Bilateral joints use a {side} placeholder.
JOINT_TABLE = [
    ('pelvis_sagittal', 'pelvis', 'torso', (0, 1, 0), (-30, 80)),
    ('pelvis_coronal', 'pelvis', 'torso', (1, 0, 0), (-35, 35)),
    ('pelvis_transverse', 'pelvis', 'torso', (0, 0, 1), (-45, 45)),
    ('scapula_{side}_elevation', 'scapula', 'scapula_{side}', (1, 0, 0),
     (-10, 40)),
    ('scapula_{side}_protraction', 'scapula', 'scapula_{side}', (0, 0, -1),
     (-25, 25)),
    ('shoulder_{side}_flex', 'shoulder', 'upper_arm_{side}', (0, -1, 0),
     (-60, 180)),
    ('shoulder_{side}_abd', 'shoulder', 'upper_arm_{side}', (1, 0, 0),
     (-40, 180)),
    ('shoulder_{side}_rot', 'shoulder', 'upper_arm_{side}', (0, 0, -1),
     (-90, 90)),
    ('elbow_{side}', 'elbow', 'forearm_{side}', (0, -1, 0), (0, 150)),
    ('wrist_{side}_flex', 'wrist', 'hand_{side}', (0, -1, 0), (-70, 80)),
    ('wrist_{side}_dev', 'wrist', 'hand_{side}', (1, 0, 0), (-30, 20)),
    ('hip_{side}_flex', 'hip', 'thigh_{side}', (0, -1, 0), (-20, 125)),
    ('hip_{side}_abd', 'hip', 'thigh_{side}', (1, 0, 0), (-30, 45)),
    ('hip_{side}_rot', 'hip', 'thigh_{side}', (0, 0, -1), (-45, 45)),
    ('knee_{side}', 'knee', 'shank_{side}', (0, 1, 0), (0, 140)),
    ('ankle_{side}', 'ankle', 'foot_{side}', (0, -1, 0), (-50, 20)),
]


def _mirror(axis, side):
  """Right-side axis: mirroring in y flips the x and z components."""
  x, y, z = axis
  return (x, y, z) if side == 'left' else (-x, y, -z)


def joints():
  """All rider hinges: list of (name, group, body, axis, (lo, hi) rad)."""
  out = []
  for name, group, body, axis, rng in JOINT_TABLE:
    sides = ('left', 'right') if '{side}' in name else (None,)
    for side in sides:
      out.append((name.format(side=side), group, body.format(side=side),
                  _mirror(axis, side or 'left'),
                  (math.radians(rng[0]), math.radians(rng[1]))))
  return out


JOINTS = [j[0] for j in joints()]


@dataclasses.dataclass
class Segment:
  """Mass properties of one body in its own frame (origin at the joint)."""
  mass: float
  com: np.ndarray
  inertia: np.ndarray  # diagonal, about the COM


@dataclasses.dataclass
class RiderGeometry:
  """Joint offsets and lengths in m, in the zero (standing) pose.

  Bilateral offsets are for the left side; the right side has y negated.
  """
  height: float
  mass: float
  lumbar: np.ndarray      # pelvis origin (hip centres' midpoint) -> torso
  neck: np.ndarray        # torso -> head (cervicale)
  sc_joint: np.ndarray    # torso -> scapula (sternoclavicular) joint
  clavicle: np.ndarray    # scapula joint -> shoulder joint centre
  hip: np.ndarray         # pelvis -> hip joint centre
  upper_arm: float
  forearm: float
  grip: float             # wrist -> grip site, along the hand
  hand: float
  thigh: float
  shank: float
  ankle_height: float     # ankle (malleolus) above the sole
  foot: float             # heel to toe tip
  heel: float             # heel behind the ankle
  ball: np.ndarray        # ankle -> pedal site (x forward, z down)
  head_length: float      # cervicale to vertex
  segments: dict

  @property
  def arm_reach(self) -> float:
    return self.upper_arm + self.forearm + self.grip

  @property
  def leg_reach(self) -> float:
    return self.thigh + self.shank

  @functools.cached_property
  def ik_floats(self) -> tuple:
    """What `pose.solve` reads, as floats and float tuples, made once (it
    runs every control step; treat a `RiderGeometry` as immutable): lumbar,
    shoulder offset from the torso, hip offset, ball, thigh, shank, upper
    arm, forearm + grip."""
    def vec(a):
      return tuple(float(x) for x in a)
    return (vec(self.lumbar), vec(self.sc_joint + self.clavicle),
            vec(self.hip), vec(self.ball), float(self.thigh),
            float(self.shank), float(self.upper_arm),
            float(self.forearm + self.grip))


def _seg(name, total_mass, scale):
  length, mass_pc, com_pc, rs, rt, rl = DE_LEVA_MALE[name]
  length = length * 1e-3 * scale
  mass = mass_pc / 100 * total_mass
  radii = np.array([rs, rt, rl]) / 100 * length
  return length, mass, com_pc / 100 * length, mass * radii**2


def geometry(spec: RiderSpec) -> RiderGeometry:
  """Scales de Leva's table to `spec` (see docs/rider.md for assumptions)."""
  h, m = spec.height, spec.mass
  s = h / DE_LEVA_STATURE
  segs = {}
  l_lt, m_lt, c_lt, i_lt = _seg('lower_trunk', m, s)
  l_ut, m_ut, c_ut, i_ut = _seg('upper_trunk', m, s)
  l_mt, m_mt, c_mt, i_mt = _seg('mid_trunk', m, s)
  l_head, m_head, c_head, i_head = _seg('head', m, s)
  l_ua, m_ua, c_ua, i_ua = _seg('upper_arm', m, s)
  l_fa, m_fa, c_fa, i_fa = _seg('forearm', m, s)
  l_hd, m_hd, c_hd, i_hd = _seg('hand', m, s)
  l_th, m_th, c_th, i_th = _seg('thigh', m, s)
  l_sh, m_sh, c_sh, i_sh = _seg('shank', m, s)
  l_ft, m_ft, c_ft, i_ft = _seg('foot', m, s)
  # Pelvis: lower trunk, OMPH above the hip centres' midpoint (MIDH).
  segs['pelvis'] = Segment(m_lt, np.array([0, 0, l_lt - c_lt]), i_lt)
  # Torso: middle + upper trunk minus the two scapulae, OMPH to CERV.
  m_scap = SCAPULA_MASS_PERCENT / 100 * m
  m_ut -= 2 * m_scap
  i_ut = i_ut * (m_ut / (m_ut + 2 * m_scap))
  z_mt, z_ut = l_mt - c_mt, l_mt + l_ut - c_ut
  m_torso = m_mt + m_ut
  z_torso = (m_mt * z_mt + m_ut * z_ut) / m_torso
  i_torso = (i_mt + i_ut + m_mt * (z_mt - z_torso)**2 * np.array([1, 1, 0])
             + m_ut * (z_ut - z_torso)**2 * np.array([1, 1, 0]))
  segs['torso'] = Segment(m_torso, np.array([0, 0, z_torso]), i_torso)
  l_torso = l_mt + l_ut
  # Stature closure: de Leva's lengths run between surface landmarks and sum
  # to less than the stature; the ankle height is 0.039 H (Drillis and
  # Contini 1966) and the head segment (CERV to vertex) takes the remainder.
  ankle_h = 0.039 * h
  head_len = h - ankle_h - l_sh - l_th - l_lt - l_torso
  # Head COM: de Leva's distance below the vertex.
  segs['head'] = Segment(m_head, np.array([0, 0, head_len - (l_head - c_head)
                                           ]), i_head)
  # Shoulder girdle: the scapula joint sits just below the cervicale; the
  # shoulder joint centre 0.1 H lateral (biacromial breadth minus the joint
  # depth), 0.02 H below it.
  sc = np.array([0.0, 0.02 * h, l_torso - 0.02 * h])
  clav = np.array([0.0, 0.1 * h - 0.02 * h, -0.02 * h])
  lc = float(np.linalg.norm(clav))
  segs['scapula'] = Segment(m_scap, clav / 2,
                            m_scap * np.array([1, 1, 1]) * (0.3 * lc)**2)
  segs['upper_arm'] = Segment(m_ua, np.array([0, 0, -c_ua]), i_ua)
  segs['forearm'] = Segment(m_fa, np.array([0, 0, -c_fa]), i_fa)
  segs['hand'] = Segment(m_hd, np.array([0, 0, -c_hd]), i_hd)
  segs['thigh'] = Segment(m_th, np.array([0, 0, -c_th]), i_th)
  segs['shank'] = Segment(m_sh, np.array([0, 0, -c_sh]), i_sh)
  heel = 0.25 * l_ft
  segs['foot'] = Segment(m_ft, np.array([c_ft - heel, 0, -0.6 * ankle_h]),
                         i_ft[[2, 1, 0]])  # long axis along x
  # Ball of the foot (MTP joints) at 73% of the foot length from the heel;
  # the pedal axle 1 cm under the sole (toe clips).
  ball = np.array([0.73 * l_ft - heel, 0.0, -ankle_h - 0.01])
  return RiderGeometry(
      height=h, mass=m, lumbar=np.array([0, 0, l_lt]),
      neck=np.array([0, 0, l_torso]), sc_joint=sc, clavicle=clav,
      hip=np.array([0, 0.05 * h, 0]), upper_arm=l_ua, forearm=l_fa,
      grip=0.6 * l_hd, hand=l_hd, thigh=l_th, shank=l_sh,
      ankle_height=ankle_h, foot=l_ft, heel=heel, ball=ball,
      head_length=head_len, segments=segs)


def _distal_inertia(geo: RiderGeometry, group: str) -> float:
  """Inertia of everything distal to a joint group about its axis, kg m^2.

  Limbs straight (a conservative upper bound for the servo damping).
  """
  seg = geo.segments

  def chain(parts):
    total, offset = 0.0, 0.0
    for name, length in parts:
      sg = seg[name]
      d = offset + float(np.linalg.norm(sg.com))
      total += sg.mass * d**2 + float(np.max(sg.inertia[:2]))
      offset += length
    return total
  arm = [('upper_arm', geo.upper_arm), ('forearm', geo.forearm),
         ('hand', geo.hand)]
  leg = [('thigh', geo.thigh), ('shank', geo.shank), ('foot', geo.foot)]
  if group == 'wrist':
    return chain(arm[2:])
  if group == 'elbow':
    return chain(arm[1:])
  if group in ('shoulder', 'scapula'):
    return chain(arm) + (seg['scapula'].mass * 0.02 if group == 'scapula'
                         else 0.0)
  if group == 'hip':
    return chain(leg)
  if group == 'knee':
    return chain(leg[1:])
  if group == 'ankle':
    return chain(leg[2:])
  # Pelvis-torso joint: torso, head and both arms about the lumbar joint.
  top = seg['torso'].mass * seg['torso'].com[2]**2 + seg['torso'].inertia[0]
  top += seg['head'].mass * (geo.neck[2] + seg['head'].com[2])**2
  top += 2 * (seg['upper_arm'].mass + seg['forearm'].mass
              + seg['hand'].mass) * (geo.neck[2] - 0.2)**2
  return top


def servo_gains(spec: RiderSpec, geo: Optional[RiderGeometry] = None):
  """(kp, kv, force limit) per joint group."""
  geo = geo or geometry(spec)
  out = {}
  for group in GROUPS:
    limit = float(getattr(spec.torque_limits, group))
    kp = limit / spec.servo_saturation
    inertia = _distal_inertia(geo, group) + spec.armature
    kv = 2 * spec.damping_ratio * math.sqrt(kp * inertia)
    out[group] = (kp, kv, limit)
  return out


def _capsule(body, name, start, end, radius, rgba):
  body.add('geom', name=name, type='capsule', fromto=list(start) + list(end),
           size=[radius], rgba=list(rgba), contype=RIDER_CONTYPE,
           conaffinity=RIDER_CONAFFINITY, group=1)


def _ellipsoid(body, name, pos, size, rgba):
  body.add('geom', name=name, type='ellipsoid', pos=list(pos), size=list(size),
           rgba=list(rgba), contype=RIDER_CONTYPE,
           conaffinity=RIDER_CONAFFINITY, group=1)


def _inertial(body, segment: Segment):
  body.add('inertial', pos=list(segment.com), mass=segment.mass,
           diaginertia=list(np.maximum(segment.inertia, 1e-6)))


def build(spec: RiderSpec) -> mjcf.RootElement:
  """Builds the rider's MJCF model (name 'rider') in the zero pose."""
  geo = geometry(spec)
  k = spec.height / 1.75  # geom thickness scale
  seg = geo.segments
  model = config_lib.new_model('rider')
  skin, shirt = spec.skin_color, spec.shirt_color
  shorts, shoes = spec.shorts_color, spec.shoe_color
  bodies = {}
  pelvis = model.worldbody.add('body', name='pelvis')
  _inertial(pelvis, seg['pelvis'])
  _ellipsoid(pelvis, 'pelvis', [0, 0, 0.45 * geo.lumbar[2]],
             [0.09 * k, geo.hip[1] + 0.04 * k, 0.08 * k], shorts)
  torso = pelvis.add('body', name='torso', pos=list(geo.lumbar))
  bodies['torso'] = torso
  _inertial(torso, seg['torso'])
  _capsule(torso, 'belly', [0, -0.05 * k, 0.08 * k], [0, 0.05 * k, 0.08 * k],
           0.11 * k, shirt)
  _capsule(torso, 'chest', [0, -0.07 * k, geo.neck[2] - 0.13 * k],
           [0, 0.07 * k, geo.neck[2] - 0.13 * k], 0.12 * k, shirt)
  head = torso.add('body', name='head', pos=list(geo.neck))
  _inertial(head, seg['head'])
  _capsule(head, 'neck', [0, 0, 0], [0, 0, 0.06 * k], 0.05 * k, skin)
  head_r = 0.115 * k
  _ellipsoid(head, 'head', [0.01, 0, geo.head_length - head_r],
             [0.095 * k, 0.08 * k, head_r], skin)
  for side, sgn in (('left', 1.0), ('right', -1.0)):
    mirror = np.array([1.0, sgn, 1.0])
    scap = torso.add('body', name=f'scapula_{side}',
                     pos=list(geo.sc_joint * mirror))
    bodies[f'scapula_{side}'] = scap
    scap.add('site', name=f'shoulder_{side}', pos=list(geo.clavicle * mirror),
             size=[0.01], group=3)
    s = Segment(seg['scapula'].mass, seg['scapula'].com * mirror,
                seg['scapula'].inertia)
    _inertial(scap, s)
    _capsule(scap, f'clavicle_{side}', [0, 0, 0], geo.clavicle * mirror,
             0.04 * k, shirt)
    ua = scap.add('body', name=f'upper_arm_{side}',
                  pos=list(geo.clavicle * mirror))
    bodies[f'upper_arm_{side}'] = ua
    _inertial(ua, seg['upper_arm'])
    _capsule(ua, f'upper_arm_{side}', [0, 0, 0], [0, 0, -geo.upper_arm],
             0.045 * k, shirt)
    fa = ua.add('body', name=f'forearm_{side}', pos=[0, 0, -geo.upper_arm])
    bodies[f'forearm_{side}'] = fa
    _inertial(fa, seg['forearm'])
    _capsule(fa, f'forearm_{side}', [0, 0, 0], [0, 0, -geo.forearm],
             0.035 * k, skin)
    hand = fa.add('body', name=f'hand_{side}', pos=[0, 0, -geo.forearm])
    bodies[f'hand_{side}'] = hand
    _inertial(hand, seg['hand'])
    _ellipsoid(hand, f'hand_{side}', [0, 0, -geo.hand / 2],
               [0.025 * k, 0.045 * k, geo.hand / 2 + 0.01], skin)
    hand.add('site', name=f'grip_{side}', pos=[0, 0, -geo.grip], size=[0.015],
             rgba=[0.9, 0.6, 0.1, 0.6], group=3)
    th = pelvis.add('body', name=f'thigh_{side}', pos=list(geo.hip * mirror))
    bodies[f'thigh_{side}'] = th
    _inertial(th, seg['thigh'])
    _capsule(th, f'thigh_{side}', [0, 0, -0.02], [0, 0, -geo.thigh + 0.04],
             0.07 * k, shorts)
    sh = th.add('body', name=f'shank_{side}', pos=[0, 0, -geo.thigh])
    bodies[f'shank_{side}'] = sh
    _inertial(sh, seg['shank'])
    _capsule(sh, f'shank_{side}', [0, 0, 0], [0, 0, -geo.shank + 0.03],
             0.05 * k, skin)
    ft = sh.add('body', name=f'foot_{side}', pos=[0, 0, -geo.shank])
    bodies[f'foot_{side}'] = ft
    _inertial(ft, seg['foot'])
    r = 0.03 * k
    sole = -geo.ankle_height + r
    _capsule(ft, f'foot_{side}', [-geo.heel + r, 0, sole],
             [geo.foot - geo.heel - r, 0, sole], r, shoes)
    ft.add('site', name=f'pedal_{side}', pos=list(geo.ball), size=[0.015],
           rgba=[0.2, 0.8, 0.2, 0.6], group=3)
  gains = servo_gains(spec, geo)
  for name, group, body, axis, (lo, hi) in joints():
    bodies[body].add('joint', name=name, type='hinge', axis=list(axis),
                     range=[lo, hi], limited=True, armature=spec.armature)
    kp, kv, limit = gains[group]
    model.actuator.add('position', name=name, joint=name, kp=kp, kv=kv,
                       ctrlrange=[lo, hi], ctrllimited=True,
                       forcerange=[-limit, limit], forcelimited=True)
  return model


def quat_mul(a, b):
  """Hamilton product of two (w, x, y, z) quaternions."""
  w1, x1, y1, z1 = a
  w2, x2, y2, z2 = b
  return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                   w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                   w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                   w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def quat_mat(q):
  """Rotation matrix of a unit (w, x, y, z) quaternion."""
  w, x, y, z = q
  return np.array([
      [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def root_joint_id(physics, prefix: str = 'rider/') -> int:
  """Id of the rider's free joint (dm_control names it 'rider/root/')."""
  return names.free_joint_id(physics.model, prefix, 'a rider')


def set_pose(physics, pose, steer: float = 0.0, crank: float = 0.0,
             prefix: str = 'rider/', bike_prefix: str = 'bike/') -> None:
  """Puts the rider in `pose` on the cycle where it is now, at rest.

  Sets the handlebar and crank angles (and the driven wheel so the chain
  equality holds), the rider's free joint from the cycle frame's current
  world pose, every rider hinge and its servo target; rider velocities zero.
  """
  named = physics.named

  def find(name, kind):
    try:
      return physics.model.name2id(name, kind)
    except Exception:  # dm_control raises on missing names
      return -1
  if find(bike_prefix + 'steer', 'joint') >= 0:
    named.data.qpos[bike_prefix + 'steer'] = steer
  named.data.qpos[bike_prefix + 'crank'] = crank
  eq = find(bike_prefix + 'chain', 'equality')
  if eq >= 0:
    c0, c1 = physics.model.eq_data[eq, 0], physics.model.eq_data[eq, 1]
    wheel = physics.model.eq_obj2id[eq]
    physics.data.qpos[physics.model.jnt_qposadr[wheel]] = (crank - c0) / c1
  physics.forward()
  bpos = named.data.xpos[bike_prefix + 'frame'].copy()
  bquat = named.data.xquat[bike_prefix + 'frame'].copy()
  root = root_joint_id(physics, prefix)
  adr = physics.model.jnt_qposadr[root]
  physics.data.qpos[adr:adr + 3] = bpos + quat_mat(bquat) @ pose.pelvis_pos
  physics.data.qpos[adr + 3:adr + 7] = quat_mul(bquat, pose.pelvis_quat)
  dof = physics.model.jnt_dofadr[root]
  physics.data.qvel[dof:dof + 6] = 0.0
  for name, value in pose.joints.items():
    named.data.qpos[prefix + name] = value
    named.data.qvel[prefix + name] = 0.0
    named.data.ctrl[prefix + name] = value
  physics.forward()
