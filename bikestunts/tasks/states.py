"""The 25 observable states of Table 1 (Tan et al. 2014), by readable name,
and four of our own (the centre of mass over the rear contact).

Each state is a function of the physics and the episode's `Context` (time,
user commands, the rider's default pose). Pelvis and torso quantities are in
the bicycle frame's coordinates, as the paper states, and measured from the
default riding pose. The paper draws its axes graphics-style; we name the
directions instead (docs/mdp.md maps each name to the paper's symbol).
"""

from __future__ import annotations

import dataclasses
from typing import Callable, Dict, Optional

import numpy as np

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import pose as pose_lib

P = physics_lib.P
R = 'rider/'


@dataclasses.dataclass
class Context:
  """Per-episode information a state may need besides the physics.

  Attributes:
    time: Time since the start of the episode, s.
    desired: Current user commands by name (e.g. 'handlebar', 'pitch',
      'rear_wheel_speed', 'front_wheel_speed').
    pelvis0: Pelvis position in the bicycle frame at the episode's start
      (the default riding pose).
    torso0: Torso orientation angles (R = Ry(φ) Rx(ψ) Rz(χ)) at the start.
    step_cache: This control step's shared measurements (pelvis position,
      torso angles and rates), so that each is made once.
  """
  time: float = 0.0
  desired: Dict[str, float] = dataclasses.field(default_factory=dict)
  # Measurements several states share, made once per control step (cleared
  # by the task before it measures the states).
  step_cache: Dict[str, object] = dataclasses.field(default_factory=dict)
  pelvis0: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))
  torso0: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(3))


@dataclasses.dataclass(frozen=True)
class State:
  """An observable: name, the paper's symbol, description and unit.

  `scale` is the state's typical magnitude: policies see value / scale, so
  that every input starts out on a similar footing (NEAT's initial weights
  are of order one; an unscaled 0.05 rad would barely move a sigmoid).
  """
  name: str
  symbol: str
  description: str
  unit: str
  fn: Callable[[physics_lib.BikePhysics, Context], float]
  needs_rider: bool = False
  needs: Optional[str] = None  # a cycle part it needs: 'steer', 'front_wheel'
  scale: float = 1.0


def _frame_rotation(physics) -> np.ndarray:
  return physics.frame_xmat()


def pelvis_position(physics) -> np.ndarray:
  """Pelvis position in the bicycle frame."""
  d = physics.raw_data
  rot = _frame_rotation(physics)
  rel = (d.xpos[physics.body_id(R + 'pelvis')]
         - d.xpos[physics.body_id(P + 'frame')])
  return rot.T @ rel


def _cached(ctx: Context, key: str, fn, physics) -> np.ndarray:
  """fn(physics), made once per control step (ctx.step_cache)."""
  value = ctx.step_cache.get(key)
  if value is None:
    value = ctx.step_cache[key] = fn(physics)
  return value


def _pelvis_offset(physics, ctx: Context) -> np.ndarray:
  return _cached(ctx, 'pelvis', pelvis_position, physics) - ctx.pelvis0


def torso_angles(physics) -> np.ndarray:
  """Torso orientation in the bicycle frame as (φ, ψ, χ), R = Ry Rx Rz."""
  # Rows of a transposed xmat are the body's axes in world coordinates.
  d = physics.raw_data
  torso = d.xmat[physics.body_id(R + 'torso')].reshape(3, 3)
  frame = _frame_rotation(physics)
  return np.array(pose_lib.relative_joints(
      tuple(map(tuple, frame.T.tolist())), tuple(map(tuple, torso.T.tolist()))))


def _torso(physics, ctx: Context) -> np.ndarray:
  return _cached(ctx, 'torso', torso_angles, physics)


