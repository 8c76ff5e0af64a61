"""Table 1: every state against a hand computation on a posed physics state.

Each test poses the cycle (and the rider on it) by writing qpos / qvel
directly, runs `physics.forward()`, lets the task measure (`after_step`, the
path of every control step) and compares value and sign with what the pose
means: angles and rates built from known rotations, heights and offsets from
the bike and terrain configs. Nothing is simulated.
"""

import math
import pathlib
import re

import mujoco
import numpy as np
import pytest

from bikestunts.framework import config as config_lib
from bikestunts.framework.rider import model as rider_lib
from bikestunts.framework.rider import scripted
from bikestunts.tasks import base
from bikestunts.tasks import states as states_lib

# Table 1 in our names (docs/mdp.md): name -> unit.
TABLE_1 = {
    'time': 's', 'handlebar': 'rad', 'roll': 'rad', 'roll_rate': 'rad/s',
    'pitch': 'rad', 'pitch_rate': 'rad/s', 'yaw': 'rad', 'yaw_rate': 'rad/s',
    'rear_wheel_speed': 'm/s', 'front_wheel_speed': 'm/s',
    'rear_tire_height': 'm', 'front_tire_height': 'm',
    'pelvis_forward': 'm', 'pelvis_left': 'm', 'pelvis_up': 'm',
    'torso_sagittal': 'rad', 'torso_coronal': 'rad', 'torso_transverse': 'rad',
    'torso_sagittal_rate': 'rad/s', 'torso_coronal_rate': 'rad/s',
    'torso_transverse_rate': 'rad/s',
    'handlebar_error': 'rad', 'pitch_error': 'rad',
    'rear_wheel_speed_error': 'm/s', 'front_wheel_speed_error': 'm/s',
}
# Ours, beyond Table 1 (the centre of mass over the rear contact).
OURS = {'com_ahead': 'm', 'com_left': 'm', 'com_forward_speed': 'm/s',
        'com_left_speed': 'm/s'}
# Constant user commands of the test task (the error states' desired values).
DESIRED = {'handlebar': 0.1, 'pitch': -0.2, 'rear_wheel_speed': 3.0,
           'front_wheel_speed': 5.0}
ERRORS = {f'{c}_error': c for c in DESIRED}
ROAD = config_lib.load_config('bike', 'road')
WHEELBASE = ROAD['wheelbase']
R_REAR, R_FRONT = ROAD['rear_wheel']['radius'], ROAD['front_wheel']['radius']
X, Y, Z = np.eye(3)
DOCS = pathlib.Path(__file__).parents[1] / 'docs' / 'mdp.md'


# ---- posing helpers ---------------------------------------------------------
def _quat(axis, angle):
  return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])


def _mul(a, b):
  out = np.empty(4)
  mujoco.mju_mulQuat(out, a, b)
  return out


def _rot(axis, angle):
  out = np.empty(9)
  mujoco.mju_quat2Mat(out, _quat(axis, angle))
  return out.reshape(3, 3)


def _frame_quat(roll, pitch, yaw):
  """Heading yaw, then nose-up pitch (about -y), then lean right (about +x)."""
  return _mul(_mul(_quat(Z, yaw), _quat(Y, -pitch)), _quat(X, roll))


def _frame_rot(roll, pitch, yaw):
  return _rot(Z, yaw) @ _rot(Y, -pitch) @ _rot(X, roll)


def _pose(physics, roll=0.0, pitch=0.0, yaw=0.0, pos=(0.0, 0.0, 0.0),
          steer=0.0):
  """The cycle's frame at `pos` with these angles, the rider in the default
  riding pose on it, everything at rest."""
  root = physics.root_qpos()
  root[:3] = pos
  root[3:] = _frame_quat(roll, pitch, yaw)
  physics.data.qvel[:] = 0.0
  physics.forward()
  rider_lib.set_pose(physics, physics.scene.rider_pose, steer=steer,
                     crank=physics.crank_angle())


def _read(task, physics):
  """The task's measurement of the current physics state."""
  physics.forward()
  task.after_step(physics)
  assert not task.diverged
  return dict(task._values)


