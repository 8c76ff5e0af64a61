"""Short scripted rider motions that show momentum transfer to the cycle.

Everything here acts through `rider_control.Command`s only: the rider's
servos move the body, and the hand, foot and seat constraints carry the
reaction to the cycle. Nothing pushes the cycle or sets its state after the
start (`rider_control.start_riding`).

* `front_wheel_lift`: on a bicycle, a backward torso lean (with an optional
  pedalling burst) pitches the bicycle up and lifts the front wheel, as in
  the paper's curb lift.
* `twist_yaw`: on a unicycle, twisting the upper body yaws the unicycle the
  opposite way (angular momentum about the vertical is conserved).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Optional, Union

import numpy as np

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import control as rc
from bikestunts.framework.rider import controllers
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.framework import config as config_lib

P = physics_lib.P
PhysicsOrBike = Union[physics_lib.BikePhysics, str]
_BALANCE = controllers.LeanSteer()


def make_physics(bike: str = 'bmx', terrain: str = 'flat',
                 rider: str = 'adult') -> physics_lib.BikePhysics:
  """Compiles a headless scene from config names."""
  scene = scene_lib.build(config_lib.load_config('bike', bike),
                          config_lib.load_config('terrain', terrain),
                          rider=config_lib.load_config('rider', rider),
                          decorate=False)
  return physics_lib.BikePhysics.from_scene(scene)


def _start(physics_or_bike, speed):
  """(physics, RiderControl), the rider riding at `speed` from a reset."""
  physics = _physics(physics_or_bike)
  physics.reset()
  control = rc.RiderControl(physics)
  rc.start_riding(physics, speed)
  return physics, control


def _physics(physics_or_bike: PhysicsOrBike) -> physics_lib.BikePhysics:
  if isinstance(physics_or_bike, str):
    return make_physics(physics_or_bike)
  return physics_or_bike


def balance_handlebar(physics: physics_lib.BikePhysics) -> float:
  """The project's balance law (`controllers.LeanSteer`), rad."""
  return float(_BALANCE(physics.roll(), physics.roll_rate()))


@dataclasses.dataclass
class LiftResult:
  """Outcome of `front_wheel_lift`.

  Attributes:
    max_lift: Largest front-tire height above the ground, m.
    time_of_max: When it occurred, s from the start.
    max_abs_roll: Largest |roll| over the run, rad.
    max_pitch: Largest nose-up pitch, rad.
    max_attachment_error: Largest hand-grip / foot-pedal gap, m.
    times: Time after every control step, s.
    lift: Front-tire height after every control step, m.
    pitch: Pitch after every control step, rad.
    roll: Roll after every control step, rad.
  """
  max_lift: float
  time_of_max: float
  max_abs_roll: float
  max_pitch: float
  max_attachment_error: float
  times: np.ndarray
  lift: np.ndarray
  pitch: np.ndarray
  roll: np.ndarray


def front_wheel_lift(physics_or_bike: PhysicsOrBike = 'bmx',
                     speed: float = 3.0, settle: float = 1.0,
                     lean: float = -0.4, lean_time: float = 0.15,
                     burst_speed: Optional[float] = 4.0,
                     after: float = 0.85, seated: bool = True,
                     rider_motion: bool = True) -> LiftResult:
  """Lifts the front wheel by throwing the upper body back.

  The cycle starts rolling at `speed` with the rider in the default pose
  and the balance controller (`balance_handlebar`) steering throughout.
  After `settle` s of steady riding, the torso target steps to forward bend
  φ̃ = `lean` (< 0: leaning back) for `lean_time` s while the pedalling
  target jumps to `burst_speed`; then the pose and speed targets return to
  the default. The upper body's backward swing, stopped by the arms on the
  grips and the pelvis on the saddle, and the extra chain torque pitch the
  bicycle nose up.

  Args:
    physics_or_bike: A `BikePhysics` with a rider, or a bike config name
      (built on flat terrain with the adult rider).
    speed: Initial and cruising driven-wheel speed, m/s.
    settle: Steady riding before the motion, s.
    lean: Torso forward-bend offset φ̃ during the motion, rad.
    lean_time: Duration of the motion, s.
    burst_speed: Driven-wheel speed target during the motion (None: keep
      `speed`).
    after: Riding after the motion, s.
    seated: Seat weld during the whole run.
    rider_motion: False for the control run (no lean, no burst: only the
      balance controller at constant speed, same duration).

  Returns:
    A `LiftResult`.
  """
  physics, control = _start(physics_or_bike, speed)
  dt = control.control_dt
  n_settle = int(round(settle / dt))
  n_motion = int(round(lean_time / dt))
  n_total = n_settle + n_motion + int(round(after / dt))
  burst = speed if burst_speed is None else burst_speed
  times, lift, pitch, roll = (np.empty(n_total) for _ in range(4))
  worst_gap = 0.0
  for i in range(n_total):
    cmd = rc.Command(handlebar=balance_handlebar(physics), wheel_speed=speed,
                     seated=seated)
    if rider_motion and n_settle <= i < n_settle + n_motion:
      cmd.torso = (lean, 0.0, 0.0)
      cmd.wheel_speed = burst
    control.step(cmd)
    times[i] = (i + 1) * dt
    lift[i] = physics.tire_height('front_wheel')
    pitch[i], roll[i] = physics.pitch(), physics.roll()
    worst_gap = max(worst_gap, control.attachment_error())
  k = int(np.argmax(lift))
  return LiftResult(max_lift=float(lift[k]), time_of_max=float(times[k]),
                    max_abs_roll=float(np.abs(roll).max()),
                    max_pitch=float(pitch.max()),
                    max_attachment_error=worst_gap, times=times, lift=lift,
                    pitch=pitch, roll=roll)