def torso_rates(physics) -> np.ndarray:
  """Torso angular velocity relative to the frame, in frame axes (y, x, z)."""
  d = physics.raw_data
  rot = _frame_rotation(physics)
  w = (d.cvel[physics.body_id(R + 'torso')][:3]
       - d.cvel[physics.body_id(P + 'frame')][:3])
  local = rot.T @ w
  return np.array([local[1], local[0], local[2]])


def _torso_rates(physics, ctx: Context) -> np.ndarray:
  return _cached(ctx, 'torso_rates', torso_rates, physics)


def tire_height(physics, wheel: str, ctx: Optional[Context] = None) -> float:
  """Height of a tire's lowest point above the terrain below it, m (made
  once per control step with `ctx`; the outcomes read the same cache)."""
  if ctx is None:
    return physics.tire_height(wheel)
  return _cached(ctx, 'tire_height/' + wheel,
                 lambda p: p.tire_height(wheel), physics)


def com_over_rear_contact(physics) -> np.ndarray:
  """The centre of mass (cycle and rider) relative to the rear tire's
  lowest point, and its velocity, along the heading's forward and left axes:
  (ahead, left, forward speed, left speed), m and m/s."""
  forward, left = physics.heading_axes()
  offset = physics.centre_of_mass() - physics.tire_bottom('rear_wheel')
  velocity = physics.centre_of_mass_velocity()
  return np.array([offset @ forward, offset @ left, velocity @ forward,
                   velocity @ left])


def _com(physics, ctx: Context, k: int) -> float:
  return float(_cached(ctx, 'com', com_over_rear_contact, physics)[k])


def _desired(ctx: Context, name: str) -> float:
  return ctx.desired.get(name, 0.0)


