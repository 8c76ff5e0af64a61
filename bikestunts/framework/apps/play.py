"""`bikestunts-play`: ride one episode, optionally on video.

    bikestunts-play controller=balance_pd bike=road
    bikestunts-play controller=balance_pd bike=bmx video=bmx.mp4 duration=10
    bikestunts-play controller=balance_pd bike=bmx still=bmx.png duration=1
    bikestunts-play policy=outputs/balance_steer/neat/seed_0/best.policy \
        video=learned.mp4

With a hand-written `controller` it rides from a rolling start, composing
conf/play.yaml with the arguments. With a trained `policy=<file>` it runs
one episode of the policy's task (from the run.yaml beside it) through the
same loop the search used: `seed`, `video`, `still` and `video_*` are the
app's options, and every other argument changes the run's config as in
bikestunts-eval (`terrain=bumpy`, `task.horizon=500`). The last line
printed is a JSON summary with at least `upright_s`, `mean_speed` and
`max_attach_err_m`.
"""

from __future__ import annotations

import dataclasses
import json
import os
import sys
from typing import Callable, Optional, Sequence, Tuple

import hydra
import numpy as np
from hydra.core.override_parser.types import Override
from omegaconf import DictConfig

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
from bikestunts.framework.apps import runs
from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.sim import render
from bikestunts.framework.rider import control as rider_control
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.tasks import rollout
from bikestunts.tasks import trajectory

APP = 'bikestunts-play'
# With policy=<file>: the app's options; the rest changes the run's config.
POLICY_OPTIONS = ('seed', 'video', 'still', 'record', 'video_fps',
                  'video_width', 'video_height')
