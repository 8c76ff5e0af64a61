"""`BikePhysics`: a dm_control Physics with named accessors for a cycle.

Sign conventions (MuJoCo axes, x forward, y left, z up):

* roll α > 0 leans the cycle to the right; pitch β > 0 is nose up
  (a wheelie), β < 0 nose down (an endo); yaw γ > 0 turns left;
* steer / handlebar angle θ > 0 turns left;
* wheel speeds are positive rolling forward.
"""

from __future__ import annotations

import functools
import math
from typing import Optional

import mujoco
import numpy as np
from dm_control import mjcf

from bikestunts.framework.sim import names
from bikestunts.framework.sim import scene as scene_lib

P = names.BIKE_PREFIX
_TERRAIN_GROUP = np.array([1, 0, 0, 0, 0, 0], np.uint8)  # terrain: geom group 0
_NO_CONTACTS = np.zeros((0, 2), np.int32)
_NO_CONTACTS.setflags(write=False)
_DOWN = np.array([0.0, 0.0, -1.0])
free_joint_id = names.free_joint_id


# Roll and pitch from a row-major frame xmat (r[i, j] = r[3 i + j]): plain
# functions, which the task's compiled fall check also compiles.
def roll_of_xmat(r) -> float:
  """Roll (lean) angle α of a frame rotation, rad; > 0 leaning right."""
  return math.atan2(r[7], r[8])


def pitch_of_xmat(r) -> float:
  """Pitch angle β of a frame rotation, rad; > 0 nose up."""
  return math.asin(min(max(float(r[6]), -1.0), 1.0))