_STATES = [
    State('time', 't', 'time since the start of the episode', 's',
          lambda p, c: c.time, scale=1.0),
    State('handlebar', 'θ', 'handlebar angle (> 0 turns left)', 'rad',
          lambda p, c: p.steer_angle(), needs='steer', scale=0.2),
    State('roll', 'α', 'roll angle of the bike (> 0 leaning right)', 'rad',
          lambda p, c: p.roll(), scale=0.1),
    State('roll_rate', 'α̇', 'roll speed', 'rad/s',
          lambda p, c: p.roll_rate(), scale=0.5),
    State('pitch', 'β', 'pitch angle of the bike (> 0 nose up)', 'rad',
          lambda p, c: p.pitch(), scale=0.2),
    State('pitch_rate', 'β̇', 'pitch speed', 'rad/s',
          lambda p, c: p.pitch_rate(), scale=1.0),
    State('yaw', 'γ', 'yaw angle of the bike (> 0 turned left)', 'rad',
          lambda p, c: p.yaw(), scale=1.0),
    State('yaw_rate', 'γ̇', 'yaw speed', 'rad/s',
          lambda p, c: p.yaw_rate(), scale=1.0),
    State('rear_wheel_speed', 'v_r', 'rear wheel linear speed', 'm/s',
          lambda p, c: p.rear_wheel_speed(), scale=4.0),
    State('front_wheel_speed', 'v_f', 'front wheel linear speed', 'm/s',
          lambda p, c: p.front_wheel_speed(), needs='front_wheel', scale=4.0),
    State('rear_tire_height', 'h_r', 'rear tire height above the ground',
          'm', lambda p, c: tire_height(p, 'rear_wheel', c), scale=0.1),
    State('front_tire_height', 'h_f', 'front tire height above the ground',
          'm', lambda p, c: tire_height(p, 'front_wheel', c),
          needs='front_wheel', scale=0.1),
    State('pelvis_forward', 'x (paper: z)', 'pelvis position, forward',
          'm', lambda p, c: _pelvis_offset(p, c)[0], needs_rider=True, scale=0.1),
    State('pelvis_left', 'y (paper: x)', 'pelvis position, to the left',
          'm', lambda p, c: _pelvis_offset(p, c)[1], needs_rider=True, scale=0.1),
    State('pelvis_up', 'z (paper: y)', 'pelvis position, up', 'm',
          lambda p, c: _pelvis_offset(p, c)[2], needs_rider=True, scale=0.1),
    State('torso_sagittal', 'φ', 'torso orientation in the sagittal plane '
          '(> 0 bent forward)', 'rad',
          lambda p, c: _torso(p, c)[0] - c.torso0[0], needs_rider=True, scale=0.3),
    State('torso_coronal', 'ψ', 'torso orientation in the coronal plane '
          '(> 0 leaning right)', 'rad',
          lambda p, c: _torso(p, c)[1] - c.torso0[1], needs_rider=True, scale=0.3),
    State('torso_transverse', 'χ', 'torso orientation in the transverse '
          'plane (> 0 twisted left)', 'rad',
          lambda p, c: _torso(p, c)[2] - c.torso0[2], needs_rider=True, scale=0.3),
    State('torso_sagittal_rate', 'φ̇', 'torso angular speed, sagittal plane',
          'rad/s', lambda p, c: _torso_rates(p, c)[0], needs_rider=True, scale=1.0),
    State('torso_coronal_rate', 'ψ̇', 'torso angular speed, coronal plane',
          'rad/s', lambda p, c: _torso_rates(p, c)[1], needs_rider=True, scale=1.0),
    State('torso_transverse_rate', 'χ̇', 'torso angular speed, transverse '
          'plane', 'rad/s', lambda p, c: _torso_rates(p, c)[2], needs_rider=True, scale=1.0),
    State('handlebar_error', 'Δθ', 'actual minus desired handlebar angle',
          'rad', lambda p, c: p.steer_angle() - _desired(c, 'handlebar'),
          needs='steer', scale=0.1),
    State('pitch_error', 'Δβ', 'actual minus desired pitch angle', 'rad',
          lambda p, c: p.pitch() - _desired(c, 'pitch'), scale=0.1),
    State('rear_wheel_speed_error', 'Δv_r', 'actual minus desired rear '
          'wheel speed', 'm/s',
          lambda p, c: p.rear_wheel_speed() - _desired(c, 'rear_wheel_speed'), scale=1.0),
    State('front_wheel_speed_error', 'Δv_f', 'actual minus desired front '
          'wheel speed', 'm/s',
          lambda p, c: p.front_wheel_speed() - _desired(c,
                                                        'front_wheel_speed'),
          needs='front_wheel', scale=1.0),
]

assert len(_STATES) == 25, 'Table 1 lists 25 states'
# Not in Table 1: where the centre of mass is over the rear tire's contact
# and how fast it moves, what a hopping robot balances on (Raibert). Added
# for the back hop (docs/stunts.md): on 20 cm tires its search learns the
# fore-aft hop balance with the first two and not without them.
_OURS = [
    State('com_ahead', 'x_c', 'centre of mass (cycle and rider) ahead of the '
          'rear tire\'s lowest point, along the heading', 'm',
          lambda p, c: _com(p, c, 0), scale=0.05),
    State('com_left', 'y_c', 'centre of mass to the left of the rear tire\'s '
          'lowest point', 'm', lambda p, c: _com(p, c, 1), scale=0.05),
    State('com_forward_speed', 'ẋ_c', 'centre-of-mass speed along the '
          'heading', 'm/s', lambda p, c: _com(p, c, 2), scale=0.5),
    State('com_left_speed', 'ẏ_c', 'centre-of-mass speed to the left', 'm/s',
          lambda p, c: _com(p, c, 3), scale=0.5),
]
STATES: Dict[str, State] = {s.name: s for s in _STATES + _OURS}


def lookup(names, where: str = 'states') -> list:
  """States by name; raises ValueError naming unknown ones and valid names."""
  unknown = [n for n in names if n not in STATES]
  if unknown:
    raise ValueError(f'unknown state(s) {unknown} in {where}; valid states: '
                     f'{sorted(STATES)}')
  return [STATES[n] for n in names]
