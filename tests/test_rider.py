"""The adult rider: model, IK and attachment to the cycle."""

import dataclasses
import math

import mujoco
import numpy as np
import pytest
from dm_control import mjcf

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import pose as pose_lib
from bikestunts.framework.rider import model as rider_lib
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.framework import config as config_lib

def _terrain():
  return config_lib.load_config('terrain', 'flat')


def _scene(bike, rider=None, **kwargs):
  cfg = config_lib.load_config('rider', 'adult')
  cfg.update(rider or {})
  return scene_lib.build(config_lib.load_config('bike', bike), _terrain(), cfg,
                         **kwargs)


def _standalone(spec):
  root = config_lib.new_model('stand')
  frame = root.attach(rider_lib.build(spec))
  frame.add('freejoint')
  return mjcf.Physics.from_mjcf_model(root)


@pytest.mark.parametrize('bike', ['road', 'bmx', 'high_wheeler', 'unicycle'])
def test_compiles_with_servos_and_equalities(bike):
  scene = _scene(bike)
  physics = physics_lib.BikePhysics.from_scene(scene)
  names = [physics.model.id2name(i, 'actuator')
           for i in range(physics.model.nu)]
  assert sorted(n for n in names if n.startswith('rider/')) == sorted(
      'rider/' + j for j in rider_lib.JOINTS)
  hands = ([] if scene.bike.is_unicycle
           else ['left_hand_grip', 'right_hand_grip'])
  equalities = hands + ['left_foot_pedal', 'right_foot_pedal',
                        'rider_seat_weld']
  for eq in equalities:
    assert physics.named.data.eq_active[eq]
  assert scene.rider_pose.reachable
  assert scene.rider_pose.out_of_range() == []
  # In the default pose every rider equality (weld relpose included) holds.
  rider_lib.set_pose(physics, scene.rider_pose)
  m, d = physics.model, physics.data
  ids = [m.name2id(n, 'equality') for n in equalities]
  rows = [i for i in range(d.nefc)
          if d.efc_type[i] == mujoco.mjtConstraint.mjCNSTR_EQUALITY
          and d.efc_id[i] in ids]
  assert len(rows) == 3 * (len(equalities) - 1) + 6  # connects + the weld
  assert np.abs(d.efc_pos[rows]).max() < 1e-9


def test_servo_force_ranges_follow_table4_and_overrides():
  scene = _scene('road', {'torque_limits': {'knee': 300.0}})
  physics = physics_lib.BikePhysics.from_scene(scene)
  frc = physics.named.model.actuator_forcerange
  assert frc['rider/knee_left'][1] == pytest.approx(300.0)
  assert frc['rider/hip_left_flex'][1] == pytest.approx(500.0)
  assert frc['rider/wrist_right_dev'][1] == pytest.approx(50.0)
  assert frc['rider/pelvis_sagittal'][1] == pytest.approx(2000.0)
  assert frc['rider/scapula_left_elevation'][1] == pytest.approx(200.0)


def test_rider_never_collides_with_the_cycle():
  physics = physics_lib.BikePhysics.from_scene(_scene('road'))
  m = physics.model
  rider = [g for g in range(m.ngeom)
           if m.id2name(m.geom_bodyid[g], 'body').startswith('rider/')]
  others = [g for g in range(m.ngeom) if g not in rider]
  ground = [g for g in others if m.geom_bodyid[g] == 0]
  bike = [g for g in others if g not in ground]

  def can(a, b):
    return bool(m.geom_contype[a] & m.geom_conaffinity[b]
                or m.geom_contype[b] & m.geom_conaffinity[a])
  assert rider and bike and ground
  assert not any(can(a, b) for a in rider for b in bike + rider)
  assert all(can(a, b) for a in rider for b in ground)


@pytest.mark.parametrize('height,mass', [(1.75, 70.0), (1.6, 55.0),
                                         (1.9, 90.0)])