def _task(physics, states=tuple(TABLE_1)):
  spec = base.TaskSpec(
      name='every_state', states=list(states), actions=['steer_rate'],
      reward=[{'term': 'upright'}],
      initial=base.Initial(speed=0.0, speed_noise=0.0, roll_noise=0.0,
                           roll_rate_noise=0.0),
      commands={k: base.Schedule(value=v) for k, v in DESIRED.items()},
      termination=base.Termination(ground_contact=False))
  task = base.BikeTask(spec, random=0)
  task.check(physics)
  return task


def _episode(bike='road', terrain='flat'):
  physics = scripted.make_physics(bike, terrain)
  return _task(physics), physics


@pytest.fixture(scope='module')
def road_scene():
  return _episode()


@pytest.fixture
def road(road_scene):
  """A fresh episode of the road bike at rest on flat ground."""
  task, physics = road_scene
  task.initialize_episode(physics)
  return task, physics


def _hub(physics, wheel):
  return physics.named.data.xpos['bike/' + wheel].copy()


# ---- the table --------------------------------------------------------------
def test_table_1_has_every_state_with_its_unit():
  assert {n: s.unit for n, s in states_lib.STATES.items()} == {**TABLE_1,
                                                                **OURS}


def test_docs_table_matches_the_states():
  rows = re.findall(r'^\| `(\w+)` \| (.+?) \| (.+?) \| (\S+) \| (\S+) \|$',
                    DOCS.read_text(), re.M)
  documented = {name: (unit, float(scale))
                for name, _, _, unit, scale in rows
                if name in TABLE_1 or name in OURS}
  assert documented == {n: (s.unit, s.scale)
                        for n, s in states_lib.STATES.items()}


def test_policies_see_each_state_over_its_scale(road):
  task, physics = road
  _pose(physics, roll=0.1, pitch=0.05, yaw=0.3, pos=(0, 0, 0.2), steer=0.2)
  values = _read(task, physics)
  obs = task.observation_vector()
  assert obs == pytest.approx([values[n] / states_lib.STATES[n].scale
                               for n in TABLE_1], abs=1e-12)
  assert np.count_nonzero(obs) >= 10
  assert {k: v[0] for k, v in task.get_observation(physics).items()} == (
      dict(zip(TABLE_1, obs)))


@pytest.mark.parametrize('name', list(TABLE_1))
def test_start_pose_at_rest_reads_zero(road, name):
  """What the policy first sees: zero, except the errors (0 - desired)."""
  task, _ = road
  expected = -DESIRED[ERRORS[name]] if name in ERRORS else 0.0
  assert task._values[name] == pytest.approx(expected, abs=1e-9)


def test_time_counts_control_steps_from_the_episode_start(road):
  task, physics = road
  assert task._values['time'] == 0.0
  for k in range(1, 4):
    assert _read(task, physics)['time'] == pytest.approx(0.01 * k)
  task.initialize_episode(physics)
  assert task._values['time'] == 0.0


# ---- orientation ------------------------------------------------------------
@pytest.mark.parametrize('roll,pitch,yaw', [
    (0.3, 0.0, 0.0), (-0.3, 0.0, 0.0), (0.0, 0.2, 0.0), (0.0, -0.2, 0.0),
    (0.0, 0.0, 0.5), (0.0, 0.0, -2.5), (0.2, -0.15, 1.0), (-0.4, 0.3, -1.2),
])
def test_roll_pitch_yaw(road, roll, pitch, yaw):
  task, physics = road
  _pose(physics, roll, pitch, yaw, pos=(0, 0, 1.0))
  # The pose is what we meant: the rear-to-front hub vector is the frame's.
  rot = _frame_rot(roll, pitch, yaw)
  np.testing.assert_allclose(
      _hub(physics, 'front_wheel') - _hub(physics, 'rear_wheel'),
      rot @ [WHEELBASE, 0, R_FRONT - R_REAR], atol=1e-9)
  values = _read(task, physics)
  assert values['roll'] == pytest.approx(roll, abs=1e-9)
  assert values['pitch'] == pytest.approx(pitch, abs=1e-9)
  assert values['yaw'] == pytest.approx(yaw, abs=1e-9)
  assert values['pitch_error'] == pytest.approx(pitch - DESIRED['pitch'],
                                                abs=1e-9)


@pytest.mark.parametrize('state,angle', [('pitch', 0.2), ('pitch', -0.2),
                                         ('roll', 0.3), ('roll', -0.3),
                                         ('yaw', 0.5), ('yaw', -0.5)])
