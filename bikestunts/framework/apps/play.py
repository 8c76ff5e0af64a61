"""`bikestunts-play`: ride one episode, optionally on video.

    bikestunts-play controller=balance_pd bike=road
    bikestunts-play controller=balance_pd bike=bmx video=bmx.mp4 duration=10
    bikestunts-play controller=balance_pd bike=bmx still=bmx.png duration=1
    bikestunts-play policy=outputs/balance_steer/neat/seed_0/best.policy \
        video=learned.mp4

With a hand-written `controller` it rides from a rolling start; with a
trained `policy` it runs one episode of the policy's task (from the run.yaml
beside it) through the same loop the search used. The last line printed is
a JSON summary with at least `upright_s`, `mean_speed` and
`max_attach_err_m`.
"""

from __future__ import annotations

import dataclasses
import json
import os
import sys
from typing import Callable, Optional

import hydra
import numpy as np
from omegaconf import DictConfig

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.sim import render
from bikestunts.framework.rider import control as rider_control
from bikestunts.framework.sim import scene as scene_lib


@dataclasses.dataclass
class RideResult:
  """Summary of one ride.

  Attributes:
    upright_s: Time ridden before falling (the whole duration if it did not).
    fell: Whether the lean passed the fall limit.
    mean_speed: Mean forward speed, m/s.
    min_speed: Lowest forward speed after the first second, m/s.
    max_speed: Highest forward speed after the first second, m/s.
    max_attach_err_m: Largest hand-grip / foot-pedal gap, m.
    max_abs_roll: Largest |roll|, rad.
    video_frames: Frames written (0 without video).
  """
  upright_s: float
  fell: bool
  mean_speed: float
  min_speed: float
  max_speed: float
  max_attach_err_m: float
  max_abs_roll: float
  video_frames: int = 0


def ride(physics: physics_lib.BikePhysics,
         controller: Callable[[physics_lib.BikePhysics],
                              rider_control.Command],
         duration: float, speed: float, kick_roll_rate: float = 0.0,
         control_dt: float = 0.01, fall_roll: float = 0.8,
         recorder: Optional[render.VideoRecorder] = None) -> RideResult:
  """Rides from a rolling start until `duration` or a fall.

  Args:
    physics: A scene with a cycle and a rider.
    controller: Called every control step; returns the rider's command.
    duration: Simulated seconds.
    speed: Initial forward speed, m/s.
    kick_roll_rate: Initial roll rate, rad/s.
    control_dt: Control period, s.
    fall_roll: |roll| beyond which the ride has failed, rad.
    recorder: If given, frames are captured along the ride.
  """
  rider_control.start_riding(physics, speed, roll_rate=kick_roll_rate)
  control = rider_control.RiderControl(physics, control_dt=control_dt)
  speeds, attach, rolls = [], [], []
  fell = False
  steps = int(round(duration / control_dt))
  for k in range(steps):
    control.step(controller(physics))
    speeds.append(physics.forward_speed())
    attach.append(control.attachment_error())
    rolls.append(abs(physics.roll()))
    if recorder is not None:
      recorder.maybe_capture(physics)
    if rolls[-1] > fall_roll or not np.isfinite(physics.data.qpos).all():
      fell = True
      break
  return _summary(round((len(speeds) - fell) * control_dt, 6), fell, speeds,
                  attach, rolls, control_dt, recorder)


def _summary(upright_s, fell, speeds, attach, rolls, control_dt,
             recorder) -> RideResult:
  """A `RideResult` from per-control-step measurements."""
  settled = speeds[int(1.0 / control_dt):] or speeds
  return RideResult(
      upright_s=upright_s, fell=fell, mean_speed=float(np.mean(speeds)),
      min_speed=float(np.min(settled)), max_speed=float(np.max(settled)),
      max_attach_err_m=float(np.max(attach)),
      max_abs_roll=float(np.max(rolls)),
      video_frames=0 if recorder is None else recorder.frames)


class _Recording:
  """Wraps a policy to measure and film the episode the task runs."""

  def __init__(self, policy, task, physics, recorder):
    self.policy, self.task, self.physics = policy, task, physics
    self.recorder = recorder
    self.speeds, self.attach, self.rolls = [], [], []

  def reset(self):
    if hasattr(self.policy, 'reset'):
      self.policy.reset()

  def act(self, t, obs):
    if self.task.steps:  # measure the state the last action produced
      self.speeds.append(self.physics.forward_speed())
      self.attach.append(self.task.control.attachment_error())
      self.rolls.append(abs(self.physics.roll()))
      if self.recorder is not None:
        self.recorder.maybe_capture(self.physics)
    return self.policy.act(t, obs)