@dataclasses.dataclass
class TwistResult:
  """Outcome of `twist_yaw`.

  Attributes:
    twist: Commanded torso twist χ̃, rad (> 0 turns the torso left).
    yaw_change: Cycle yaw change over the window, rad (> 0 left).
    mean_yaw_rate: `yaw_change` / window, rad/s.
    torso_yaw_change: World yaw change of the rider's torso, rad.
    max_abs_roll: Largest |roll| over the run, rad.
    max_abs_pitch: Largest |pitch| over the run, rad.
  """
  twist: float
  yaw_change: float
  mean_yaw_rate: float
  torso_yaw_change: float
  max_abs_roll: float
  max_abs_pitch: float


def _body_yaw(physics, body: str) -> float:
  r = physics.named.data.xmat[body].reshape(3, 3)
  return math.atan2(r[1, 0], r[0, 0])


def twist_yaw(physics_or_bike: PhysicsOrBike = 'unicycle', twist: float = 0.3,
              speed: float = 2.0, settle: float = 0.2, ramp: float = 0.1,
              window: float = 0.1, pitch_gain: float = 4.0,
              pitch_rate_gain: float = 0.5) -> TwistResult:
  """Twists the rider's upper body on a rolling unicycle; measures its yaw.

  The unicycle starts rolling at `speed`. A fore-aft balance term on the
  wheel speed (speed up when the unicycle pitches forward) keeps it from
  falling over the short run; nothing controls roll. After `settle` s the
  torso twist target χ̃ ramps from 0 to `twist` over `ramp` s and holds.
  The yaw change of the unicycle frame is measured from the start of the
  ramp over `window` s (by default the ramp itself: once the torso stops
  turning relative to the cycle, the counter-rotation stops too, and
  pedalling and lean-induced turning take over). Pedalling alone yaws the
  unicycle back and forth, so compare against a run with `twist` = 0.

  Args:
    physics_or_bike: A `BikePhysics` with a rider, or a bike config name.
    twist: Torso twist offset χ̃, rad (> 0 turns the torso left).
    speed: Initial and target wheel speed, m/s.
    settle: Riding before the twist, s.
    ramp: Duration of the twist ramp, s.
    window: Measurement window from the start of the ramp, s.
    pitch_gain: Wheel speed added per rad of forward pitch, m/s.
    pitch_rate_gain: Wheel speed added per rad/s of forward pitch rate.

  Returns:
    A `TwistResult`.
  """
  physics, control = _start(physics_or_bike, speed)
  dt = control.control_dt
  n_settle = int(round(settle / dt))
  n_total = n_settle + int(round(window / dt))
  torso = 'rider/' + _torso_body(physics)
  yaw0 = torso0 = 0.0
  max_roll = max_pitch = 0.0
  for i in range(n_total):
    if i == n_settle:
      yaw0, torso0 = physics.yaw(), _body_yaw(physics, torso)
    t = (i - n_settle + 1) * dt
    chi = 0.0 if i < n_settle else twist * min(1.0, t / ramp)
    wheel = speed - pitch_gain * physics.pitch() - (
        pitch_rate_gain * physics.pitch_rate())
    control.step(rc.Command(wheel_speed=wheel, torso=(0.0, 0.0, chi)))
    max_roll = max(max_roll, abs(physics.roll()))
    max_pitch = max(max_pitch, abs(physics.pitch()))
  change = _wrap(physics.yaw() - yaw0)
  return TwistResult(twist=twist, yaw_change=change,
                     mean_yaw_rate=change / window,
                     torso_yaw_change=_wrap(_body_yaw(physics, torso) - torso0),
                     max_abs_roll=max_roll, max_abs_pitch=max_pitch)


def _wrap(a: float) -> float:
  return (a + math.pi) % (2 * math.pi) - math.pi


def _torso_body(physics) -> str:
  """Name (without prefix) of the rider body the pelvis_transverse turns."""
  model = physics.model
  j = model.name2id('rider/pelvis_transverse', 'joint')
  return model.id2name(model.jnt_bodyid[j], 'body')[len('rider/'):]