def test_signs_mean_what_table_1_says(road, state, angle):
  """> 0: nose up (front hub higher), leaning right (the rider to the
  right, -y), turned left (front hub at +y)."""
  task, physics = road
  _pose(physics, pos=(0, 0, 1.0), **{state: angle})
  value = _read(task, physics)[state]
  assert np.sign(value) == np.sign(angle)
  ahead = _hub(physics, 'front_wheel') - _hub(physics, 'rear_wheel')
  pelvis = physics.named.data.xpos['rider/pelvis']
  meaning = {'pitch': ahead[2] - (R_FRONT - R_REAR), 'roll': -pelvis[1],
             'yaw': ahead[1]}[state]
  assert np.sign(meaning) == np.sign(angle)


@pytest.mark.parametrize('roll,yaw', [(0.0, 0.0), (0.3, 0.0), (0.0, 1.0),
                                      (-0.25, -2.0)])
@pytest.mark.parametrize('rates', [(0.5, 0.0, 0.0), (0.0, 0.7, 0.0),
                                   (0.0, 0.0, -0.9), (-0.4, 0.6, 1.1)])
def test_angular_rates(road, roll, yaw, rates):
  """(roll_rate, pitch_rate, yaw_rate) = the time derivatives of (roll,
  pitch, yaw): set as the frame's angular velocity, and by finite
  differences."""
  task, physics = road
  _pose(physics, roll, 0.0, yaw, pos=(0, 0, 1.0))
  droll, dpitch, dyaw = rates
  heading, left = _rot(Z, yaw) @ X, _rot(Z, yaw) @ Y
  # d/dt of Rz(yaw) Ry(-pitch) Rx(roll) at pitch 0.
  omega = Z * dyaw - left * dpitch + heading * droll
  physics.root_qvel()[3:] = _frame_rot(roll, 0.0, yaw).T @ omega  # body axes
  values = _read(task, physics)
  for name, rate in zip(('roll_rate', 'pitch_rate', 'yaw_rate'), rates):
    assert values[name] == pytest.approx(rate, abs=1e-9), name
  h = 1e-6
  qpos = physics.data.qpos.copy()
  mujoco.mj_integratePos(physics.model.ptr, physics.data.qpos,
                         physics.data.qvel, h)
  later = _read(task, physics)
  physics.data.qpos[:] = qpos
  for name in ('roll', 'pitch', 'yaw'):
    assert (later[name] - values[name]) / h == pytest.approx(
        values[name + '_rate'], abs=1e-5), name


# ---- joints -----------------------------------------------------------------
@pytest.mark.parametrize('steer', [0.25, -0.4])
def test_handlebar_and_its_error(road, steer):
  task, physics = road
  _pose(physics, steer=steer)
  values = _read(task, physics)
  assert values['handlebar'] == pytest.approx(steer, abs=1e-12)
  assert values['handlebar_error'] == pytest.approx(
      steer - DESIRED['handlebar'], abs=1e-12)
  # > 0 turns left: the fork's forward axis points to +y.
  fork_forward = physics.named.data.xmat['bike/fork'].reshape(3, 3)[:, 0]
  assert np.sign(fork_forward[1]) == np.sign(steer)


@pytest.mark.parametrize('speed,yaw', [(2.0, 0.0), (6.5, 0.8), (-1.0, 0.0)])
def test_wheel_speeds_when_rolling_without_slip(road, speed, yaw):
  """Rolling at `speed` along the heading: both wheels read it (> 0
  forward), the tire bottoms are at rest, the errors are speed - desired."""
  task, physics = road
  _pose(physics, yaw=yaw)
  physics.root_qvel()[:3] = _rot(Z, yaw) @ X * speed
  physics.named.data.qvel['bike/rear_wheel'] = speed / R_REAR
  physics.named.data.qvel['bike/front_wheel'] = speed / R_FRONT
  values = _read(task, physics)
  for wheel, radius in (('rear_wheel', R_REAR), ('front_wheel', R_FRONT)):
    assert values[wheel + '_speed'] == pytest.approx(speed, abs=1e-9)
    assert values[wheel + '_speed_error'] == pytest.approx(
        speed - DESIRED[wheel + '_speed'], abs=1e-9)
    vel = np.zeros(6)  # (angular, linear) at the hub, world axes
    mujoco.mj_objectVelocity(physics.model.ptr, physics.data.ptr,
                             mujoco.mjtObj.mjOBJ_BODY,
                             physics.model.name2id('bike/' + wheel, 'body'),
                             vel, 0)
    bottom = vel[3:] + np.cross(vel[:3], -radius * Z)
    np.testing.assert_allclose(bottom, 0.0, atol=1e-9)