def test_mass_and_height(height, mass):
  spec = rider_lib.RiderSpec(height=height, mass=mass)
  physics = _standalone(spec)
  body_mass = physics.model.body_mass
  assert body_mass.sum() == pytest.approx(mass, rel=1e-12)  # exact fractions
  physics.forward()
  m, d = physics.model, physics.data
  top, bottom = -np.inf, np.inf
  for g in range(m.ngeom):
    r = d.geom_xmat[g].reshape(3, 3)
    size = m.geom_size[g]
    if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE:
      ext = abs(r[2, 2]) * size[1] + size[0]
    else:  # ellipsoid
      ext = math.sqrt(sum((r[2, i] * size[i])**2 for i in range(3)))
    top = max(top, d.geom_xpos[g][2] + ext)
    bottom = min(bottom, d.geom_xpos[g][2] - ext)
  assert top - bottom == pytest.approx(height, rel=0.02)


def _fk_errors(physics, pose, steer, crank):
  rider_lib.set_pose(physics, pose, steer=steer, crank=crank)
  site = physics.named.data.site_xpos
  attached = ('pedal',) if physics.scene.bike.is_unicycle else ('grip',
                                                                'pedal')
  errs = [np.linalg.norm(site[f'rider/{a}_{s}'] - site[f'bike/{a}_{s}'])
          for a in attached for s in ('left', 'right')]
  return max(errs)


@pytest.mark.parametrize('bike', ['road', 'bmx', 'high_wheeler', 'unicycle'])
def test_ik_reaches_random_targets(bike):
  scene = _scene(bike)
  physics = physics_lib.BikePhysics.from_scene(scene)
  bike_geo = pose_lib.BikeGeometry.from_spec(scene.bike)
  geo = rider_lib.geometry(scene.rider)
  base = pose_lib.default_target(bike_geo, geo)
  rng = np.random.default_rng(0)
  tested = 0
  worst = dict(hand_foot=0.0, pelvis=0.0, torso=0.0)
  for _ in range(60):
    target = dataclasses.replace(
        base, pelvis=base.pelvis + rng.uniform(-0.03, 0.03, 3),
        torso=base.torso + rng.uniform(-0.15, 0.15, 3),
        steer=rng.uniform(-0.3, 0.3), crank=rng.uniform(0, 2 * math.pi),
        elbow_out=rng.uniform(0.2, 1.0), knee_out=rng.uniform(-0.1, 0.3))
    pose = pose_lib.solve(bike_geo, geo, target)
    if not pose.reachable:
      continue
    tested += 1
    worst['hand_foot'] = max(worst['hand_foot'], _fk_errors(
        physics, pose, target.steer, target.crank))
    frame_pos = physics.named.data.xpos['bike/frame']
    frame_mat = physics.named.data.xmat['bike/frame'].reshape(3, 3)
    pelvis = frame_mat.T @ (physics.named.data.xpos['rider/pelvis']
                            - frame_pos)
    worst['pelvis'] = max(worst['pelvis'],
                          np.linalg.norm(pelvis - target.pelvis))
    torso = frame_mat.T @ physics.named.data.xmat['rider/torso'].reshape(3, 3)
    phi, psi, chi = target.torso
    want = (pose_lib._ry(phi) @ pose_lib._rot([1, 0, 0], psi)
            @ pose_lib._rot([0, 0, 1], chi))
    angle = math.acos(np.clip((np.trace(want.T @ torso) - 1) / 2, -1, 1))
    worst['torso'] = max(worst['torso'], angle)
  assert tested >= 45, tested
  assert worst['hand_foot'] < 0.005, worst
  assert worst['pelvis'] < 0.01, worst
  assert worst['torso'] < math.radians(1), worst


@pytest.mark.parametrize('bike,rider', [
    ('road', 'adult'), ('bmx', 'adult'), ('high_wheeler', 'adult'),
    ('unicycle', 'adult'), ('unicycle', 'clown')])
def test_default_pose_keeps_every_joint_in_range(bike, rider):
  """Over a whole stroke and handlebar angles of ±0.3 rad, the default pose
  asks no servo for an angle outside its joint's range (the BMX's low saddle
  used to fold the knee past 140°, the high wheeler's low bars to twist the
  shoulders past 90°), and the high wheeler's rider sits upright."""
  scene = _scene(bike, config_lib.load_config('rider', rider))
  bike_geo = pose_lib.BikeGeometry.from_spec(scene.bike)
  geo = rider_lib.geometry(scene.rider)
  base = pose_lib.default_target(bike_geo, geo)
  out = set()
  for steer in (-0.3, 0.0, 0.3):
    for crank in np.linspace(0, 2 * math.pi, 24, endpoint=False):
      pose = pose_lib.solve(bike_geo, geo, dataclasses.replace(
          base, steer=steer, crank=crank))
      assert pose.reachable
      out.update(pose.out_of_range())
  assert not out, out
  if bike == 'high_wheeler':
    assert base.torso[0] < math.radians(20), base.torso


