"""Composes a terrain, a cycle and optionally a rider into one MJCF scene."""

from __future__ import annotations

import dataclasses
from typing import Any, Mapping, Optional, Union

import numpy as np
from dm_control import mjcf

from bikestunts.framework import config as config_lib
from bikestunts.framework.rider import model as rider_lib
from bikestunts.framework.rider import pose as pose_lib
from bikestunts.framework.sim import bicycle
from bikestunts.framework.sim import names
from bikestunts.framework.sim import terrain as terrain_lib

BIKE_PREFIX = names.BIKE_PREFIX
# Stiffness of the rider's equalities: solref time constant in timesteps and
# damping ratio. Two timesteps is MuJoCo's stable minimum (its refsafe
# clamps shorter ones to it): 6.7 ms at the default 1/300 s.
EQUALITY_TIMESTEPS, EQUALITY_DAMPING = 2.0, 1.0


@dataclasses.dataclass
class SimOptions:
  """MuJoCo `<option>` settings of a scene.

  Attributes:
    timestep: Physics timestep in s.
    integrator: MuJoCo integrator name.
    cone: Friction cone, 'elliptic' or 'pyramidal'.
    solver: Constraint solver.
    iterations: Maximum solver iterations.
    tolerance: Solver tolerance.
    noslip_iterations: Extra no-slip iterations on friction (0 = off).
    impratio: Ratio of frictional to normal constraint impedance.
  """
  timestep: float = 1.0 / 300.0
  integrator: str = 'implicitfast'
  cone: str = 'elliptic'
  solver: str = 'Newton'
  iterations: int = 50
  tolerance: float = 1e-8
  noslip_iterations: int = 0
  impratio: float = 1.0


@dataclasses.dataclass
class Scene:
  """A composed scene.

  Attributes:
    model: The scene's MJCF root.
    bike: The cycle's parameters.
    arena: The built terrain.
    sim: The physics options applied to `model`.
  """
  model: mjcf.RootElement
  bike: bicycle.BicycleSpec
  arena: terrain_lib.Arena
  sim: SimOptions
  rider: Optional[Any] = None       # rider.RiderSpec, if any
  rider_pose: Optional[Any] = None  # pose.Pose: the default riding pose


def _as_bike_spec(bike: Union[bicycle.BicycleSpec, Mapping[str, Any]]):
  if isinstance(bike, bicycle.BicycleSpec):
    return bike
  return bicycle.BicycleSpec.from_config(bike)


def build(bike: Union[bicycle.BicycleSpec, Mapping[str, Any]],
          terrain: Mapping[str, Any],
          rider: Optional[Mapping[str, Any]] = None,
          sim: Union[SimOptions, Mapping[str, Any], None] = None,
          decorate: bool = True) -> Scene:
  """Builds a scene.

  Args:
    bike: A `BicycleSpec` or a bike config mapping.
    terrain: A terrain config mapping (with `kind`).
    rider: A rider config ({'kind': 'adult', ...}, see rider.RiderSpec), or
      None / {'kind': 'none'} for no rider.
    sim: Physics options (a `SimOptions` or mapping), defaults if None.
    decorate: Build purely visual geometry (off for headless training).

  Returns:
    The composed `Scene`.

  Raises:
    ValueError: for invalid parameters, naming what is wrong.
  """
  spec = _as_bike_spec(bike)
  if sim is None:
    sim = SimOptions()
  elif not isinstance(sim, SimOptions):
    sim = config_lib.from_mapping(SimOptions, config_lib.to_plain(sim), 'sim')
  rider = config_lib.to_plain(rider)
  rider_spec = None
  if rider and rider.get('kind', 'none') == 'adult':
    rider_spec = rider_lib.RiderSpec.from_config(rider)
  elif rider and rider.get('kind', 'none') != 'none':
    raise ValueError(f"unknown rider kind {rider.get('kind')!r}; valid "
                     "kinds: ['none', 'adult']")
  arena = terrain_lib.build(terrain)
  root = arena.model
  for field in dataclasses.fields(SimOptions):  # each names an <option>
    value = getattr(sim, field.name)
    try:
      setattr(root.option, field.name, value)
    except ValueError as e:  # mjcf checks the type and keyword values
      raise config_lib.ConfigError(
          f'sim.{field.name}={config_lib.show(value)}: {e}') from e

  bike_model = bicycle.build(spec, decorate=decorate)
  bike_model.model = BIKE_PREFIX.rstrip('/')
  _add_follow_camera(bike_model, spec)
  attachment = root.attach(bike_model)
  attachment.pos = [0.0, 0.0, arena.start_height]
  if arena.start_pitch:
    import math
    half = -arena.start_pitch / 2  # nose-up pitch is a negative y rotation
    attachment.quat = [math.cos(half), 0.0, math.sin(half), 0.0]
  attachment.add('freejoint', name='root')
  rider_pose = None
  if rider_spec is not None:
    rider_pose = _attach_rider(root, bike_model, attachment, rider_spec, spec,
                               [EQUALITY_TIMESTEPS * sim.timestep,
                                EQUALITY_DAMPING])
  return Scene(model=root, bike=spec, arena=arena, sim=sim, rider=rider_spec,
               rider_pose=rider_pose)