def test_wheel_speeds_are_each_wheels_spin_times_its_radius(road):
  task, physics = road
  physics.named.data.qvel['bike/rear_wheel'] = 10.0
  physics.named.data.qvel['bike/front_wheel'] = -4.0
  values = _read(task, physics)
  assert values['rear_wheel_speed'] == pytest.approx(10.0 * R_REAR)
  assert values['front_wheel_speed'] == pytest.approx(-4.0 * R_FRONT)


# ---- tire heights -----------------------------------------------------------
@pytest.mark.parametrize('height', [0.05, 0.19, 0.6])
def test_lifted_cycle_reads_its_height(road, height):
  task, physics = road
  _pose(physics, pos=(0.0, 0.0, height))
  values = _read(task, physics)
  assert values['rear_tire_height'] == pytest.approx(height, abs=1e-9)
  assert values['front_tire_height'] == pytest.approx(height, abs=1e-9)


@pytest.mark.parametrize('pitch', [0.05, 0.19, -0.1])
def test_pitching_about_the_rear_hub_lifts_only_the_front_tire(road, pitch):
  """A wheelie: the rear tire stays on the ground, the front tire is up by
  w sin β + (r_f - r_r)(cos β - 1) (down for β < 0: into the ground)."""
  task, physics = road
  rear_hub = np.array([0.0, 0.0, R_REAR])
  _pose(physics, pitch=pitch,
        pos=rear_hub - _frame_rot(0, pitch, 0) @ rear_hub)
  values = _read(task, physics)
  lift = (WHEELBASE * math.sin(pitch)
          + (R_FRONT - R_REAR) * (math.cos(pitch) - 1))
  assert values['rear_tire_height'] == pytest.approx(0.0, abs=1e-9)
  assert values['front_tire_height'] == pytest.approx(lift, abs=1e-9)
  assert values['pitch'] == pytest.approx(pitch, abs=1e-9)


@pytest.mark.parametrize('roll', [0.3, -0.3])
def test_leaning_tire_on_the_ground_reads_zero(road, roll):
  task, physics = road
  _pose(physics, roll=roll)
  # Raise the cycle until its lowest tire point is on the ground.
  m, d = physics.model, physics.data
  lowest = []
  for wheel in ('rear_wheel', 'front_wheel'):
    g = m.name2id(f'bike/{wheel}_tire', 'geom')
    axle_z = d.geom_xmat[g].reshape(3, 3)[2, 2]  # cylinder axis, z part
    radius, half_width = m.geom_size[g][:2]
    lowest.append(d.geom_xpos[g][2] - radius * math.sqrt(1 - axle_z**2)
                  - half_width * abs(axle_z))
  _pose(physics, roll=roll, pos=(0.0, 0.0, -min(lowest)))
  values = _read(task, physics)
  assert values['rear_tire_height'] == pytest.approx(0.0, abs=1e-9)
  assert values['front_tire_height'] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize('roll', [0.0, 0.3, -0.5])
def test_round_tread_on_the_ground_reads_zero(roll):
  """The whipple bike's ellipsoid tires: the lowest point of the ellipsoid
  (r in the wheel plane, w along the axle) rests on the ground at 0."""
  from bikestunts.framework import config as config_lib  # pylint: disable=import-outside-toplevel
  from bikestunts.framework.sim import physics as physics_lib  # pylint: disable=import-outside-toplevel
  from bikestunts.framework.sim import scene as scene_lib  # pylint: disable=import-outside-toplevel
  physics = physics_lib.BikePhysics.from_scene(scene_lib.build(
      config_lib.load_config('bike', 'whipple'),
      config_lib.load_config('terrain', 'flat'), decorate=False))
  physics.set_rolling(0.0, roll=roll)
  m, d = physics.model, physics.data
  for wheel in ('rear_wheel', 'front_wheel'):
    g = m.name2id(f'bike/{wheel}_tire', 'geom')
    a_z = d.geom_xmat[g].reshape(3, 3)[2, 2]
    r, w = m.geom_size[g][0], m.geom_size[g][2]
    lowest = d.geom_xpos[g][2] - math.sqrt(r * r * (1 - a_z**2)
                                           + w * w * a_z**2)
    assert physics.tire_height(wheel) == pytest.approx(lowest, abs=1e-9)