def test_export_cli_with_rider(tmp_path):
  import os
  import subprocess
  import sys
  exe = os.path.join(os.path.dirname(sys.executable), 'bikestunts-export')
  out = subprocess.run([exe, 'bike=road', 'terrain=flat', 'rider=adult',
                        'out=x.xml'], cwd=tmp_path, capture_output=True,
                       text=True, timeout=120)
  assert out.returncode == 0, out.stderr
  model = mujoco.MjModel.from_xml_path(str(tmp_path / 'x.xml'))
  assert model.nu == physics_lib.BikePhysics.from_scene(
      _scene('road')).model.nu
  names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_EQUALITY, i)
           for i in range(model.neq)]
  assert {'rider_seat_weld', 'left_hand_grip', 'right_foot_pedal'} <= set(
      names)


@pytest.mark.parametrize('bike,seated', [('road', True), ('road', False),
                                         ('bmx', False)])
def test_holds_pose_on_a_stand(bike, seated):
  """Bike frame welded to the world: the servos hold the default pose."""
  scene = _scene(bike, {'seated': seated})
  frame = scene.model.find('body', 'bike/frame')
  scene.model.equality.add('weld', name='stand', body1=frame)
  physics = physics_lib.BikePhysics.from_scene(scene)
  rider_lib.set_pose(physics, scene.rider_pose)
  site = physics.named.data.site_xpos
  worst = 0.0
  for _ in range(1250):  # 2.5 s
    physics.step()
    for a in ('grip', 'pedal'):
      for s in ('left', 'right'):
        worst = max(worst, np.linalg.norm(site[f'rider/{a}_{s}']
                                          - site[f'bike/{a}_{s}']))
  assert np.all(np.isfinite(physics.data.qpos))
  assert worst < 0.005, worst
  drift = max(abs(physics.named.data.qpos['rider/' + j].item() - v)
              for j, v in scene.rider_pose.joints.items())
  assert drift < math.radians(5), math.degrees(drift)


@pytest.mark.parametrize('bike', ['road', 'high_wheeler', 'unicycle'])
def test_compiled_ik_gives_the_interpreters_floats(bike):
  """numba must not change the arithmetic (no fastmath, no fused
  multiply-adds): the compiled solve equals its own Python source, run by
  the interpreter, bit for bit; and joint_targets is solve's joint vector."""
  scene = _scene(bike)
  bike_geo = pose_lib.BikeGeometry.from_spec(scene.bike)
  geo = rider_lib.geometry(scene.rider)
  base = pose_lib.default_target(bike_geo, geo)
  constants = pose_lib.ik_constants(bike_geo, geo)
  rng = np.random.default_rng(1)
  for _ in range(50):
    args = (*(base.pelvis + rng.uniform(-0.05, 0.05, 3)),
            *(base.torso + rng.uniform(-0.3, 0.3, 3)), 0.2,
            rng.uniform(-0.5, 0.5), rng.uniform(-7, 7), 0.6, 0.1, 0.15)
    args = tuple(float(a) for a in args)
    out = [np.empty(29), np.empty(29)]
    points = [np.empty((2, 7, 3)), np.empty((2, 7, 3))]
    ok = [pose_lib.solve_into(constants, *args, out[0], points[0]),
          pose_lib.solve_into.py_func(constants, *args, out[1], points[1])]
    assert ok[0] == ok[1]
    np.testing.assert_array_equal(out[0], out[1])
    np.testing.assert_array_equal(points[0], points[1])
    target = pose_lib.PoseTarget(np.array(args[:3]), np.array(args[3:6]),
                                 *args[6:])
    pose = pose_lib.solve(bike_geo, geo, target)
    np.testing.assert_array_equal(
        pose_lib.joint_targets(bike_geo, geo, target),
        np.array(list(pose.joints.values())))
    assert list(pose.joints) == list(scene.rider_pose.joints)
