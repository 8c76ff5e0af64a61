"""Parametric bicycle and unicycle models, built with `dm_control.mjcf`.

Every cycle is described in the parameterization of the Whipple benchmark
(Meijaard et al. 2007): wheelbase, trail, steer-axis tilt, two wheels and two
rigid assemblies (rear frame and front fork), each with a mass, a centre of
mass and an inertia tensor. Coordinates are MuJoCo's: origin at the rear
contact point, x forward, y left, z up. A unicycle is the same description
without a front assembly.

Named elements (``bike/`` prefix once attached to a scene):

* hinges ``steer``, ``rear_wheel``, ``front_wheel``, ``crank``;
* body ``frame`` (the rear frame; the free joint lives on its attachment frame);
* sites ``seat``, ``grip_left``, ``grip_right``, ``pedal_left``, ``pedal_right``;
* joint equality ``chain`` (crank to driven wheel, eq. 2 of Tan et al. 2014).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Mapping, Optional, Sequence

import numpy as np
from dm_control import mjcf

from bikestunts.framework import config as config_lib

# Collision bits: wheels touch terrain; frame parts touch terrain only.
WHEEL_CONTYPE, WHEEL_CONAFFINITY = 1, 1
PART_CONTYPE, PART_CONAFFINITY = 2, 0

_RUBBER = (0.12, 0.12, 0.12, 1.0)
_HUB = (0.7, 0.7, 0.72, 1.0)
_SPOKE = (0.85, 0.85, 0.88, 1.0)
# Collision-only geoms live in a group the viewer and renderer hide by default.
COLLISION_GROUP = 3


@dataclasses.dataclass
class RigidPart:
  """A rigid assembly: mass (kg), COM (x, z) in m, inertia about the COM.

  Attributes:
    mass: Mass in kg.
    com: (x, z) of the centre of mass, bicycle coordinates.
    inertia: (Ixx, Iyy, Izz, Ixz) in kg m^2, MuJoCo axes (y left, z up).
  """
  mass: float
  com: Sequence[float]
  inertia: Sequence[float]


@dataclasses.dataclass
class Wheel:
  """A wheel: rolling radius, mass and the two principal inertias.

  Attributes:
    radius: Rolling radius in m (to the tire's contact surface).
    mass: Mass in kg.
    inertia: (I_diametral, I_axial) in kg m^2 about the hub.
    tire_width: Width of the contact surface in m.
    tire_shape: 'cylinder' (flat tread of `tire_width`, as ODE's cylinder in
      the paper; a wide one is the paper's "training wheels") or 'ellipsoid'
      (a rounded tread; with a tiny width it is a knife edge).
  """
  radius: float
  mass: float
  inertia: Sequence[float]
  tire_width: float = 0.015
  tire_shape: str = 'cylinder'


@dataclasses.dataclass
class Drive:
  """The drivetrain: pedals coupled to the driven wheel by a joint equality.

  Attributes:
    kind: 'chain' (crank at the bottom bracket, ratio `gear_ratio`), 'direct'
      (crank on the driven wheel's hub, ratio 1) or 'none'.
    wheel: Driven wheel, 'rear' or 'front'.
    gear_ratio: Chainring teeth over sprocket teeth (wheel turns per crank turn).
    crank_length: Crank arm length in m.
    bottom_bracket: (x, z) of the crank axle for a chain drive.
    pedal_offset: Lateral distance of each pedal from the centre plane, m.
    crank_mass: Mass of the crankset in kg.
    crank_inertia: Axial inertia of the crankset in kg m^2.
  """
  kind: str = 'chain'
  wheel: str = 'rear'
  gear_ratio: float = 2.0
  crank_length: float = 0.17
  bottom_bracket: Sequence[float] = (0.4, 0.27)
  pedal_offset: float = 0.09
  crank_mass: float = 0.8
  crank_inertia: float = 0.005


@dataclasses.dataclass
class Contact:
  """Tire-ground contact parameters (MuJoCo soft constraints).

  The default `solref` is in MuJoCo's direct form (-stiffness, -damping).
  The damping also sets how hard the friction rows resist slip, and it is
  what makes the tires roll without slip as the Whipple benchmark assumes:
  400 keeps the benchmark's weave and castering eigenvalues within 2% at
  the default 1/300 s timestep (docs/validation.md); damping x timestep
  must stay below ~1.5 (400 x 1/300 = 1.33).

  Attributes:
    friction: Sliding friction coefficient.
    solref: MuJoCo solref: (-stiffness, -damping) or (timeconst, dampratio).
    solimp: MuJoCo solimp (dmin, dmax, width, midpoint, power).
  """
  friction: float = 1.2
  solref: Sequence[float] = (-2e4, -400.0)
  solimp: Sequence[float] = (0.95, 0.99, 0.001, 0.5, 2.0)


@dataclasses.dataclass
class BicycleSpec:
  """A whole cycle. See the module docstring for the coordinate frame.

  Attributes:
    name: Model name; becomes the element-name prefix in a scene.
    rear_wheel: The rear (for a unicycle, the only) wheel.
    frame: Rear frame, including anything rigidly fixed to it.
    front_wheel: Front wheel, or None for a unicycle.
    fork: Front assembly (fork, handlebar), or None for a unicycle.
    wheelbase: Distance between the wheel contacts, m.
    trail: Distance from the front contact back to the steer axis, m.
    steer_tilt_deg: Steer axis tilt from vertical, degrees.
    steer_range_deg: Symmetric steer limit in degrees, or None for no limit.
    steer_damping: Viscous damping of the passive steer hinge, N m s/rad.
    drive: Drivetrain.
    brake_torque: Maximum brake torque per wheel, N m: {'front': .., 'rear': ..}.
    seat: (x, z) of the saddle's top centre.
    grips: (x, y, z) of the left grip at zero steer; the right is mirrored.
    contact: Tire-ground contact parameters.
    frame_color: RGBA of the frame tubes.
  """
  name: str
  rear_wheel: Wheel
  frame: RigidPart
  front_wheel: Optional[Wheel] = None
  fork: Optional[RigidPart] = None
  wheelbase: float = 0.0
  trail: float = 0.0
  steer_tilt_deg: float = 18.0
  steer_range_deg: Optional[float] = None
  steer_damping: float = 0.0
  drive: Drive = dataclasses.field(default_factory=Drive)
  brake_torque: Mapping[str, float] = dataclasses.field(
      default_factory=lambda: {'front': 0.0, 'rear': 0.0})
  seat: Sequence[float] = (0.3, 0.9)
  grips: Optional[Sequence[float]] = None
  contact: Contact = dataclasses.field(default_factory=Contact)
  frame_color: Sequence[float] = (0.75, 0.1, 0.1, 1.0)

  @property
  def is_unicycle(self) -> bool:
    return self.front_wheel is None

  @property
  def steer_axis(self) -> np.ndarray:
    """Unit vector along the steer axis, pointing up and back."""
    lam = math.radians(self.steer_tilt_deg)
    return np.array([-math.sin(lam), 0.0, math.cos(lam)])

  def steer_axis_point(self, height: float) -> np.ndarray:
    """The point of the steer axis at the given height above the ground."""
    lam = math.radians(self.steer_tilt_deg)
    return np.array([self.wheelbase + self.trail - height * math.tan(lam),
                     0.0, height])

  def validate(self) -> None:
    """Raises ValueError naming the first inconsistent parameter."""
    if (self.front_wheel is None) != (self.fork is None):
      raise ValueError(f'bike {self.name!r}: front_wheel and fork must be '
                       'given together (both null for a unicycle)')
    for label, wheel in (('rear_wheel', self.rear_wheel),
                         ('front_wheel', self.front_wheel)):
      if wheel is None:
        continue
      if wheel.tire_shape not in ('cylinder', 'ellipsoid'):
        raise ValueError(f'bike {self.name!r}: {label}.tire_shape must be '
                         f"'cylinder' or 'ellipsoid', got {wheel.tire_shape!r}")
      if wheel.radius <= 0 or wheel.tire_width <= 0 or wheel.mass <= 0:
        raise ValueError(f'bike {self.name!r}: {label} radius, tire_width and '
                         'mass must be positive')
    if self.drive.kind not in ('chain', 'direct', 'none'):
      raise ValueError(f'bike {self.name!r}: drive.kind must be chain, direct '
                       f'or none, got {self.drive.kind!r}')
    if self.drive.wheel not in ('rear', 'front'):
      raise ValueError(f'bike {self.name!r}: drive.wheel must be rear or '
                       f'front, got {self.drive.wheel!r}')
    if self.drive.wheel == 'front' and self.is_unicycle:
      raise ValueError(f'bike {self.name!r}: a unicycle drives its only '
                       "wheel, drive.wheel must be 'rear'")
    if self.drive.kind == 'chain' and self.drive.gear_ratio <= 0:
      raise ValueError(f'bike {self.name!r}: drive.gear_ratio must be > 0')
    unknown = set(self.brake_torque) - {'front', 'rear'}
    if unknown:
      raise ValueError(f'bike {self.name!r}: brake_torque keys must be front '
                       f'and rear, got {sorted(unknown)}')

  @classmethod
  def from_config(cls, cfg: Mapping[str, Any]) -> 'BicycleSpec':
    """Builds a spec from a (Hydra/OmegaConf or plain) mapping."""
    cfg = config_lib.to_plain(cfg)
    return config_lib.from_mapping(cls, cfg, context=f"bike {cfg.get('name')!r}")


def total_mass(spec: BicycleSpec) -> float:
  """Total mass of the cycle in kg."""
  parts = [spec.rear_wheel, spec.frame, spec.front_wheel, spec.fork]
  mass = sum(p.mass for p in parts if p is not None)
  if spec.drive.kind != 'none':
    mass += spec.drive.crank_mass
  return mass


def _inertial(body, pos, mass, inertia) -> None:
  ixx, iyy, izz, ixz = inertia
  body.add('inertial', pos=list(pos), mass=mass,
           fullinertia=[ixx, iyy, izz, 0.0, ixz, 0.0])


def _add_wheel(parent, name: str, wheel: Wheel, hub_pos, contact: Contact,
               decorate: bool):
  """Adds a wheel body with its hinge, collision tire and (if `decorate`)
  a visual tire ring, rim, hub and spokes."""
  body = parent.add('body', name=name, pos=list(hub_pos))
  body.add('joint', name=name, type='hinge', axis=[0, 1, 0])
  i_diam, i_axial = wheel.inertia
  body.add('inertial', pos=[0, 0, 0], mass=wheel.mass,
           diaginertia=[i_diam, i_axial, i_diam])
  half = wheel.tire_width / 2
  size = ([wheel.radius, half] if wheel.tire_shape == 'cylinder'
          else [wheel.radius, wheel.radius, half])
  body.add('geom', name=f'{name}_tire', type=wheel.tire_shape, size=size,
           zaxis=[0, 1, 0], rgba=_RUBBER, friction=[contact.friction, 0, 0],
           condim=3, solref=list(contact.solref), solimp=list(contact.solimp),
           contype=WHEEL_CONTYPE, conaffinity=WHEEL_CONAFFINITY,
           group=COLLISION_GROUP)
  if not decorate:
    return body
  # Visual only: a tire ring, a rim, a hub and spokes.
  tube = max(half, 0.006)
  ring = 28
  for k in range(ring):
    a0, a1 = 2 * math.pi * k / ring, 2 * math.pi * (k + 1) / ring
    for label, radius, thickness, rgba in (
        ('tread', wheel.radius - tube, tube, _RUBBER),
        ('rim', wheel.radius - 2 * tube - 0.006, 0.006, _HUB)):
      p0 = [radius * math.cos(a0), 0, radius * math.sin(a0)]
      p1 = [radius * math.cos(a1), 0, radius * math.sin(a1)]
      body.add('geom', name=f'{name}_{label}{k}', type='capsule',
               fromto=p0 + p1, size=[thickness], rgba=rgba, contype=0,
               conaffinity=0, group=1, mass=0)
  body.add('geom', name=f'{name}_hub', type='cylinder',
           size=[0.03, max(half, 0.02) + 0.005], zaxis=[0, 1, 0], rgba=_HUB,
           contype=0, conaffinity=0, group=1, mass=0)
  spokes = 8
  for k in range(spokes):
    angle = math.pi * k / spokes
    end = np.array([math.cos(angle), 0, math.sin(angle)]) * (
        wheel.radius - 2 * tube)
    body.add('geom', name=f'{name}_spoke{k}', type='capsule',
             fromto=list(-end) + list(end), size=[0.0015], rgba=_SPOKE,
             contype=0, conaffinity=0, group=1, mass=0)
  return body


def _tube(body, name, start, end, radius, rgba):
  body.add('geom', name=name, type='capsule', fromto=list(start) + list(end),
           size=[radius], rgba=list(rgba), contype=PART_CONTYPE,
           conaffinity=PART_CONAFFINITY, group=1, mass=0)


def _add_crank(parent, spec: BicycleSpec, axle_pos) -> None:
  """Adds the crankset: a hinge and two pedal sites on opposite arms.

  At crank angle 0 the right pedal points forward and the left one back.
  """
  drive = spec.drive
  crank = parent.add('body', name='crank', pos=list(axle_pos))
  crank.add('joint', name='crank', type='hinge', axis=[0, 1, 0])
  crank.add('inertial', pos=[0, 0, 0], mass=drive.crank_mass,
            diaginertia=[drive.crank_inertia / 2, drive.crank_inertia,
                         drive.crank_inertia / 2])
  length, offset = drive.crank_length, drive.pedal_offset
  for side, sign in (('right', 1.0), ('left', -1.0)):
    y = -offset if side == 'right' else offset
    pedal = [sign * length, y, 0.0]
    crank.add('geom', name=f'crank_arm_{side}', type='capsule',
              fromto=[0, y * 0.6, 0] + [pedal[0], y * 0.6, 0], size=[0.008],
              rgba=_HUB, contype=0, conaffinity=0, group=1, mass=0)
    crank.add('geom', name=f'pedal_{side}', type='box', pos=pedal,
              size=[0.045, 0.04, 0.01], rgba=(0.2, 0.2, 0.2, 1), contype=0,
              conaffinity=0, group=1, mass=0)
    crank.add('site', name=f'pedal_{side}', pos=pedal, size=[0.015],
              rgba=(0.2, 0.8, 0.2, 0.6), group=3)


def build(spec: BicycleSpec, decorate: bool = True) -> mjcf.RootElement:
  """Builds the MJCF model of a cycle.

  Args:
    spec: The cycle's parameters.
    decorate: Add the purely visual wheel geometry (rings, rims, spokes);
      off for fast headless simulation (the physics is identical).

  Returns:
    An `mjcf.RootElement` whose worldbody holds one body, ``frame``, to be
    attached to a scene (which adds the free joint).
  """
  spec.validate()
  model = config_lib.new_model(spec.name)
  frame = model.worldbody.add('body', name='frame')
  _inertial(frame, (spec.frame.com[0], 0, spec.frame.com[1]),
            spec.frame.mass, spec.frame.inertia)

  rear_r = spec.rear_wheel.radius
  rear_hub = np.array([0.0, 0.0, rear_r])
  seat = np.array([spec.seat[0], 0.0, spec.seat[1]])
  _add_wheel(frame, 'rear_wheel', spec.rear_wheel, rear_hub, spec.contact,
             decorate)
  frame.add('site', name='seat', pos=list(seat), size=[0.02],
            rgba=(0.2, 0.2, 0.9, 0.6), group=3)
  frame.add('geom', name='saddle', type='ellipsoid', pos=list(seat - [0, 0, 0.02]),
            size=[0.13, 0.06, 0.025], rgba=(0.1, 0.1, 0.1, 1),
            contype=PART_CONTYPE, conaffinity=PART_CONAFFINITY, group=1, mass=0)
  color = spec.frame_color

  fork_body = None
  if not spec.is_unicycle:
    front_r = spec.front_wheel.radius
    front_hub = np.array([spec.wheelbase, 0.0, front_r])
    axis = spec.steer_axis
    # Head tube: from just above the front tire (the fork crown) to handlebar
    # height; visual only, the fork's inertial is placed in bicycle coordinates.
    head_low = spec.steer_axis_point(2 * front_r + 0.03)
    head_high = spec.steer_axis_point(max(seat[2] - 0.05, head_low[2] + 0.1))
    fork_body = frame.add('body', name='fork', pos=list(head_low))
    steer_kwargs = dict(name='steer', type='hinge', axis=list(axis),
                        damping=spec.steer_damping)
    if spec.steer_range_deg is not None:
      r = math.radians(spec.steer_range_deg)
      steer_kwargs.update(limited=True, range=[-r, r])
    fork_body.add('joint', **steer_kwargs)
    _inertial(fork_body, np.array([spec.fork.com[0], 0, spec.fork.com[1]])
              - head_low, spec.fork.mass, spec.fork.inertia)
    _add_wheel(fork_body, 'front_wheel', spec.front_wheel,
               front_hub - head_low, spec.contact, decorate)
    # Fork blades to the hub, steerer up the head tube, handlebar.
    for side in (1, -1):
      blade_end = front_hub - head_low + [0, side * 0.04, 0]
      _tube(fork_body, f'fork_blade_{"l" if side > 0 else "r"}',
            [0, side * 0.02, 0], blade_end, 0.012, color)
    _tube(frame, 'head_tube', head_low, head_high, 0.02, color)
    grips = (np.array(spec.grips) if spec.grips is not None
             else head_high + [0.05, 0.22, 0.05])
    bar_centre = np.array([grips[0], 0.0, grips[2]])
    _tube(fork_body, 'stem', head_high - head_low, bar_centre - head_low, 0.012,
          _HUB)
    _tube(fork_body, 'handlebar', np.array([grips[0], grips[1], grips[2]]) - head_low,
          np.array([grips[0], -grips[1], grips[2]]) - head_low, 0.012, _HUB)
    for side, sign in (('left', 1.0), ('right', -1.0)):
      pos = np.array([grips[0], sign * grips[1], grips[2]]) - head_low
      fork_body.add('site', name=f'grip_{side}', pos=list(pos), size=[0.02],
                    rgba=(0.9, 0.6, 0.1, 0.6), group=3)
    # Frame tubes: seat stays, top tube, down tube (and chain stays below).
    _tube(frame, 'seat_stay', rear_hub, seat - [0, 0, 0.05], 0.012, color)
    _tube(frame, 'top_tube', seat - [0, 0, 0.08], head_high, 0.016, color)
  else:
    # Fork legs from the bearings up to a crown just above the tire.
    crown = np.array([0.0, 0.0, 2 * rear_r + 0.03])
    _tube(frame, 'seat_post', crown, seat - [0, 0, 0.03], 0.018, color)
    _tube(frame, 'unicycle_crown', crown + [0, 0.05, 0], crown - [0, 0.05, 0],
          0.012, color)
    for side in (1, -1):
      _tube(frame, f'unicycle_fork_{"l" if side > 0 else "r"}',
            rear_hub + [0, side * 0.05, 0], crown + [0, side * 0.05, 0],
            0.01, color)

  drive = spec.drive
  if drive.kind != 'none':
    if drive.kind == 'chain':
      bb = np.array([drive.bottom_bracket[0], 0.0, drive.bottom_bracket[1]])
      _add_crank(frame, spec, bb)
      _tube(frame, 'seat_tube', bb, seat - [0, 0, 0.05], 0.016, color)
      _tube(frame, 'chain_stay', rear_hub, bb, 0.012, color)
      if not spec.is_unicycle:
        _tube(frame, 'down_tube', bb, head_low + [0, 0, 0.03], 0.018, color)
      ratio = drive.gear_ratio
    else:
      ratio = 1.0
      if drive.wheel == 'rear':
        _add_crank(frame, spec, rear_hub)
      else:
        _add_crank(fork_body, spec, front_hub - head_low)
    driven = 'rear_wheel' if drive.wheel == 'rear' else 'front_wheel'
    # crank = wheel / ratio: the position form of the chain constraint (eq. 2).
    model.equality.add('joint', name='chain', joint1='crank', joint2=driven,
                       polycoef=[0, 1.0 / ratio, 0, 0, 0], solref=[0.002, 1])
  elif not spec.is_unicycle:
    _tube(frame, 'down_tube', rear_hub, head_low + [0, 0, 0.03], 0.018, color)
  # Brakes act as Coulomb friction on the wheel hinges (see physics.py); the
  # model carries their torque limits so that an exported file is complete.
  for wheel in ('front', 'rear'):
    model.custom.add('numeric', name=f'{wheel}_brake_max',
                     data=[float(spec.brake_torque.get(wheel, 0.0))])
  return model