@pytest.fixture(scope='module')
def slope():
  return _episode('bmx', 'slope')


@pytest.mark.parametrize('along,height', [(0.0, 0.0), (0.0, 0.19),
                                          (3.0, 0.0), (-2.0, 0.1)])
def test_tire_heights_on_a_slope(slope, along, height):
  """On the 2.5° downhill, aligned with the ground `along` m from the start
  and lifted `height` m: both tires read `height` (a vertical ray from the
  hub adds r (1/cos a - 1) = 0.25 mm)."""
  task, physics = slope
  angle = math.radians(config_lib.load_config('terrain', 'slope')['angle'])
  task.initialize_episode(physics)
  _pose(physics, pitch=-angle, pos=(along * math.cos(angle), 0.0,
                                    -along * math.sin(angle) + height))
  values = _read(task, physics)
  assert values['pitch'] == pytest.approx(-angle, abs=1e-9)
  for wheel in ('rear', 'front'):
    assert values[f'{wheel}_tire_height'] == pytest.approx(height, abs=1e-3)


@pytest.fixture(scope='module')
def stairs():
  return _episode('road', 'stairs')


@pytest.mark.parametrize('rear_x,rear_step,front_step,lift', [
    (4.5, 0, 1, 0.0),   # rear on the run-up, front over the first step
    (5.2, 1, 2, 0.0),   # rear on the first step, front over the second
    (5.2, 1, 2, 0.1),   # the same, lifted 0.1 m
    (1.0, 0, 0, 0.19),  # both on the run-up, lifted
    (9.0, 5, 5, 0.05),  # both on the level after the last drop
])
def test_tire_heights_on_stairs(stairs, rear_x, rear_step, front_step, lift):
  """A level cycle, its rear tire `lift` above tread `rear_step` (0: the
  run-up; the front hub is a wheelbase ahead): each tire reads its height
  above the tread below its hub."""
  task, physics = stairs
  drop = config_lib.load_config('terrain', 'stairs')['height']
  task.initialize_episode(physics)
  _pose(physics, pos=(rear_x, 0.0, lift - drop * rear_step))
  values = _read(task, physics)
  assert values['rear_tire_height'] == pytest.approx(lift, abs=1e-9)
  assert values['front_tire_height'] == pytest.approx(
      lift + drop * (front_step - rear_step), abs=1e-9)


# ---- rider ------------------------------------------------------------------
BIKE_POSES = [(0.0, 0.0, 0.0), (0.25, 0.15, 0.8), (-0.3, -0.2, -2.0)]
PELVIS = ('pelvis_forward', 'pelvis_left', 'pelvis_up')
TORSO = ('torso_sagittal', 'torso_coronal', 'torso_transverse')
TORSO_RATES = tuple(n + '_rate' for n in TORSO)


@pytest.mark.parametrize('angles', BIKE_POSES)
def test_default_pose_reads_zero_however_the_cycle_is_posed(road, angles):
  """Pelvis and torso are in the frame's coordinates, from the start pose."""
  task, physics = road
  _pose(physics, *angles, pos=(3.0, -1.0, 0.5), steer=0.3)
  values = _read(task, physics)
  for name in PELVIS + TORSO + TORSO_RATES:
    assert values[name] == pytest.approx(0.0, abs=1e-9), name


@pytest.mark.parametrize('angles', BIKE_POSES)
@pytest.mark.parametrize('offset', [(0.05, 0, 0), (0, 0.05, 0), (0, 0, 0.05),
                                    (-0.03, 0.02, -0.04)])
def test_pelvis_displacement_reads_as_that_displacement(road, angles, offset):
  """Moving the rider by `offset` in frame axes (forward, left, up)."""
  task, physics = road
  _pose(physics, *angles)
  rider = rider_lib.root_joint_id(physics)
  adr = physics.model.jnt_qposadr[rider]
  physics.data.qpos[adr:adr + 3] += _frame_rot(*angles) @ offset
  values = _read(task, physics)
  assert [values[n] for n in PELVIS] == pytest.approx(offset, abs=1e-9)
  for name in TORSO:  # a translation turns nothing
    assert values[name] == pytest.approx(0.0, abs=1e-9)


