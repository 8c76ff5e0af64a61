"""The fast episode loop the search runs.

It calls the task's own methods in the order `control.Environment.step`
does (before_step, physics substeps, after_step, reward, termination) but
skips dm_env's TimeStep and observation dictionaries.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
from typing import Any, Dict, Mapping, Optional

import numpy as np
from dm_control.rl import control

from bikestunts.framework import config as config_lib
from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.tasks import base as task_lib


@dataclasses.dataclass
class Episode:
  """Outcome of one episode.

  Attributes:
    ret: The return (sum of rewards; the task's failed_return if diverged).
    steps: Control steps taken.
    fallen: Whether it ended because the cycle fell.
    diverged: Whether the simulation went unstable (NaN or MuJoCo warning).
    success: Whether the task's success criteria were met.
    mean_abs: Episode mean |state| for the success criteria' states.
    upright_s: Time up before the fall or divergence (the whole episode if
      neither happened), s.
    reward_terms: Each reward term's sum over the episode, by label (they
      add up to `ret` unless the simulation diverged).
    outcomes: The stunt outcomes (tasks/outcomes.py).
  """
  ret: float
  steps: int
  fallen: bool
  diverged: bool
  success: bool
  mean_abs: Dict[str, float]
  upright_s: float
  reward_terms: Dict[str, float] = dataclasses.field(default_factory=dict)
  outcomes: Dict[str, float] = dataclasses.field(default_factory=dict)


def substeps(physics: physics_lib.BikePhysics, task: task_lib.BikeTask) -> int:
  """Physics steps per control step."""
  return max(1, int(round(task.spec.control_dt / physics.timestep())))


def run_episode(task: task_lib.BikeTask, physics: physics_lib.BikePhysics,
                policy, seed: int, recorder=None,
                report_outcomes: bool = True) -> Episode:
  """Runs one episode from the initial state drawn with `seed`.

  Args:
    task: The task.
    physics: Its scene's physics.
    policy: Anything with `act(t, obs) -> normalized actions` (and
      optionally `reset()`).
    seed: Seed of the initial state and command schedules.
    recorder: Optionally called as recorder(task, physics) after each
      control step (`trajectory.Recorder`).
    report_outcomes: Measure every stunt outcome (else only those the task
      reads, as the search does: its score needs no others; then
      `Episode.outcomes` is empty for a task that reads none).
  """
  task._random = np.random.RandomState(seed)  # pylint: disable=protected-access
  task.report_outcomes = report_outcomes or recorder is not None
  task.initialize_episode(physics)
  if hasattr(policy, 'reset'):
    policy.reset()
  # RiderControl.advance: the MuJoCo calls of physics.step(substeps) on the
  # raw pointers (same trajectory, without dm_control's per-call overhead).
  assert task.control.substeps == substeps(physics, task)
  total = 0.0
  reward, termination = task.get_reward, task.get_termination  # per step
  for _ in range(task.spec.horizon):
    control_step(task, physics, policy)
    if task.diverged:
      break
    if recorder is not None:
      recorder(task, physics)
    total += reward(physics)
    if termination(physics) is not None:
      break
  if task.diverged:
    total = task.spec.failed_return
  return Episode(ret=float(total), steps=task.steps, fallen=task.fallen,
                 diverged=task.diverged, success=task.succeeded(),
                 mean_abs=task.mean_abs(),
                 upright_s=(task.steps - (task.fallen or task.diverged))
                 * task.spec.control_dt,
                 reward_terms=task.reward_terms(),
                 outcomes=task.outcome_values())


def control_step(task: task_lib.BikeTask, physics: physics_lib.BikePhysics,
                 policy) -> None:
  """One control step: the policy's action, the physics substeps, the
  task's measurements (the episode loop's and the interactive ride's)."""
  task.before_step(policy.act(task.policy_time, task.observation_vector()),
                   physics)
  try:
    task.control.advance()
  except control.PhysicsError:
    # dm_control raises on MuJoCo's bad-state warnings; after_step sees
    # the warning (or the NaN) and ends the episode as diverged.
    task.after_step(physics)
    task.diverged = True
    return
  task.after_step(physics)


def check_control_dt(control_dt: float, timestep: float,
                     key: str = 'task.control_dt') -> int:
  """Physics steps per control step; raises ConfigError unless `control_dt`
  is a whole number (>= 1) of `timestep`s (the control layer steps the
  physics in whole steps, so any other period would silently change)."""
  config_lib.check_positive('sim.timestep', timestep)
  config_lib.check_positive(key, control_dt)
  ratio = control_dt / timestep
  steps = round(ratio)
  if steps < 1 or abs(ratio - steps) > 1e-6 * ratio:
    near = sorted({max(1, math.floor(ratio)), max(1, math.ceil(ratio))})
    raise config_lib.ConfigError(
        f'{key}={control_dt:g} is {ratio:g} physics steps of sim.timestep='
        f'{timestep:.10g}; it must be a whole number of them, e.g. '
        + ' or '.join(f'{key}={n * timestep:.10g}' for n in near))
  return steps


def episode_seeds(generation_seed: int, count: int) -> list:
  """The K initial-state seeds of one generation (shared by all candidates)."""
  seq = np.random.SeedSequence(generation_seed)
  return [int(s.generate_state(1)[0]) for s in seq.spawn(count)]


def build(cfg: Mapping[str, Any], decorate: bool = False):
  """(task, physics) from a composed config with bike, terrain, rider, sim,
  task nodes; checks the combination before any simulation."""
  spec = task_lib.TaskSpec.from_config(cfg['task'])
  scene = scene_lib.build(cfg['bike'], cfg['terrain'], rider=cfg['rider'],
                          sim=cfg.get('sim'), decorate=decorate)
  check_control_dt(spec.control_dt, scene.sim.timestep)
  physics = physics_lib.BikePhysics.from_scene(scene)
  task = task_lib.BikeTask(spec)
  task.check(physics)
  return task, physics


@functools.lru_cache(maxsize=4)
def build_once(cfg_json: str):
  """`build` for a config given as JSON, once per process (workers of an
  evaluator score many candidates or episodes on one scene)."""
  return build(json.loads(cfg_json))


def environment(cfg: Mapping[str, Any], seed: Optional[int] = None,
                decorate: bool = True, flat_observation: bool = False
                ) -> control.Environment:
  """The task as a dm_control `control.Environment` (for dm_control tools;
  `flat_observation`: one vector of the states in order, as policies see
  them)."""
  task, physics = build(cfg, decorate=decorate)
  task._random = np.random.RandomState(seed)  # pylint: disable=protected-access
  return control.Environment(
      physics, task, n_sub_steps=substeps(physics, task),
      time_limit=task.spec.horizon * task.spec.control_dt,
      flat_observation=flat_observation)