CONTROLLER_OPTIONS = ('controller', 'duration', 'speed', 'kick_roll_rate',
                      'control_dt', 'fall_roll')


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
    outcomes: A policy's episode: the task's stunt outcomes
      (tasks/outcomes.py) and `success`.
  """
  upright_s: float
  fell: bool
  mean_speed: float
  min_speed: float
  max_speed: float
  max_attach_err_m: float
  max_abs_roll: float
  video_frames: int = 0
  outcomes: Optional[dict] = None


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


def run_policy(cfg: DictConfig, task, physics, policy) -> RideResult:
  """One episode of a trained policy on its task (`runs`: the run.yaml
  beside it); `cfg` (conf/play.yaml) gives the seed, video and still."""
  recorder = _recorder(cfg)
  player = _Recording(policy, task, physics, recorder)
  rows = trajectory.Recorder() if cfg.record else None
  try:
    episode = rollout.run_episode(task, physics, player, int(cfg.seed),
                                  recorder=rows)
  finally:
    if recorder is not None:
      recorder.close()
  _write_still(cfg, physics)
  if rows is not None:
    trajectory.save(os.path.abspath(os.path.expanduser(cfg.record)),
                    [rows.arrays()], task.action_names)
  result = _summary(episode.upright_s, episode.fallen,
                    player.speeds or [physics.forward_speed()],
                    player.attach or [0.0],
                    player.rolls or [abs(physics.roll())],
                    task.spec.control_dt, recorder)
  result.outcomes = dict(episode.outcomes, success=episode.success)
  return result


def check_outputs(cfg: DictConfig) -> None:
  """The video and still options; raises ConfigError."""
  for key in ('video', 'still', 'record'):
    if cfg.get(key) is not None and not isinstance(cfg[key], str):
      raise config_lib.ConfigError(f'{key}={config_lib.show(cfg[key])}: must '
                                   'be a file path')
  for key in ('video_fps', 'video_width', 'video_height'):
    config_lib.check_int(key, cfg[key], 1)
  config_lib.check_int('seed', cfg.seed, 0)


def prepare(cfg: DictConfig):
  """(physics, controller) of a controller ride, after checking its config
  (conf/play.yaml); raises ValueError naming what is wrong."""
  check_outputs(cfg)
  if cfg.record:
    raise config_lib.ConfigError(
        f'record={cfg.record}: records a policy\'s episode (policy=<file> or '
        'zoo:<task>); a controller ride has no task to record')
  if cfg.rider.kind == 'none':
    raise config_lib.ConfigError('rider=none: bikestunts-play needs a rider: '
                                 'use rider=adult')
  for key in ('duration', 'control_dt', 'fall_roll'):
    config_lib.check_positive(key, cfg[key])
  for key in ('speed', 'kick_roll_rate'):
    if isinstance(cfg[key], bool) or not isinstance(cfg[key], (int, float)):
      raise config_lib.ConfigError(f'{key}={config_lib.show(cfg[key])}: must '
                                   'be a number')
  rollout.check_control_dt(cfg.control_dt, cfg.sim.timestep, 'control_dt')
  scene = scene_lib.build(cfg.bike, cfg.terrain, rider=cfg.rider, sim=cfg.sim,
                          decorate=bool(cfg.video or cfg.still))
  physics = physics_lib.BikePhysics.from_scene(scene)
  try:
    controller = hydra.utils.instantiate(cfg.controller)
  except Exception as e:  # pylint: disable=broad-except
    raise config_lib.ConfigError(
        f'controller: cannot build it ({cli.one_line(e)})') from e
  return physics, controller


def run(cfg: DictConfig) -> RideResult:
  """Rides with the controller of a composed conf/play.yaml."""
  physics, controller = prepare(cfg)
  return ride_prepared(cfg, physics, controller)


def ride_prepared(cfg: DictConfig, physics, controller) -> RideResult:
  """`ride` with the options of `cfg`, filming if asked."""
  recorder = _recorder(cfg)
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


def _recorder(cfg: DictConfig) -> Optional[render.VideoRecorder]:
  if not cfg.video:
    return None
  return render.VideoRecorder(os.path.abspath(os.path.expanduser(cfg.video)),
                              fps=cfg.video_fps, width=cfg.video_width,
                              height=cfg.video_height)


def _write_still(cfg: DictConfig, physics: physics_lib.BikePhysics) -> None:
  """Writes the last frame to `cfg.still` (a PNG), if asked."""
  if cfg.still:
    import imageio  # pylint: disable=import-outside-toplevel
    imageio.imwrite(os.path.abspath(os.path.expanduser(cfg.still)),
                    render.frame(physics, cfg.video_width, cfg.video_height))


def _play_policy(policy: Override, overrides) -> Tuple[dict, DictConfig]:
  """(summary, options) of a trained policy's episode."""
  mine, run_overrides = cli.split(overrides, POLICY_OPTIONS)
  for o in run_overrides:
    if o.key_or_group in CONTROLLER_OPTIONS:
      raise config_lib.ConfigError(
          f'{o.input_line}: applies to controller rides; a policy rides its '
          'task (change it with task.*, e.g. task.horizon=500)')
  cfg = cli.compose('play', cli.lines(mine))
  check_outputs(cfg)
  path, loaded = runs.load_policy(policy.value())
  run_cfg = cli.plain(runs.apply(runs.run_config(path), run_overrides,
                                    ('policy', *POLICY_OPTIONS)))
  task, physics = cli.check(rollout.build, run_cfg,
                            decorate=bool(cfg.video or cfg.still))
  runs.check_fits(loaded, path, task)
  summary = dataclasses.asdict(run_policy(cfg, task, physics, loaded))
  return dict(policy=path, **summary), cfg


def _play_controller(overrides) -> Tuple[dict, DictConfig]:
  """(summary, config) of a ride with a hand-written controller."""
  cfg = cli.compose('play', cli.lines(overrides))
  physics, controller = cli.check(prepare, cfg)
  result = ride_prepared(cfg, physics, controller)
  summary = dataclasses.asdict(result)
  del summary['outcomes']  # a controller ride has no task
  return dict(bike=cfg.bike.name, terrain=cfg.terrain.name,
              controller=cfg.controller._target_.rsplit('.', 1)[-1],
              duration=cfg.duration, **summary), cfg


def main(argv: Optional[Sequence[str]] = None) -> int:
  """Console entry point. `policy=<file>` selects a trained policy (its
  run.yaml gives the task; other arguments as in bikestunts-eval), else a
  controller ride composes conf/play.yaml."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    policy, overrides = cli.split(
        cli.parse(argv, help_text=cli.usage(__doc__)), ('policy',))
    summary, cfg = (_play_policy(policy[-1], overrides) if policy
                    else _play_controller(overrides))
  for key in ('video', 'still', 'record'):
    if cfg.get(key):
      summary[key] = os.path.abspath(os.path.expanduser(cfg[key]))
  print(json.dumps(summary))
  return 0


if __name__ == '__main__':
  sys.exit(main())