def test_each_control_step_measures_the_rider_afresh(road):
  """The pelvis and torso measurements are shared by their states within a
  control step (Context.step_cache) and made again at the next one."""
  task, physics = road
  _pose(physics)
  rider = rider_lib.root_joint_id(physics)
  adr = physics.model.jnt_qposadr[rider]
  for k in range(1, 4):
    physics.data.qpos[adr] += 0.01
    values = _read(task, physics)
    assert values['pelvis_forward'] == pytest.approx(0.01 * k, abs=1e-9)
    assert set(task.context.step_cache) >= {'pelvis', 'torso'}


def _torso_axes_in_frame(physics):
  frame = physics.named.data.xmat['bike/frame'].reshape(3, 3)
  return frame.T @ physics.named.data.xmat['rider/torso'].reshape(3, 3)


def _head_in_frame(physics):
  frame = physics.named.data.xmat['bike/frame'].reshape(3, 3)
  return frame.T @ (physics.named.data.xpos['rider/head']
                    - physics.named.data.xpos['bike/frame'])


@pytest.mark.parametrize('angles', BIKE_POSES[:2])
@pytest.mark.parametrize('axis', range(3))
@pytest.mark.parametrize('angle', [0.2, -0.15])
def test_torso_turned_by_a_known_angle(road, angles, axis, angle):
  """Turning the pelvis-torso hinge (sagittal about y, coronal about x,
  transverse about z) by `angle` reads as that angle on its state only, in
  the direction Table 1 names: bent forward, leaning right, twisted left."""
  task, physics = road
  _pose(physics, *angles)
  head0 = _head_in_frame(physics)
  joint = 'rider/pelvis_' + ('sagittal', 'coronal', 'transverse')[axis]
  physics.named.data.qpos[joint] += angle
  values = _read(task, physics)
  expected = np.zeros(3)
  expected[axis] = angle
  assert [values[n] for n in TORSO] == pytest.approx(expected, abs=1e-9)
  for name in PELVIS:  # the pelvis did not move
    assert values[name] == pytest.approx(0.0, abs=1e-9)
  head = _head_in_frame(physics)
  direction = {0: head[0] - head0[0],   # forward
               1: head0[1] - head[1],   # to the right
               2: _torso_axes_in_frame(physics)[1, 0]}[axis]  # x turns to +y
  assert np.sign(direction) == np.sign(angle)


def test_torso_rates_are_relative_to_the_frame(road):
  """Cycle and rider turning together as one body: the torso is still."""
  task, physics = road
  _pose(physics, 0.1, 0.05, 0.4, pos=(0, 0, 1.0))
  omega = np.array([0.6, -0.3, 0.9])  # world
  physics.root_qvel()[3:] = _frame_rot(0.1, 0.05, 0.4).T @ omega
  rider = rider_lib.root_joint_id(physics)
  dof = physics.model.jnt_dofadr[rider]
  rider_axes = physics.named.data.xmat['rider/'].reshape(3, 3)
  physics.data.qvel[dof + 3:dof + 6] = rider_axes.T @ omega  # body axes
  values = _read(task, physics)
  assert abs(values['roll_rate']) > 0.1 and abs(values['yaw_rate']) > 0.1
  for name in TORSO_RATES:
    assert values[name] == pytest.approx(0.0, abs=1e-9), name


@pytest.mark.parametrize('axis', range(3))
@pytest.mark.parametrize('rate', [0.8, -1.5])
def test_torso_rates_from_hinge_velocities(road, axis, rate):
  """The torso's angular velocity relative to the frame, in frame axes
  (y, x, z). The torso starts bent forward by φ, so a coronal or transverse
  turn, about the torso's own x or z, shows on both x and z of the frame:
  Ry(φ) x̂ and Ry(φ) ẑ."""
  task, physics = road
  _pose(physics)
  z_axis = _torso_axes_in_frame(physics)[:, 2]
  phi = math.atan2(z_axis[0], z_axis[2])  # the torso's absolute bend
  assert phi > 1.0  # the road bike's rider leans well forward
  joint = 'rider/pelvis_' + ('sagittal', 'coronal', 'transverse')[axis]
  physics.named.data.qvel[joint] = rate
  values = _read(task, physics)
  c, s = math.cos(phi), math.sin(phi)
  expected = {0: (rate, 0.0, 0.0), 1: (0.0, c * rate, -s * rate),
              2: (0.0, s * rate, c * rate)}[axis]
  assert [values[n] for n in TORSO_RATES] == pytest.approx(expected,
                                                           abs=1e-9)


