"""The rider's control layer: high-level commands to servo targets.

Every effect of a controller on the cycle goes through the rider's body, as
in the paper: a command (handlebar angle, driven-wheel speed, brakes, pelvis
and torso offsets) becomes a `pose.PoseTarget`, inverse kinematics turns it
into a target angle for every servo, and the torque-limited servos move the
limbs whose hands and feet are joined to the grips and pedals. The steer
hinge is passive: the arms turn the bar. The legs turn the cranks, which
drive the wheel through the chain.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Optional, Sequence

from absl import logging
from dm_control.rl import control
import mujoco
import numba
import numpy as np

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import pose as pose_lib
from bikestunts.framework.rider import model as rider_lib
from bikestunts.framework.sim import names as names_lib

P = physics_lib.P
R = 'rider/'


@dataclasses.dataclass
class Command:
  """What a controller asks of the rider for one control step.

  Attributes:
    handlebar: Handlebar angle target θ̃, rad (> 0 turns left).
    wheel_speed: Target linear speed of the driven wheel, m/s (0 holds the
      cranks still); None lets the feet ride the pedals without pushing
      (coasting, or freewheeling with the chain off).
    front_brake: Front brake torque, N m.
    rear_brake: Rear brake torque, N m.
    pelvis: Pelvis offset (x̃, ỹ, z̃) from the default riding pose in the
      bicycle frame, m (acts while standing; the seat weld holds it seated).
    torso: Torso orientation offset (φ̃, ψ̃, χ̃) from the default, rad.
    seated: Seat weld on (True) or off (False); None leaves it as it is.
  """
  handlebar: float = 0.0
  wheel_speed: Optional[float] = None
  front_brake: float = 0.0
  rear_brake: float = 0.0
  pelvis: Sequence[float] = (0.0, 0.0, 0.0)
  torso: Sequence[float] = (0.0, 0.0, 0.0)
  seated: Optional[bool] = None


@numba.njit(cache=True)
def _write_targets(ctrl, ids, q, previous, lead_now, lead_prev,
                   lead: bool) -> None:
  """ctrl[ids] = q, or with `lead` lead_now q - lead_prev previous
  (compiled: one call instead of numpy operations and a fancy-index copy,
  every control step)."""
  for k in range(q.shape[0]):
    if lead:
      ctrl[ids[k]] = lead_now[k] * q[k] - lead_prev[k] * previous[k]
    else:
      ctrl[ids[k]] = q[k]


class RiderControl:
  """Turns `Command`s into servo targets for a scene with a rider.

  Args:
    physics: A `BikePhysics` of a scene built with a rider.
    control_dt: Control period, s (the paper's 0.01 s).
    speed_gain: Proportional gain of the cadence on the driven-wheel speed
      error (3: an error of 1 m/s adds 3 m/s worth of cadence; measured
      to hold 4 m/s within ±0.15 m/s on the road bike and BMX).
    max_lead: Bound on the crank reference's lead over the crank, rad.
  """

  def __init__(self, physics: physics_lib.BikePhysics,
               control_dt: float = 0.01, speed_gain: float = 3.0,
               max_lead: float = 0.6):
    scene = physics.scene
    if scene.rider is None:
      raise ValueError('RiderControl needs a scene with a rider '
                       "(rider=adult), got rider 'none'")
    self.physics = physics
    self.control_dt = control_dt
    self.substeps = max(1, int(round(control_dt / physics.model.opt.timestep)))
    self.speed_gain, self.max_lead = speed_gain, max_lead
    self.bike_geometry = pose_lib.BikeGeometry.from_spec(scene.bike)
    self.rider_geometry = rider_lib.geometry(scene.rider)
    self.default = pose_lib.default_target(self.bike_geometry,
                                           self.rider_geometry)
    self.has_handlebar = not scene.bike.is_unicycle
    d = self.default  # as floats for apply()
    self._default = (*(float(x) for x in d.pelvis),
                     *(float(x) for x in d.torso), float(d.pelvis_pitch),
                     float(d.elbow_out), float(d.knee_out), float(d.foot_pitch))
    self._ik_constants = pose_lib.ik_constants(self.bike_geometry,
                                               self.rider_geometry)
    self._points = np.empty((2, 7, 3))  # the IK's limb points (unused here)
    model = physics.model
    names = list(scene.rider_pose.joints)  # solve's order, every call
    self._joint_names = names
    self._ctrl_ids = np.array([model.name2id(R + n, 'actuator')
                               for n in names])
    self._crank_dof = model.jnt_dofadr[model.name2id(P + 'crank', 'joint')]
    self._crank_qpos = model.jnt_qposadr[model.name2id(P + 'crank', 'joint')]
    driven = physics.driven_wheel()
    self._driven_dof = model.jnt_dofadr[model.name2id(P + driven, 'joint')]
    self._driven_radius = physics.wheel_radius(driven)
    self._ratio = physics.gear_ratio()
    self._seat_weld = model.name2id(names_lib.SEAT_WELD, 'equality')
    self._chain = model.name2id(physics_lib.P + 'chain', 'equality')
    # Position servos damp joint velocity toward zero; adding (kv / kp) times
    # the target's velocity to the target makes them track a moving target
    # (kp (q* - q) + kv (q̇* - q̇)), which pedalling needs.
    # Only the legs: their sustained motion is pedalling, while a step in the
    # handlebar target must not become a velocity kick.
    kp = model.actuator_gainprm[self._ctrl_ids, 0]
    kv = -model.actuator_biasprm[self._ctrl_ids, 2]
    legs = np.array([n.split('_')[0] in ('hip', 'knee', 'ankle')
                     for n in names])
    self._velocity_lead = np.where(legs, kv / kp, 0.0)
    # ctrl = q + lead (q - q_prev) / dt = (1 + lead / dt) q - (lead / dt) q_prev
    self._lead_now = 1.0 + self._velocity_lead / control_dt
    self._lead_prev = self._velocity_lead / control_dt
    # The raw pointers and stepping scheme for advance(), fixed once the
    # model is compiled.
    self._m, self._d = model.ptr, physics.data.ptr
    # Views of the MjData fields read or written every control step (its
    # buffers stay put; each attribute access would make a new array).
    d = self._d
    self._qpos, self._qvel, self._eq_active = d.qpos, d.qvel, d.eq_active
    self._ctrl = d.ctrl
    self._plain_step = (not physics.legacy_step or model.opt.integrator
                        == mujoco.mjtIntegrator.mjINT_RK4)
    # MuJoCo's warning counters (a live view) and their values at the last
    # check, each also as a memoryview: comparing those costs less than any
    # numpy call, every control step.
    self._warnings = physics._warnings  # pylint: disable=protected-access
    self._warnings_before = np.array(self._warnings)
    self._warnings_now_view = memoryview(self._warnings)
    self._warnings_before_view = memoryview(self._warnings_before)
    self._previous: Optional[np.ndarray] = None
    # The solve's output alternates between two buffers (the last step's
    # targets stay in `_previous`): no array is made per control step.
    self._buffers = (np.empty(len(names)), np.empty(len(names)))
    self._crank_ref: Optional[float] = None
    self._brakes: Optional[tuple] = None  # last (front, rear) written
    self._seated: Optional[bool] = None  # last seat weld state written

  def reset(self) -> None:
    """Forgets the previous targets and the warnings raised so far (call
    after moving the state by hand)."""
    self._previous = None
    self._crank_ref = None
    self._brakes = None
    self._seated = None  # last seat weld state written
    self._warnings_before[:] = self._warnings

  def driven_wheel_speed(self) -> float:
    """Linear speed of the driven wheel (spin x radius), m/s."""
    return float(self._qvel[self._driven_dof]) * self._driven_radius

  def crank_target(self, wheel_speed: Optional[float]) -> float:
    """Crank angle target that makes the legs pedal toward `wheel_speed`.

    The reference advances at the cadence that gives `wheel_speed` (plus a
    proportional correction of the speed error) and is kept within
    `max_lead` of the actual crank, so it cannot wind up.
    """
    crank = float(self._qpos[self._crank_qpos])
    if wheel_speed is None or not self._eq_active[self._chain]:  # chain off
      self._crank_ref = None  # feet rest on the pedals and follow them
      return crank
    scale = 1.0 / (self._driven_radius * self._ratio)  # m/s -> crank rad/s
    error = wheel_speed - self.driven_wheel_speed()
    omega_ref = (wheel_speed + self.speed_gain * error) * scale
    ref = crank if self._crank_ref is None else self._crank_ref
    ref += omega_ref * self.control_dt
    self._crank_ref = float(min(max(ref, crank - self.max_lead),
                                crank + self.max_lead))
    return self._crank_ref

  def apply(self, command: Command) -> None:
    """Writes servo targets, brakes and the seat weld for one control step."""
    physics = self.physics
    # The command's offsets on the default pose, as floats, solved in
    # solve's one fixed joint order (that of _joint_names).
    px, py, pz = command.pelvis
    phi, psi, chi = command.torso
    dx, dy, dz, dphi, dpsi, dchi, pitch, elbow, knee, foot = self._default
    previous = self._previous
    q = self._buffers[previous is self._buffers[0]]
    pose_lib.solve_into(
        self._ik_constants, dx + px, dy + py, dz + pz, dphi + phi,
        dpsi + psi, dchi + chi, pitch,
        command.handlebar if self.has_handlebar else 0.0,
        self.crank_target(command.wheel_speed), elbow, knee, foot, q,
        self._points)
    # Pedalling: q + lead * (q - previous) / dt.
    lead = previous is not None and self._crank_ref is not None
    _write_targets(self._ctrl, self._ctrl_ids, q, q if previous is None
                   else previous, self._lead_now, self._lead_prev, lead)
    self._previous = q
    brakes = (command.front_brake, command.rear_brake)
    if brakes != self._brakes:  # most steps leave them as they are
      if self.has_handlebar:
        physics.set_brake('front', command.front_brake)
      physics.set_brake('rear', command.rear_brake)
      self._brakes = brakes
    if command.seated is not None and command.seated != self._seated:
      self._eq_active[self._seat_weld] = command.seated
      self._seated = command.seated

  def step(self, command: Command) -> None:
    """Applies a command and advances the physics by one control period."""
    self.apply(command)
    self.advance()

  def advance(self) -> None:
    """Advances the physics by one control period (`substeps` steps).

    The same MuJoCo calls as dm_control's (legacy) `physics.step(nstep)`, made
    on the raw pointers, which saves its wrapper overhead (~15-20 µs a call):
    mj_step2 finishes the step whose mj_step1 ran at the end of the previous
    call (or in `physics.forward()`: call it after changing the state by
    hand), and the closing mj_step1 leaves positions and velocities derived
    from qpos/qvel up to date. Invalid states still raise `PhysicsError`:
    any MuJoCo warning raised since the last call (or `reset`).
    """
    physics = self.physics
    m, d = self._m, self._d
    if self._plain_step:
      physics.step(nstep=self.substeps)  # other stepping schemes: as is
      return
    mujoco.mj_step2(m, d)
    if self.substeps > 1:
      mujoco.mj_step(m, d, self.substeps - 1)
    mujoco.mj_step1(m, d)
    # dm_control's check_invalid_state, without its context manager's cost:
    # any new MuJoCo warning is an invalid state. The counters are compared
    # first (most steps change none); a count that fell (the counters were
    # reset) is only remembered, so that its next warning counts as new.
    if self._warnings_now_view != self._warnings_before_view:
      warnings, before = self._warnings, self._warnings_before
      new = warnings > before
      before[:] = warnings
      if new.any():
        self._invalid_state(new)

  def _invalid_state(self, new) -> None:
    """Raises PhysicsError for the new warnings, as dm_control does (or logs
    them inside `physics.suppress_physics_errors()`)."""
    names = ', '.join(np.compress(new, list(mujoco.mjtWarning.__members__)))
    message = f'Physics state is invalid. Warning(s) raised: {names}'
    if self.physics._warnings_cause_exception:  # pylint: disable=protected-access
      raise control.PhysicsError(message)
    logging.warning(message)

  # ---- measurements ------------------------------------------------------
  def attachment_error(self) -> float:
    """Largest hand-grip / foot-pedal distance, m."""
    named = self.physics.named.data
    worst = 0.0
    pairs = [('pedal_left', 'pedal_left'), ('pedal_right', 'pedal_right')]
    if self.has_handlebar:
      pairs += [('grip_left', 'grip_left'), ('grip_right', 'grip_right')]
    for mine, theirs in pairs:
      gap = named.site_xpos[R + mine] - named.site_xpos[P + theirs]
      worst = max(worst, float(math.sqrt(gap @ gap)))
    return worst


def start_riding(physics: physics_lib.BikePhysics, speed: float,
                 roll: float = 0.0, roll_rate: float = 0.0,
                 pitch: float = 0.0) -> None:
  """Puts cycle and rider, in the default riding pose, rolling at `speed`
  (`pitch`: tilted about a grounded wheel's axle, `set_rolling`)."""
  physics.set_rolling(speed, roll=roll, roll_rate=roll_rate, pitch=pitch)
  rider_lib.set_pose(physics, physics.scene.rider_pose,
                     steer=physics.steer_angle(), crank=physics.crank_angle())
  # set_pose leaves the rider at rest; give it the cycle's velocity.
  root = rider_lib.root_joint_id(physics)
  dof = physics.model.jnt_dofadr[root]
  physics.data.qvel[dof:dof + 3] = physics.root_qvel()[:3]
  physics.forward()