def run_policy(cfg: DictConfig) -> RideResult:
  """One episode of a trained policy on its task (run.yaml beside it)."""
  from omegaconf import OmegaConf  # pylint: disable=import-outside-toplevel
  from bikestunts import policies  # pylint: disable=import-outside-toplevel
  from bikestunts.tasks import rollout  # pylint: disable=import-outside-toplevel
  path = os.path.abspath(os.path.expanduser(cfg.policy_file))
  run_yaml = os.path.join(os.path.dirname(path), 'run.yaml')
  if not os.path.exists(run_yaml):
    raise ValueError(f'no run.yaml beside {path}: play a policy written by '
                     'bikestunts-train')
  run_cfg = OmegaConf.to_container(OmegaConf.load(run_yaml), resolve=True)
  task, physics = rollout.build(run_cfg, decorate=bool(cfg.video or cfg.still))
  recorder = None
  if cfg.video:
    recorder = render.VideoRecorder(
        os.path.abspath(os.path.expanduser(cfg.video)), fps=cfg.video_fps,
        width=cfg.video_width, height=cfg.video_height)
  player = _Recording(policies.load(path), task, physics, recorder)
  try:
    episode = rollout.run_episode(task, physics, player, int(cfg.seed))
  finally:
    if recorder is not None:
      recorder.close()
  _write_still(cfg, physics)
  return _summary(episode.upright_s, episode.fallen,
                  player.speeds or [physics.forward_speed()],
                  player.attach or [0.0],
                  player.rolls or [abs(physics.roll())],
                  task.spec.control_dt, recorder)


def run(cfg: DictConfig) -> RideResult:
  """Builds the scene and controller from a composed config and rides."""
  if cfg.policy_file:
    return run_policy(cfg)
  if cfg.rider.kind == 'none':
    raise ValueError('bikestunts-play needs a rider: use rider=adult')
  scene = scene_lib.build(cfg.bike, cfg.terrain, rider=cfg.rider, sim=cfg.sim,
                          decorate=bool(cfg.video or cfg.still))
  physics = physics_lib.BikePhysics.from_scene(scene)
  controller = hydra.utils.instantiate(cfg.controller)
  recorder = None
  if cfg.video:
    path = os.path.abspath(os.path.expanduser(cfg.video))
    recorder = render.VideoRecorder(path, fps=cfg.video_fps,
                                    width=cfg.video_width,
                                    height=cfg.video_height)
  try:
    result = ride(physics, controller, duration=cfg.duration,
                  speed=cfg.speed, kick_roll_rate=cfg.kick_roll_rate,
                  control_dt=cfg.control_dt, fall_roll=cfg.fall_roll,
                  recorder=recorder)
  finally:
    if recorder is not None:
      recorder.close()
  _write_still(cfg, physics)
  return result


def _write_still(cfg: DictConfig, physics: physics_lib.BikePhysics) -> None:
  """Writes the last frame to `cfg.still` (a PNG), if asked."""
  if cfg.still:
    import imageio  # pylint: disable=import-outside-toplevel
    imageio.imwrite(os.path.abspath(os.path.expanduser(cfg.still)),
                    render.frame(physics, cfg.video_width, cfg.video_height))


@hydra.main(version_base=None, config_path='pkg://bikestunts.conf', config_name='play')
def _main(cfg: DictConfig) -> None:
  result = run(cfg)
  driver = (dict(policy=os.path.abspath(os.path.expanduser(cfg.policy_file)))
            if cfg.policy_file else
            dict(bike=cfg.bike.name, terrain=cfg.terrain.name,
                 controller=cfg.controller._target_.rsplit('.', 1)[-1],
                 duration=cfg.duration))
  summary = dict(**driver, **dataclasses.asdict(result))
  for key in ('video', 'still'):
    if cfg[key]:
      summary[key] = os.path.abspath(os.path.expanduser(cfg[key]))
  print(json.dumps(summary))


def main() -> None:
  """Console entry point; `policy=<file>` (as in bikestunts-eval) is passed
  on as `policy_file`, since `policy` is also a config group's name."""
  sys.argv = [('policy_file=' + a[len('policy='):]) if a.startswith('policy=')
              else a for a in sys.argv]
  _main()  # pylint: disable=no-value-for-parameter


if __name__ == '__main__':
  main()