# ---- errors -------------------------------------------------------------------
def _set_pitch(physics, value):
  _pose(physics, pitch=value, pos=(0, 0, 1.0))


def _set_steer(physics, value):
  _pose(physics, steer=value)


def _set_wheel(wheel, radius):
  def apply(physics, value):
    physics.named.data.qvel['bike/' + wheel] = value / radius
  return apply


@pytest.mark.parametrize('error,set_actual,actual', [
    ('handlebar_error', _set_steer, 0.25),
    ('handlebar_error', _set_steer, -0.3),
    ('pitch_error', _set_pitch, 0.1),
    ('pitch_error', _set_pitch, -0.35),
    ('rear_wheel_speed_error', _set_wheel('rear_wheel', R_REAR), 2.0),
    ('rear_wheel_speed_error', _set_wheel('rear_wheel', R_REAR), 4.5),
    ('front_wheel_speed_error', _set_wheel('front_wheel', R_FRONT), 6.0),
    ('front_wheel_speed_error', _set_wheel('front_wheel', R_FRONT), 1.0),
])
def test_error_states_are_actual_minus_desired(road, error, set_actual,
                                               actual):
  task, physics = road
  set_actual(physics, actual)
  values = _read(task, physics)
  command = ERRORS[error]
  assert values[command] == pytest.approx(actual, abs=1e-9)
  assert values[error] == pytest.approx(actual - DESIRED[command], abs=1e-9)


# ---- the centre of mass (ours) ----------------------------------------------
@pytest.mark.parametrize('roll,pitch,yaw', [(0.0, 0.0, 0.0), (0.0, 0.6, 0.4),
                                            (0.25, 0.0, -1.0)])
def test_centre_of_mass_over_the_rear_contact(road_scene, roll, pitch, yaw):
  """The mass-weighted mean of every body's centre, less the rear tire's
  lowest point (on the ground below the hub when upright), along
  the heading and to its left; every free body moving at one velocity
  moves the centre of mass at that velocity."""
  _, physics = road_scene
  task = _task(physics, OURS)
  task.initialize_episode(physics)
  _pose(physics, roll, pitch, yaw, pos=(0, 0, 0.0))
  m, d = physics.model.ptr, physics.data.ptr
  velocity = np.array([1.5, -0.7, 0.0])
  for j in np.flatnonzero(m.jnt_type == mujoco.mjtJoint.mjJNT_FREE):
    d.qvel[m.jnt_dofadr[j]:m.jnt_dofadr[j] + 3] = velocity
  values = _read(task, physics)
  com = (m.body_mass[:, None] * d.xipos).sum(0) / m.body_mass.sum()
  forward = np.array([math.cos(yaw), math.sin(yaw), 0.0])
  left = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
  bottom = physics.tire_bottom('rear_wheel')
  if roll == pitch == 0.0:  # on the ground below the hub (the flat tread)
    np.testing.assert_allclose(bottom[[0, 2]], _hub(physics, 'rear_wheel')[
        [0, 2]] - [0, R_REAR], atol=1e-9)
  assert values['com_ahead'] == pytest.approx((com - bottom) @ forward,
                                              abs=1e-9)
  assert values['com_left'] == pytest.approx((com - bottom) @ left,
                                             abs=1e-9)
  assert values['com_forward_speed'] == pytest.approx(velocity @ forward,
                                                      abs=1e-9)
  assert values['com_left_speed'] == pytest.approx(velocity @ left,
                                                   abs=1e-9)
  # The rider sits ahead of the rear hub, and leaning right moves it right.
  if pitch == 0.0:
    assert values['com_ahead'] > 0.2
  if roll == 0.0:
    assert values['com_left'] == pytest.approx(0.0, abs=0.01)
  else:
    assert values['com_left'] < -0.05
