"""The rider controls the bicycle through its body: stand checks and rides."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from bikestunts.framework.rider import controllers
from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.apps import play
from bikestunts.framework.rider import model as rider_lib
from bikestunts.framework.rider import control as rider_control
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.framework import config as config_lib


def _physics(bike, stand=False, **scene_kwargs):
  scene = scene_lib.build(config_lib.load_config('bike', bike),
                          config_lib.load_config('terrain', 'flat'),
                          rider=config_lib.load_config('rider', 'adult'),
                          decorate=False, **scene_kwargs)
  if stand:
    # A workshop stand: the frame welded (stiffly) to the world, the ground
    # lowered so that the wheels hang free.
    scene.model.equality.add('weld', name='stand',
                             body1=scene.model.find('body', 'bike/frame'),
                             solref=[0.002, 1])
    scene.model.find('geom', 'ground').pos = [0, 0, -0.5]
  return physics_lib.BikePhysics.from_scene(scene)


def _on_stand(bike):
  physics = _physics(bike, stand=True)
  rider_lib.set_pose(physics, physics.scene.rider_pose)
  return physics, rider_control.RiderControl(physics)


@pytest.mark.parametrize('bike', ['road', 'bmx'])
def test_stand_holds_default_pose_10_s(bike):
  physics, control = _on_stand(bike)
  pelvis0 = physics.named.data.xpos['rider/pelvis'].copy()
  crank0 = physics.crank_angle()
  errors = []
  for _ in range(1000):
    control.step(rider_control.Command(wheel_speed=0.0))
    errors.append(control.attachment_error())
  assert max(errors) < 0.005
  assert abs(physics.crank_angle() - crank0) < 0.01
  assert np.linalg.norm(physics.named.data.xpos['rider/pelvis']
                        - pelvis0) < 0.005
  assert abs(physics.steer_angle()) < 0.02


@pytest.mark.parametrize('bike', ['road', 'bmx'])
def test_stand_handlebar_step_through_the_arms(bike):
  physics, control = _on_stand(bike)
  for _ in range(50):
    control.step(rider_control.Command(wheel_speed=0.0))
  angles = []
  for _ in range(60):  # 0.6 s
    control.step(rider_control.Command(handlebar=0.3, wheel_speed=0.0))
    angles.append(physics.steer_angle())
  angles = np.array(angles)
  assert abs(angles[29] - 0.3) < 0.02, angles[29]   # within 0.3 s
  assert np.all(np.abs(angles[29:] - 0.3) < 0.02)   # and stays there
  assert control.attachment_error() < 0.005


@pytest.mark.parametrize('bike', ['road', 'bmx'])
def test_stand_legs_reach_commanded_wheel_speed(bike):
  physics, control = _on_stand(bike)
  speeds = []
  for _ in range(300):
    control.step(rider_control.Command(wheel_speed=4.0))
    speeds.append(physics.rear_wheel_speed())
  speeds = np.array(speeds)
  # Reached within 2 s, then held: with no load on a stand the speed pulses
  # with the pedal strokes, so the hold is checked on the 1-s mean.
  assert np.flatnonzero(np.abs(speeds - 4.0) < 0.2)[0] < 200
  assert abs(speeds[200:].mean() - 4.0) < 0.2
  # With the chain released the legs cannot drive the wheel.
  physics.set_chain(False)
  spin = physics.rear_wheel_speed()
  for _ in range(100):
    control.step(rider_control.Command(wheel_speed=8.0))
  assert abs(physics.rear_wheel_speed() - spin) < 0.1


@pytest.mark.parametrize('bike', ['road', 'bmx'])
def test_balance_pd_rides_30_s_at_4_mps(bike):
  physics = _physics(bike)
  result = play.ride(physics, controllers.BalancePD(speed=4.0),
                     duration=30.0, speed=4.0, kick_roll_rate=0.5)
  assert not result.fell
  assert result.upright_s == pytest.approx(30.0)
  assert 3.5 < result.min_speed and result.max_speed < 4.5
  assert abs(result.mean_speed - 4.0) < 0.1
  assert result.max_attach_err_m < 0.01


def test_without_balance_control_it_falls():
  physics = _physics('road')
  result = play.ride(physics, controllers.Coast(), duration=30.0, speed=4.0,
                     kick_roll_rate=0.5)
  assert result.fell
  assert result.upright_s < 10.0


def test_play_cli_prints_json_and_writes_video(tmp_path):
  video, still = tmp_path / 'ride.mp4', tmp_path / 'last.png'
  out = subprocess.run(
      [os.path.join(os.path.dirname(sys.executable), 'bikestunts-play'),
       'controller=balance_pd', 'bike=road', 'duration=0.5',
       f'video={video}', f'still={still}', 'video_width=160',
       'video_height=120', 'video_fps=10'],
      capture_output=True, text=True, check=True, cwd=tmp_path)
  summary = json.loads(out.stdout.strip().splitlines()[-1])
  for key in ('upright_s', 'mean_speed', 'max_attach_err_m'):
    assert key in summary
  assert summary['upright_s'] == pytest.approx(0.5)
  assert summary['video_frames'] == 5
  assert video.stat().st_size > 1000
  import imageio.v2 as imageio  # pylint: disable=import-outside-toplevel
  image = imageio.imread(still)
  assert image.shape[:2] == (120, 160)
  assert image.std() > 10  # a picture, not a blank frame
  assert summary['still'] == str(still)


def test_play_without_rider_fails_clearly(tmp_path):
  out = subprocess.run(
      [os.path.join(os.path.dirname(sys.executable), 'bikestunts-play'),
       'rider=none', 'duration=0.1'],
      capture_output=True, text=True, cwd=tmp_path)
  assert out.returncode != 0
  assert 'rider=adult' in out.stderr


def test_play_runs_a_trained_policy_file(tmp_path):
  """bikestunts-play accepts the policy files bikestunts-train writes."""
  from bikestunts.policies import LinearPolicy
  from omegaconf import OmegaConf
  from hydra import compose, initialize_config_module
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=['task.horizon=50'])
  (tmp_path / 'run.yaml').write_text(OmegaConf.to_yaml(cfg, resolve=True))
  # Steers toward the fall: normalized steer rate from roll and roll rate.
  policy = LinearPolicy(4, 1, weight=np.array([[-1.0, 0.0, -2.0, -0.5]]),
                        bias=np.zeros(1))
  policy.save(tmp_path / 'best.policy')
  out = subprocess.run(
      [os.path.join(os.path.dirname(sys.executable), 'bikestunts-play'),
       f'policy={tmp_path / "best.policy"}', 'seed=2'],
      capture_output=True, text=True, check=True, cwd=tmp_path)
  summary = json.loads(out.stdout.strip().splitlines()[-1])
  assert summary['upright_s'] == pytest.approx(0.5)
  assert summary['max_attach_err_m'] < 0.01


def test_one_balance_law_steers_into_the_lean():
  """BalancePD, the scripted motions and the bench's hand policy share
  LeanSteer: right lean (roll > 0) steers right (handlebar < 0), bounded."""
  from bikestunts.framework.bench import rollout as bench_rollout  # pylint: disable=import-outside-toplevel
  from bikestunts.framework.rider import scripted  # pylint: disable=import-outside-toplevel
  law = controllers.LeanSteer()
  assert law(0.1, 0.0) == pytest.approx(-0.3)
  assert law(0.0, -0.5) == pytest.approx(0.4)
  assert law(1.0, 1.0) == -0.5 and law(-1.0, -1.0) == 0.5
  physics = _physics('road')
  rider_control.start_riding(physics, 4.0, roll=0.05, roll_rate=0.2)
  expected = -(3.0 * physics.roll() + 0.8 * physics.roll_rate())
  assert expected < 0
  assert controllers.BalancePD()(physics).handlebar == pytest.approx(expected)
  assert scripted.balance_handlebar(physics) == pytest.approx(expected)
  # The bench policy's steer rate is zero on the law's target, and steers
  # toward it otherwise.
  gains = bench_rollout.GAINS
  assert bench_rollout.pd_action(gains, expected, physics.roll(),
                                 physics.roll_rate()) == 0.0
  assert bench_rollout.pd_action(gains, expected + 0.01, physics.roll(),
                                 physics.roll_rate()) < 0