class BikePhysics(mjcf.Physics):
  """Physics of a scene holding one cycle (prefix ``bike/``)."""

  @classmethod
  def from_scene(cls, scene: scene_lib.Scene) -> 'BikePhysics':
    """Compiles a scene (see `scene.build`)."""
    physics = cls.from_mjcf_model(scene.model)
    physics.scene = scene
    physics.keep_initial_model()
    return physics

  # The model fields an episode changes (the brakes are hinge frictionloss,
  # the chain's offset is reset on engagement): mj_resetData leaves them as
  # the last episode set them.
  _EPISODE_FIELDS = ('dof_frictionloss', 'eq_data')

  def keep_initial_model(self) -> None:
    """Records the fields `reset` restores (as compiled, before any step)."""
    self._initial_fields = {name: np.array(getattr(self.model, name))
                            for name in self._EPISODE_FIELDS}

  def reset(self, keyframe_id=None):
    """dm_control's reset, with the brakes and the chain as compiled: an
    episode then starts as the process's first one did, whatever ran in it
    before (the front brake left on changed the next episode's first step)."""
    for name, value in getattr(self, '_initial_fields', {}).items():
      getattr(self.model, name)[:] = value
    super().reset(keyframe_id)
    self.__dict__.pop('_contact_view', None)  # made again from data.contact

  def _reload_from_data(self, data, *args, **kwargs):
    super()._reload_from_data(data, *args, **kwargs)
    for cached in ('raw_data', 'warning_counts', '_ix', '_body_ids',  # old
                   '_contact_view', '_frame_xmat', '_frame_cvel',
                   '_steer_qpos'):
      self.__dict__.pop(cached, None)

  @functools.cached_property
  def raw_data(self) -> mujoco.MjData:
    """The `mujoco.MjData` behind `data` (read in the control loop: an
    attribute, not dm_control's wrapper property, a few µs a step)."""
    return self.data.ptr

  def contact_geom_array(self) -> np.ndarray:
    """This step's contacts' (geom1, geom2), an (ncon, 2) int32 view."""
    return self.contact_geom_buffer()[:self.raw_data.ncon]

  def contact_geom_buffer(self) -> np.ndarray:
    """(geom1, geom2) of every contact row MuJoCo's arena can hold, a
    read-only int32 view whose first `ncon` rows are this step's contacts.

    Made from `data.contact` at the first contact after each reset: building
    `data.contact` costs ~1 µs, and ~6 µs in the control loop, every step.
    MuJoCo writes the contacts at the start of its arena, which stays put
    (tests/test_termination.py compares the two every step of episodes).
    The fall check reads it with `ncon` in compiled code, without slicing.
    """
    view = self.__dict__.get('_contact_view')
    if view is None:
      d = self.raw_data
      if not d.ncon:
        return _NO_CONTACTS
      geom = d.contact.geom  # (ncon, 2), a row per mjContact
      view = self._contact_view = np.lib.stride_tricks.as_strided(
          geom, shape=(d.narena // geom.strides[0], 2), strides=geom.strides,
          writeable=False)
    return view

  def contact_geoms(self) -> list:
    """This step's contacts as [geom1, geom2] pairs of Python ints."""
    return self.contact_geom_array().tolist()

  @functools.cached_property
  def warning_counts(self) -> np.ndarray:
    """A live view of MuJoCo's warning counters (by `mujoco.mjtWarning`)."""
    return self.raw_data.warning.number

  # ---- structure -----------------------------------------------------------
  @functools.cached_property
  def _ix(self) -> dict:
    """Ids and addresses of the cycle's parts, looked up once.

    dm_control's named indexing costs microseconds a call, which adds up in
    the control loop; the accessors below use these instead.
    """
    m = self.model
    ix = {'frame': m.name2id(P + 'frame', 'body'), 'qpos': {}, 'dof': {}}
    for joint in ('steer', 'rear_wheel', 'front_wheel', 'crank'):
      j = self._try_id(P + joint, 'joint')
      if j is not None:
        ix['qpos'][joint] = int(m.jnt_qposadr[j])
        ix['dof'][joint] = int(m.jnt_dofadr[j])
    ix['chain'] = self._try_id(P + 'chain', 'equality')
    ix['tire'] = {w: m.name2id(P + f'{w}_tire', 'geom')
                  for w in ('rear_wheel', 'front_wheel') if w in ix['dof']}
    ix['radius'] = {w: float(m.geom_size[g, 0]) for w, g in ix['tire'].items()}
    # Half-width of the tread along the axle (cylinder: size[1]; ellipsoid:
    # size[2]), and whether the tread is flat (cylinder) or round.
    ix['tread'] = {w: (float(m.geom_size[g, 1 if m.geom_type[g]
                                           == mujoco.mjtGeom.mjGEOM_CYLINDER
                                           else 2]),
                       m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CYLINDER)
                   for w, g in ix['tire'].items()}
    return ix

  @functools.cached_property
  def _ray_start(self) -> np.ndarray:
    return np.zeros(3)  # mj_ray's start point, reused (tire_height)

  @functools.cached_property
  def _ray_geom(self) -> np.ndarray:
    return np.zeros(1, np.int32)  # mj_ray's hit geom out-argument

  def body_id(self, name: str) -> int:
    """The id of body `name` (full name, e.g. 'rider/pelvis'), looked up
    once."""
    ids = self.__dict__.setdefault('_body_ids', {})
    if name not in ids:
      ids[name] = self.model.name2id(name, 'body')
    return ids[name]

  def has_joint(self, name: str) -> bool:
    """Whether the cycle has hinge `name` (e.g. 'steer', 'crank')."""
    return name in self._ix['dof']

  def _try_id(self, name: str, kind: str) -> Optional[int]:
    try:
      return self.model.name2id(name, kind)
    except Exception:  # dm_control raises on missing names
      return None

  def wheel_radius(self, wheel: str) -> float:
    """Rolling radius of 'rear_wheel' or 'front_wheel' in m."""
    return self._ix['radius'][wheel]

  def tire_bottom(self, wheel: str) -> np.ndarray:
    """World position of the lowest point of a tire, m.

    The tire is a cylinder (flat tread of half-width w) or an ellipsoid
    (round tread) of radius r about its axle a (the geom's z axis). The
    lowest point lies r·sqrt(1 - a_z²) below the hub in the wheel plane,
    plus w·|a_z| (flat) along the axle, or sqrt(r²(1 - a_z²) + w² a_z²)
    below the hub (round), so that a leaning tire on the ground reads 0.
    """
    return np.array(self._tire_bottom(wheel))

  def _tire_bottom(self, wheel: str) -> tuple:
    """`tire_bottom` as a tuple of floats (it runs every control step)."""
    g = self._ix['tire'][wheel]
    d = self.raw_data
    hx, hy, hz = d.geom_xpos[g].tolist()
    xmat = d.geom_xmat[g].tolist()  # row-major: the axle is column 2
    ax, ay, az = xmat[2], xmat[5], xmat[8]
    r, (w, flat) = self._ix['radius'][wheel], self._ix['tread'][wheel]
    across = math.sqrt(max(0.0, 1.0 - az * az))
    if across < 1e-9:  # axle vertical (a tire lying flat): its rim, anywhere
      return hx, hy, hz - w
    # Down in the wheel plane: -(e_z - a_z a) / |...|.
    dx, dy, dz = az * ax / across, az * ay / across, -(1.0 - az * az) / across
    if flat:
      k = w * math.copysign(1.0, az)
      return hx + r * dx - k * ax, hy + r * dy - k * ay, hz + r * dz - k * az
    # Round tread: the ellipsoid's lowest point, from its support function.
    depth = math.sqrt(r * r * across * across + w * w * az * az)
    a, b = r * r * across / depth, w * w * az / depth
    return hx + a * dx - b * ax, hy + a * dy - b * ay, hz + a * dz - b * az

  def tire_height(self, wheel: str) -> float:
    """Height of a tire's lowest point above the terrain below it, m.

    A ray from the hub's height straight down at the lowest point finds the
    terrain (geom group 0: height fields, slopes and steps included); 10 m
    if there is none. Slightly negative while the soft contact presses the
    tire into the ground.
    """
    x, y, z = self._tire_bottom(wheel)
    start = self._ray_start
    start[0], start[1] = x, y
    start[2] = self.raw_data.geom_xpos[self._ix['tire'][wheel], 2]
    dist = mujoco.mj_ray(self.model.ptr, self.raw_data, start, _DOWN,
                         _TERRAIN_GROUP, 1, -1, self._ray_geom)
    if dist < 0:
      return 10.0  # nothing below: far above the ground
    return z - (float(start[2]) - dist)

  # ---- frame orientation -----------------------------------------------------
  def frame_xmat(self) -> np.ndarray:
    """Rotation matrix (3x3) of the bicycle frame in the world."""
    return self._frame_xmat.reshape(3, 3)

  # roll, pitch and yaw read the raw row-major xmat (r[i, j] = x[3 i + j]):
  # they run every control step, and dm_control's wrapper costs µs a call.
  # The frame's rows of xmat and cvel are views made once (MjData's buffers
  # stay put); indexing MjData's fields makes a new array each time.
  @functools.cached_property
  def _frame_xmat(self) -> np.ndarray:
    return self.raw_data.xmat[self._ix['frame']]

  @functools.cached_property
  def _frame_cvel(self) -> np.ndarray:
    return self.raw_data.cvel[self._ix['frame']]

  def roll(self) -> float:
    """Roll (lean) angle α, rad; > 0 leaning right."""
    return roll_of_xmat(self._frame_xmat)

  def pitch(self) -> float:
    """Pitch angle β, rad; > 0 nose up."""
    return pitch_of_xmat(self._frame_xmat)

  def yaw(self) -> float:
    """Heading γ, rad; > 0 turned left of +x."""
    r = self._frame_xmat
    return math.atan2(r[3], r[0])

  def centre_of_mass(self) -> np.ndarray:
    """World position of the centre of mass of the cycle and the rider
    (the world body's subtree: the terrain has no mass), m."""
    return self.raw_data.subtree_com[0].copy()

  def centre_of_mass_velocity(self) -> np.ndarray:
    """World linear velocity of that centre of mass, m/s (`mj_subtreeVel`,
    which a step does not run)."""
    mujoco.mj_subtreeVel(self.model.ptr, self.raw_data)
    return self.raw_data.subtree_linvel[0].copy()

  def heading_axes(self) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal forward and left unit vectors of the frame's heading."""
    g = self.yaw()
    return (np.array([math.cos(g), math.sin(g), 0.0]),
            np.array([-math.sin(g), math.cos(g), 0.0]))

  def frame_angular_velocity(self) -> np.ndarray:
    """World angular velocity of the frame, rad/s."""
    # cvel holds (angular, linear) about the subtree COM, in world axes.
    return self._frame_cvel[:3].copy()

  def roll_rate(self) -> float:
    """α̇: angular velocity about the horizontal heading axis, rad/s."""
    # Python floats (no temporary arrays): this runs every control step.
    g = self.yaw()
    w = self._frame_cvel
    return float(w[0]) * math.cos(g) + float(w[1]) * math.sin(g)

  def pitch_rate(self) -> float:
    """β̇: nose-up angular velocity about the horizontal lateral axis."""
    _, left = self.heading_axes()
    return float(-self.frame_angular_velocity() @ left)

  def yaw_rate(self) -> float:
    """γ̇: angular velocity about world z, rad/s."""
    # A float read (no copy): the outcomes read it every control step.
    return float(self._frame_cvel[2])

  # ---- joints --------------------------------------------------------------
  def steer_angle(self) -> float:
    """Handlebar angle θ, rad; > 0 turns left (0 for a unicycle)."""
    steer = self._steer_qpos
    return 0.0 if steer is None else float(steer[0])

  @functools.cached_property
  def _steer_qpos(self) -> Optional[np.ndarray]:
    """A view of the steer hinge's qpos (None for a unicycle)."""
    if not self.has_joint('steer'):
      return None
    i = self._ix['qpos']['steer']
    return self.raw_data.qpos[i:i + 1]

  def steer_rate(self) -> float:
    """Handlebar angular velocity, rad/s."""
    if not self.has_joint('steer'):
      return 0.0
    return float(self.raw_data.qvel[self._ix['dof']['steer']])

  def wheel_spin(self, wheel: str) -> float:
    """Spin of a wheel relative to its parent body, rad/s (> 0 forward)."""
    return float(self.raw_data.qvel[self._ix['dof'][wheel]])

  def rear_wheel_speed(self) -> float:
    """v_r: rear wheel spin times its radius, m/s."""
    return self.wheel_spin('rear_wheel') * self.wheel_radius('rear_wheel')

  def front_wheel_speed(self) -> float:
    """v_f: front wheel spin times its radius, m/s."""
    return self.wheel_spin('front_wheel') * self.wheel_radius('front_wheel')

  def crank_angle(self) -> float:
    """Crank angle, rad (0: right pedal forward)."""
    return float(self.raw_data.qpos[self._ix['qpos']['crank']])

  # ---- root ----------------------------------------------------------------
  def root_joint_id(self) -> int:
    """Id of the cycle's free joint."""
    if 'root' not in self._ix:
      self._ix['root'] = free_joint_id(self.model, P, 'the cycle')
    return self._ix['root']

  def root_qpos(self) -> np.ndarray:
    """Free joint position (xyz, quaternion wxyz), a writable view."""
    adr = self.model.jnt_qposadr[self.root_joint_id()]
    return self.data.qpos[adr:adr + 7]

  def root_qvel(self) -> np.ndarray:
    """Free joint velocity (world linear, local angular), a writable view."""
    adr = self.model.jnt_dofadr[self.root_joint_id()]
    return self.data.qvel[adr:adr + 6]

  def forward_speed(self) -> float:
    """Frame velocity along its horizontal heading, m/s."""
    g = self.yaw()
    _, _, _, vx, vy, _ = self._frame_cvel.tolist()
    # cvel's linear part is at the subtree COM; fine for heading speed.
    return vx * math.cos(g) + vy * math.sin(g)

  def frame_position(self) -> np.ndarray:
    """World position of the frame origin (rear contact point at rest)."""
    return self.raw_data.xpos[self._ix['frame']].copy()

  # ---- drivetrain and brakes ----------------------------------------------
  def has_chain(self) -> bool:
    """Whether the pedals drive a wheel through a chain (or directly)."""
    return self._ix['chain'] is not None

  def chain_engaged(self) -> bool:
    """Whether the crank is coupled to the driven wheel."""
    return bool(self.raw_data.eq_active[self._ix['chain']])

  def set_chain(self, engaged: bool) -> None:
    """Engages (fixed gear) or releases (freewheel) the chain.

    On engagement the constraint's offset is reset to the current crank and
    wheel angles, so coupling acts on velocities as eq. 2 of the paper does
    and never snaps the crank back to an old angle.
    """
    eq = self.model.name2id(P + 'chain', 'equality')
    if engaged and not self.chain_engaged():
      j1 = self.model.eq_obj1id[eq]
      j2 = self.model.eq_obj2id[eq]
      q1 = self.data.qpos[self.model.jnt_qposadr[j1]]
      q2 = self.data.qpos[self.model.jnt_qposadr[j2]]
      ratio_inv = self.model.eq_data[eq, 1]
      self.model.eq_data[eq, 0] = q1 - ratio_inv * q2
    self.data.eq_active[eq] = 1 if engaged else 0
    # dm_control's step() reuses the last forward pass; refresh it so that the
    # very next step already sees the change.
    self.forward()

  def driven_wheel(self) -> str:
    """The wheel the pedals drive: 'rear_wheel' or 'front_wheel'."""
    eq = self.model.name2id(P + 'chain', 'equality')
    return self.model.id2name(self.model.eq_obj2id[eq], 'joint')[len(P):]

  def gear_ratio(self) -> float:
    """Driven-wheel turns per crank turn."""
    eq = self.model.name2id(P + 'chain', 'equality')
    return 1.0 / float(self.model.eq_data[eq, 1])

  def brake_limit(self, wheel: str) -> float:
    """Maximum brake torque of 'front' or 'rear', N m."""
    limits = self._ix.setdefault('brake_max', {})
    if wheel not in limits:
      limits[wheel] = float(
          self.named.model.numeric_data[P + f'{wheel}_brake_max'][0])
    return limits[wheel]

  def set_brake(self, wheel: str, torque: float) -> float:
    """Applies a brake torque (clipped to the brake's limit); returns it.

    A brake is Coulomb friction on the wheel hinge (MuJoCo frictionloss): it
    opposes the wheel's spin with at most `torque` and can hold a stopped
    wheel, which a torque actuator cannot do without chattering. The new
    limit enters at the next constraint build, i.e. one physics step later
    under dm_control's `step()` (2 ms at the default timestep).
    """
    torque = min(max(float(torque), 0.0), self.brake_limit(wheel))
    self.model.dof_frictionloss[self._ix['dof'][f'{wheel}_wheel']] = torque
    return torque

  # ---- initial states --------------------------------------------------------
  def set_rolling(self, speed: float, roll: float = 0.0,
                  roll_rate: float = 0.0, steer: float = 0.0,
                  pitch: float = 0.0) -> None:
    """Puts the cycle at its start pose rolling straight at `speed`.

    The wheels spin at speed / radius (rolling without slip). A `pitch`
    (rad, > 0 nose up) tilts the cycle about the axle of the wheel that
    stays down (the rear for a wheelie, the front for an endo), so that its
    tire stays on the ground; the other tire is then up. A unicycle leans
    about its hub.
    """
    root_qpos = self.root_qpos()
    adr = self.model.jnt_qposadr[self.root_joint_id()]
    qpos0 = self.model.qpos0[adr:adr + 7]
    root_qpos[:] = qpos0
    if roll:
      q = np.array(qpos0[3:7])
      r = np.array([math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0])
      out = np.empty(4)
      mujoco.mju_mulQuat(out, q, r)
      root_qpos[3:7] = out
    self.data.qvel[:] = 0.0
    # Pitch from the quaternion just written (xmat is stale until forward).
    w, x, y, z = root_qpos[3:7]
    slope = math.asin(np.clip(2 * (x * z - w * y), -1.0, 1.0))
    vel = self.root_qvel()
    vel[:3] = [speed * math.cos(slope), 0.0, speed * math.sin(slope)]
    vel[3] = roll_rate
    for wheel in ('rear_wheel', 'front_wheel'):
      if self.has_joint(wheel):
        self.named.data.qvel[P + wheel] = speed / self.wheel_radius(wheel)
    if self.has_joint('steer'):
      self.named.data.qpos[P + 'steer'] = steer
    if self.has_joint('crank'):
      self.named.data.qvel[P + 'crank'] = (
          self.named.data.qvel[P + self.driven_wheel()] / self.gear_ratio())
    self.forward()
    if pitch:
      self._tilt(pitch)

  def _tilt(self, pitch: float) -> None:
    """Rotates the cycle by `pitch` about the world's lateral axis through
    the axle of the wheel that stays down (a unicycle's only wheel: its
    frame and rider lean about the hub)."""
    # About the axle: the tire stays on the ground as it turns about it.
    down = ('rear_wheel' if pitch > 0 or not self.has_joint('front_wheel')
            else 'front_wheel')
    tire = self._ix['tire'][down]
    pivot = self.raw_data.geom_xpos[tire].copy()
    root = self.root_qpos()
    turn = np.array([math.cos(-pitch / 2), 0.0, math.sin(-pitch / 2), 0.0])
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, turn)
    root[:3] = pivot + rot.reshape(3, 3) @ (root[:3] - pivot)
    out = np.empty(4)
    mujoco.mju_mulQuat(out, turn, np.array(root[3:7]))
    root[3:7] = out
    self.forward()