def _attach_rider(root: mjcf.RootElement, bike_model: mjcf.RootElement,
           bike_frame, spec: rider_lib.RiderSpec, bike_spec, solref):
  """Attaches the rider to a scene in the default riding pose.

  Args:
    root: The scene's MJCF root.
    bike_model: The attached cycle's model.
    bike_frame: The cycle's attachment frame (its pos and quat are used).
    spec: The rider.
    bike_spec: The cycle's `BicycleSpec`.
    solref: The solref of the hand, foot and seat equalities.

  Returns:
    The `pose.Pose` of the default riding pose (joint targets; the model's
    qpos0 is the standing zero pose, see `set_pose`).
  """
  geo = rider_lib.geometry(spec)
  bike_geo = pose_lib.BikeGeometry.from_spec(bike_spec)
  target = pose_lib.default_target(bike_geo, geo)
  pose = pose_lib.solve(bike_geo, geo, target)
  model = rider_lib.build(spec)
  frame = root.attach(model)
  bpos = np.zeros(3) if bike_frame.pos is None else np.array(bike_frame.pos)
  bquat = (np.array([1.0, 0, 0, 0]) if bike_frame.quat is None
           else np.array(bike_frame.quat))
  frame.pos = list(bpos + rider_lib.quat_mat(bquat) @ pose.pelvis_pos)
  frame.quat = list(rider_lib.quat_mul(bquat, pose.pelvis_quat))
  frame.add('freejoint', name='root')
  for side in ('left', 'right'):
    bike_grip = bike_model.find('site', f'grip_{side}')
    if bike_grip is not None:
      root.equality.add('connect', name=names.HAND_GRIP.format(side=side),
                        site1=model.find('site', f'grip_{side}'),
                        site2=bike_grip, solref=solref)
    root.equality.add('connect', name=names.FOOT_PEDAL.format(side=side),
                      site1=model.find('site', f'pedal_{side}'),
                      site2=bike_model.find('site', f'pedal_{side}'),
                      solref=solref)
  # relpose: the pelvis's pose in the bicycle frame (body2 relative to body1);
  # a task may rewrite it in eq_data and toggle it with data.eq_active.
  root.equality.add('weld', name=names.SEAT_WELD,
                    body1=bike_model.find('body', 'frame'),
                    body2=model.find('body', 'pelvis'),
                    relpose=list(pose.pelvis_pos) + list(pose.pelvis_quat),
                    active='true' if spec.seated else 'false', solref=solref)
  return pose



FOLLOW_CAMERA = BIKE_PREFIX + 'follow'


def _add_follow_camera(bike_model: mjcf.RootElement,
                       spec: bicycle.BicycleSpec) -> None:
  """A camera that follows the cycle from behind and to its right.

  `trackcom` keeps a fixed world-frame offset from the cycle's centre of mass
  (the view does not swing when the cycle turns or wobbles). Cycles with a
  saddle above 1 m (the high wheeler) are viewed from higher and further, so
  that the rider's head stays in the picture.
  """
  lift = max(0.0, spec.seat[1] - 1.0)
  eye = np.array([-1.5 * (1 + lift), -2.6 * (1 + lift), 1.35 + lift])
  target = np.array([0.6, 0.0, 0.7 + lift])
  forward = (target - eye) / np.linalg.norm(target - eye)
  right = np.cross(forward, [0.0, 0.0, 1.0])
  right /= np.linalg.norm(right)
  up = np.cross(right, forward)
  frame = bike_model.find('body', 'frame')
  frame.add('camera', name='follow', mode='trackcom', pos=list(eye),
            xyaxes=list(right) + list(up), fovy=45)


RIDING_KEY = 'riding'


def riding_keyframe(scene: Scene) -> Optional[dict]:
  """The scene's default riding pose as keyframe values, for export.

  The model's qpos0 is the rider's standing zero pose away from the cycle;
  this is the state `rider.model.set_pose` makes of it: the cycle at its
  start pose with steer and crank at zero (the driven wheel consistent with
  the chain), the rider on it in `scene.rider_pose`, at rest.

  Returns:
    {'qpos': ..., 'ctrl': ...} (ctrl: the servo targets of the pose) for a
    `<key>`, or None for a scene without a rider.
  """
  if scene.rider_pose is None:
    return None
  physics = mjcf.Physics.from_mjcf_model(scene.model)  # a copy to pose
  rider_lib.set_pose(physics, scene.rider_pose)
  return {'qpos': physics.data.qpos.copy(), 'ctrl': physics.data.ctrl.copy()}


def to_xml(scene: Scene) -> tuple[str, dict]:
  """The scene as an MJCF string and its assets (file name -> bytes)."""
  return scene.model.to_xml_string(), scene.model.get_assets()
