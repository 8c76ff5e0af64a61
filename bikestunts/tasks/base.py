"""`BikeTask`: one config-driven dm_control Task for every stunt.

A task config (conf/task/*.yaml, `task:` node) picks states and actions by
name (Tables 1 and 2), composes reward terms (eq. 5), and describes the
initial-state distribution D, the user commands, termination and success
(in the stunt outcomes, `outcomes`); a stunt may chain phases (`phases`).
`control.Environment` runs it, and so does the search's fast loop
(`bikestunts.tasks.rollout`): the same methods, one place for each piece
of task logic.
"""

from __future__ import annotations

import collections
import dataclasses
import math
from typing import Any, Dict, Mapping, Optional, Sequence

import mujoco
import numba
import numpy as np
from dm_control.suite import base
from dm_env import specs

from bikestunts.framework import config as config_lib
from bikestunts.framework.rider import control as rider_control
from bikestunts.framework.sim import physics as physics_lib
from bikestunts.tasks import actions as actions_lib
from bikestunts.tasks import outcomes as outcomes_lib
from bikestunts.tasks import phases as phases_lib
from bikestunts.tasks import rewards as rewards_lib
from bikestunts.tasks import states as states_lib

P = physics_lib.P
# The warnings that mean a bad state (their indices into the counters).
_BADQACC, _BADQPOS, _BADQVEL = (int(w) for w in (
    mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL))


_roll_of_xmat = numba.njit(cache=True)(physics_lib.roll_of_xmat)
_pitch_of_xmat = numba.njit(cache=True)(physics_lib.pitch_of_xmat)
RUNNING, DIVERGED, FALLEN = 0, 1, 2  # what `_step_status` finds
_OTHER, _WORLD, _TIRE = 0, 1, 2  # a geom's kind for the fall check
_NO_GEOMS = np.zeros((0, 2), np.int32)  # contacts the fall check ignores


@numba.njit(cache=True)
def _step_status(qpos, qvel, warnings, xmat, max_roll, max_pitch, geoms,
                 ncon, kind) -> int:
  """DIVERGED for a NaN or infinity in the state or a MuJoCo bad-state
  warning; else FALLEN for |roll| or |pitch| past its limit or anything but
  a tire touching a world (terrain) geom, over the first `ncon` (geom1,
  geom2) rows of `geoms`, the step's contacts (`kind`: each geom's _WORLD,
  _TIRE or _OTHER); else RUNNING (one compiled call every control step)."""
  for x in qpos:
    if not math.isfinite(x):
      return DIVERGED
  for x in qvel:
    if not math.isfinite(x):
      return DIVERGED
  if (warnings[_BADQACC] > 0 or warnings[_BADQPOS] > 0
      or warnings[_BADQVEL] > 0):
    return DIVERGED
  if (abs(_roll_of_xmat(xmat)) > max_roll
      or abs(_pitch_of_xmat(xmat)) > max_pitch):
    return FALLEN
  for k in range(min(ncon, geoms.shape[0])):
    k1, k2 = kind[geoms[k, 0]], kind[geoms[k, 1]]
    if (k1 == _WORLD or k2 == _WORLD) and not (k1 == _TIRE or k2 == _TIRE):
      return FALLEN
  return RUNNING


@dataclasses.dataclass
class Initial:
  """The initial-state distribution D: perturbations of speed, lean and
  pitch.

  Each quantity is drawn uniformly from value ± noise. `pitch` (rad, > 0
  nose up) is measured from the ground under the cycle (on flat ground, the
  `pitch` state): the cycle tilts about the axle of the wheel that stays
  down, so a wheelie or an endo can start with a wheel already up.
  """
  speed: float = 4.0
  speed_noise: float = 0.5
  roll: float = 0.0
  roll_noise: float = 0.03
  roll_rate: float = 0.0
  roll_rate_noise: float = 0.3
  pitch: float = 0.0
  pitch_noise: float = 0.0


@dataclasses.dataclass
class Schedule:
  """A user command over time.

  kind 'constant' holds `value`; kind 'piecewise' holds a value drawn from
  U(low, high) for a duration drawn from U(hold[0], hold[1]), then draws
  again; kind 'ramp' goes from `value` to `high` in a straight line over
  `ramp` seconds (in steps of `RAMP_STEP`), then holds `high` (a desired
  speed a rider starting from rest can follow). The first `start` seconds
  hold `value`.
  """
  kind: str = 'constant'
  value: float = 0.0
  low: float = 0.0
  high: float = 0.0
  hold: Sequence[float] = (2.0, 4.0)
  start: float = 1.0
  ramp: float = 0.0

  RAMP_STEP = 0.05  # s

  def sample(self, rng: np.random.RandomState, horizon: float):
    """A list of (start time, value) segments covering the horizon."""
    if self.kind == 'constant':
      return [(0.0, self.value)]
    if self.kind == 'ramp':
      steps = max(1, int(round(self.ramp / self.RAMP_STEP)))
      return [(0.0, self.value)] + [
          (self.start + k * self.ramp / steps,
           self.value + (self.high - self.value) * k / steps)
          for k in range(1, steps + 1)]
    if self.kind != 'piecewise':
      raise ValueError(f'schedule kind must be one of {SCHEDULE_KINDS}, '
                       f'got {self.kind!r}')
    segments, t = [(0.0, self.value)], self.start
    while t < horizon:
      segments.append((t, float(rng.uniform(self.low, self.high))))
      t += float(rng.uniform(*self.hold))
    return segments


SCHEDULE_KINDS = ('constant', 'piecewise', 'ramp')


@dataclasses.dataclass
class Termination:
  """When an episode ends early (the cycle has fallen).

  Attributes:
    max_roll: |roll| limit, rad.
    max_pitch: |pitch| limit, rad, or None.
    ground_contact: End when anything but a tire touches the ground.
  """
  max_roll: float = 0.8
  max_pitch: Optional[float] = None
  ground_contact: bool = True


@dataclasses.dataclass
class Success:
  """What counts as success in evaluation.

  Attributes:
    upright_steps: Control steps the cycle must stay up; None: the whole
      episode, which must end at its horizon or its last phase's end (0: a
      fall does not fail the episode by itself).
    at_least: Outcome name (tasks/outcomes.py) -> its lowest passing value.
    at_most: Outcome name -> its highest passing value.
    max_mean_abs: State name -> bound on the episode mean of |state|.
    tracking: Command name -> bound on the ratio of the episode means of
      |command error| and |command| (the error state is
      '<command>_error'). A rider that ignores the command has a ratio of
      about 1, whatever the schedule drew; 0 is perfect tracking.
  """
  upright_steps: Optional[int] = None
  at_least: Mapping[str, float] = dataclasses.field(default_factory=dict)
  at_most: Mapping[str, float] = dataclasses.field(default_factory=dict)
  max_mean_abs: Mapping[str, float] = dataclasses.field(default_factory=dict)
  tracking: Mapping[str, float] = dataclasses.field(default_factory=dict)


@dataclasses.dataclass
class TaskSpec:
  """A task: what the policy sees and does, and how it is scored.

  Attributes:
    name: Task name.
    states: Observed states (Table 1 names, `states.STATES`).
    actions: Actions the searched policy drives (Table 2 names,
      `actions.ACTIONS`).
    reward: Step-reward terms (see `rewards`).
    final_reward: Terms on the outcomes paid once as the episode ends
      ({outcome, scale, offset, cap}: scale · min(max(outcome − offset, 0),
      cap); tasks/outcomes.py).
    phases: The stunt's phases (tasks/phases.py); empty: one phase, the
      searched policy throughout.
    horizon: Episode length in control steps (the paper: 1000).
    control_dt: Control period, s (the paper: 0.01).
    episodes: Initial states per policy evaluation (K).
    initial: The initial-state distribution D.
    commands: User commands: 'handlebar', 'pitch', 'rear_wheel_speed',
      'front_wheel_speed' -> `Schedule`.
    rider: Fixed parts of the rider's command at the start (e.g.
      {wheel_speed: 4.0, seated: true}); actions change them from there.
      The wheel-speed target defaults to the nominal `initial.speed`.
    termination: When the cycle has fallen.
    success: What evaluation counts as a success.
    failed_return: Return of a diverged simulation.
    action_ranges: {action: [low, high]}: physical ranges replacing
      actions.py's defaults (the values at normalized -1 and +1), for any
      action the task or its phases drive.
  """
  name: str
  states: Sequence[str]
  actions: Sequence[str]
  reward: Sequence[Mapping[str, Any]]
  final_reward: Sequence[Mapping[str, Any]] = ()
  phases: Sequence[Any] = ()
  horizon: int = 1000
  control_dt: float = 0.01
  episodes: int = 3
  initial: Initial = dataclasses.field(default_factory=Initial)
  commands: Mapping[str, Schedule] = dataclasses.field(default_factory=dict)
  rider: Mapping[str, Any] = dataclasses.field(default_factory=dict)
  termination: Termination = dataclasses.field(default_factory=Termination)
  success: Success = dataclasses.field(default_factory=Success)
  failed_return: float = 0.0
  action_ranges: Mapping[str, Sequence[float]] = dataclasses.field(
      default_factory=dict)

  @classmethod
  def from_config(cls, cfg: Mapping[str, Any]) -> 'TaskSpec':
    cfg = config_lib.to_plain(cfg)
    context = f"task {cfg.get('name')!r}"
    spec = config_lib.from_mapping(cls, cfg, context)
    config_lib.check_int('task.horizon', spec.horizon, 1)
    config_lib.check_positive('task.control_dt', spec.control_dt)
    config_lib.check_int('task.episodes', spec.episodes, 1)
    for key in ('states', 'actions'):
      if isinstance(getattr(spec, key), str) or not getattr(spec, key):
        raise config_lib.ConfigError(
            f'task.{key}={config_lib.show(getattr(spec, key))}: must be a '
            f'non-empty list of names, e.g. task.{key}=[a,b]')
    spec.commands = {k: config_lib.from_mapping(Schedule, v,
                                                f'{context}.commands.{k}')
                     for k, v in dict(spec.commands).items()}
    for k, s in spec.commands.items():  # else the episode fails (or hangs)
      if s.kind not in SCHEDULE_KINDS:
        raise config_lib.ConfigError(
            f'task.commands.{k}.kind={config_lib.show(s.kind)}: must be '
            f'one of {list(SCHEDULE_KINDS)}')
      if s.kind == 'ramp' and not (isinstance(s.ramp, (int, float))
                                   and s.ramp > 0):
        raise config_lib.ConfigError(
            f'task.commands.{k}.ramp={config_lib.show(s.ramp)}: a ramp '
            'needs its duration, seconds > 0')
      if s.kind == 'piecewise' and not (
          isinstance(s.hold, (list, tuple)) and len(s.hold) == 2
          and 0 < s.hold[0] <= s.hold[1]):
        raise config_lib.ConfigError(
            f'task.commands.{k}.hold={config_lib.show(s.hold)}: must be '
            '[min, max] seconds with 0 < min <= max')
    valid = ('handlebar', 'pitch', 'rear_wheel_speed', 'front_wheel_speed')
    unknown = sorted(set(spec.commands) - set(valid))
    if unknown:
      raise ValueError(f'{context}: unknown command(s) {unknown}; valid: '
                       f'{list(valid)}')
    rider_keys = {f.name for f in dataclasses.fields(actions_lib.Targets)}
    unknown = sorted(set(spec.rider) - rider_keys)
    if unknown:
      raise ValueError(f'{context}.rider: unknown key(s) {unknown}; valid: '
                       f'{sorted(rider_keys)}')
    for key in ('pelvis', 'torso'):
      if key in spec.rider:
        actions_lib.three_floats(f'{context}.rider.{key}', spec.rider[key])
    states_lib.lookup(spec.states, f'{context}.states')
    actions_lib.lookup(spec.actions, f'{context}.actions')
    rewards_lib.parse(spec.reward, spec.name)
    spec.final_reward = outcomes_lib.parse_final(spec.final_reward,
                                                 'task.final_reward')
    spec.phases = phases_lib.parse(spec.phases, spec.actions, 'task.phases')
    try:
      actions_lib.with_ranges(_driven_actions(spec), spec.action_ranges)
    except ValueError as e:
      raise config_lib.ConfigError(str(e)) from None
    for p in spec.phases:
      if p.reward is not None:
        rewards_lib.parse(p.reward, f'{spec.name}.{p.name}')
      signal = p.end.get('signal')
      if signal is not None and signal not in states_lib.STATES and (
          signal not in outcomes_lib.ALL):
        raise config_lib.ConfigError(
            f'task.phases.{p.name}.end.signal={config_lib.show(signal)}: '
            'not a state or an outcome; valid: '
            f'{sorted(states_lib.STATES) + sorted(outcomes_lib.ALL)}')
    for key in ('at_least', 'at_most'):
      outcomes_lib.check_names(list(getattr(spec.success, key)),
                               outcomes_lib.ALL, f'task.success.{key}')
    if spec.success.upright_steps is not None:
      config_lib.check_int('task.success.upright_steps',
                           spec.success.upright_steps, 0)
    states_lib.lookup(spec.success.max_mean_abs, f'{context}.success')
    unknown = sorted(set(spec.success.tracking) - set(valid))
    if unknown:
      raise config_lib.ConfigError(
          f'{context}.success.tracking: unknown command(s) {unknown}; valid: '
          f'{list(valid)}')
    for key, bounds in (('max_mean_abs', spec.success.max_mean_abs),
                        ('tracking', spec.success.tracking),
                        ('at_least', spec.success.at_least),
                        ('at_most', spec.success.at_most)):
      for name, bound in dict(bounds).items():
        if (isinstance(bound, bool) or not isinstance(bound, (int, float))
            or not bound >= 0):
          raise config_lib.ConfigError(
              f'task.success.{key}.{name}={config_lib.show(bound)}: must be '
              'a number >= 0')
    if (not spec.reward and not spec.final_reward
        and not any(p.reward for p in spec.phases)):
      raise config_lib.ConfigError(
          'task.reward: empty, and no task.final_reward or phase reward; '
          'a task needs something to optimize')
    return spec


def _driven_actions(spec: TaskSpec) -> list:
  """Every action the task's searched policy or its phases drive, in a
  fixed order (the recorded one), with the task's `action_ranges`."""
  names = dict.fromkeys(list(spec.actions)
                        + phases_lib.actions_of(list(spec.phases)))
  return actions_lib.with_ranges(actions_lib.lookup(list(names)),
                                 spec.action_ranges)


class BikeTask(base.Task):
  """A stunt as a dm_control Task over a scene with a cycle and a rider."""

  def __init__(self, spec: TaskSpec, random=None):
    super().__init__(random=random)
    self.spec = spec
    # Measure every outcome (eval, play, the Environment); the search turns
    # it off and then measures them only if the task reads some.
    self.report_outcomes = True
    self._reads_outcomes = True
    self._states = states_lib.lookup(spec.states)
    self._scales = [(s.name, s.scale) for s in self._states]
    self._phases = list(spec.phases)
    # Every action any source drives, in a fixed order (the recorded ones).
    self._all_actions = _driven_actions(spec)
    by_name = {a.name: a for a in self._all_actions}
    self._actions = [by_name[n] for n in spec.actions]
    self._slot = {a.name: k for k, a in enumerate(self._all_actions)}
    self._searched_slots = [self._slot[a.name] for a in self._actions]
    self._phase_frozen = [[phases_lib.load_frozen(s) for s in p.frozen]
                          for p in self._phases]
    self._phase_hold = [[(self._slot[n], float(v))
                         for n, v in dict(p.hold).items()]
                        for p in self._phases]
    # Step-reward terms: the task's, and each phase's own (labelled
    # '<phase>/<label>'); _phase_terms[i] lists (index into _terms, term
    # function) of phase i (one entry, the task's terms, without phases).
    self._terms = rewards_lib.parse(spec.reward, spec.name)
    shared = list(enumerate(t.fn for t in self._terms))
    self._phase_terms = [shared] if not self._phases else []
    for p in self._phases:
      if p.reward is None:
        self._phase_terms.append(shared)
        continue
      own = [dataclasses.replace(t, label=f'{p.name}/{t.label}') for t in
             rewards_lib.parse(p.reward, f'{spec.name}.{p.name}')]
      start = len(self._terms)
      self._terms += own
      self._phase_terms.append(list(enumerate((t.fn for t in own), start)))
    self._final = list(spec.final_reward)
    tracked = list(spec.states) + [n for t in self._terms for n in t.states]
    tracked += phases_lib.states_of(self._phases)
    # States whose episode mean of |value| success looks at: its bounds, and
    # the error states of the tracked commands.
    self._abs_states = list(dict.fromkeys(
        list(spec.success.max_mean_abs)
        + [f'{c}_error' for c in spec.success.tracking]))
    tracked += self._abs_states
    self._needed = states_lib.lookup(list(dict.fromkeys(tracked)))
    self._measures = [(s.name, s.fn) for s in self._needed]
    self._tracked_commands = tuple(spec.success.tracking)
    # Zeros until the first episode measures them (dm_control infers the
    # observation spec from an observation taken before any reset).
    self._values: Dict[str, float] = {s.name: 0.0 for s in self._needed}
    self.control: Optional[rider_control.RiderControl] = None

  # ---- configuration checks -------------------------------------------------
  def check(self, physics: physics_lib.BikePhysics) -> None:
    """Raises ValueError if the scene cannot run this task."""
    bike = physics.scene.bike
    if physics.scene.rider is None:
      raise ValueError(f'task {self.spec.name!r} needs a rider (rider=adult)')
    actions_lib.check_bike(self._all_actions, bike, self.spec.name)
    available = outcomes_lib.names(physics.scene.arena.features)
    terrain = physics.scene.arena.model.model
    for key in ('at_least', 'at_most'):
      outcomes_lib.check_names(list(getattr(self.spec.success, key)),
                               available,
                               f'task.success.{key} (terrain {terrain!r})')
    outcomes_lib.check_names([t['outcome'] for t in self._final], available,
                             f'task.final_reward (terrain {terrain!r})')
    outcomes_lib.check_names(
        phases_lib.outcome_signals(self._phases), available,
        f'task.phases end.signal (terrain {terrain!r})')
    for s in self._needed:
      if s.needs == 'steer' and bike.is_unicycle:
        raise ValueError(f'task {self.spec.name!r}: state {s.name!r} needs a '
                         f'handlebar, which bike {bike.name!r} lacks')
      if s.needs == 'front_wheel' and bike.is_unicycle:
        raise ValueError(f'task {self.spec.name!r}: state {s.name!r} needs a '
                         f'front wheel, which bike {bike.name!r} lacks')

  @property
  def _measuring_outcomes(self) -> bool:
    return self.report_outcomes or self._reads_outcomes

  def outcomes_read(self) -> list:
    """The outcomes the task itself reads: its success rule's, its final
    reward's and its phase ends' (the rest are only reported)."""
    used = list(self.spec.success.at_least) + list(self.spec.success.at_most)
    used += [t['outcome'] for t in self._final]
    used += phases_lib.outcome_signals(self._phases)
    return sorted(set(used))

  # ---- episode ----------------------------------------------------------
  def initialize_episode(self, physics: physics_lib.BikePhysics) -> None:
    """Draws an initial state from D and the user command schedules."""
    spec, rng = self.spec, self.random
    init = spec.initial
    physics.reset()
    speed = init.speed + rng.uniform(-1, 1) * init.speed_noise
    roll = init.roll + rng.uniform(-1, 1) * init.roll_noise
    roll_rate = init.roll_rate + rng.uniform(-1, 1) * init.roll_rate_noise
    # Drawn only when asked: other tasks keep their random streams.
    pitch = init.pitch + (rng.uniform(-1, 1) * init.pitch_noise
                          if init.pitch_noise else 0.0)
    rider_control.start_riding(physics, speed, roll=roll, roll_rate=roll_rate,
                               pitch=pitch)
    if self.control is None or self.control.physics is not physics:
      self._bind(physics)
    self.control.reset()
    # D perturbs the start, not the task: the rider pedals toward the
    # nominal speed (a perturbed target would change, episode by episode, the
    # lean a turn needs, which the states do not show).
    rider = {'wheel_speed': init.speed, 'seated': True, **spec.rider}
    for key in ('pelvis', 'torso'):
      if key in rider:
        rider[key] = actions_lib.three_floats(key, rider[key])
    self._begin(physics, actions_lib.Targets(**rider))

  def continue_ride(self, physics: physics_lib.BikePhysics,
                    targets: actions_lib.Targets,
                    control: rider_control.RiderControl) -> None:
    """Starts this task on a ride in progress, without a reset.

    The interactive ride hands the rider from one task to the next (the
    balance task, a stunt, the balance task again): the task takes over
    the physics as it is, the ride's rider targets (with this task's
    `rider` settings, e.g. standing) and control layer, and starts its
    clock, outcomes and commands at 0 in its first phase.
    """
    if self.control is None or self.control.physics is not physics:
      self._bind(physics)
    self.control = control
    for key, value in self.spec.rider.items():
      setattr(targets, key, actions_lib.three_floats(key, value)
              if key in ('pelvis', 'torso') else value)
    self._begin(physics, targets)

  def set_command(self, name: str, value: float) -> None:
    """Holds user command `name` at `value` from now on (the
    interactive ride's keys replace the task's schedule)."""
    for cursor in self._cursors:
      if cursor[0] == name:
        cursor[1], cursor[2] = [(0.0, float(value))], 0
        self.context.desired[name] = float(value)
        return
    raise KeyError(f'task {self.spec.name!r} has no command {name!r}; its '
                   f'commands: {sorted(self.spec.commands)}')

  def _begin(self, physics: physics_lib.BikePhysics,
             targets: actions_lib.Targets) -> None:
    """What an episode starts with, from the physics as it is now."""
    spec, rng, init = self.spec, self.random, self.spec.initial
    horizon_s = spec.horizon * spec.control_dt
    self._schedules = {k: s.sample(rng, horizon_s)
                       for k, s in spec.commands.items()}
    self._cursors = [[k, s, 0] for k, s in self._schedules.items()]
    self.targets = targets
    self.context = states_lib.Context(
        pelvis0=states_lib.pelvis_position(physics),
        torso0=states_lib.torso_angles(physics))
    self._update_commands()
    self.steps = 0
    self.fallen = False
    self.diverged = False
    self._abs_sums = collections.defaultdict(float)
    self._abs_commands = collections.defaultdict(float)
    self._reward, self._scored_step = 0.0, -1
    self._term_sums = [0.0] * len(self._terms)
    self._final_sums = [0.0] * len(self._final)
    self._values = self._measure(physics)
    self.outcomes.reset(physics)
    self.phase, self.phase_start, self.done = 0, 0.0, False
    self.step_phase = 0
    # (a list: written every control step, floats cost less than numpy's)
    self.applied = [math.nan] * len(self._all_actions)
    if self._phases:
      phases_lib.apply_start(self._phases[0], self.targets, init.speed,
                             physics)
      for frozen in {id(f): f for fs in self._phase_frozen for f in fs
                     }.values():
        if hasattr(frozen.policy, 'reset'):
          frozen.policy.reset()

  def _bind(self, physics: physics_lib.BikePhysics) -> None:
    """What depends only on the scene: the rider's control layer and the
    per-geom kinds of the fall check (np.isin per step costs ~20 µs)."""
    self.control = rider_control.RiderControl(physics, self.spec.control_dt)
    self.outcomes = outcomes_lib.Outcomes(physics, self.spec.control_dt)
    self._reads_outcomes = bool(self.outcomes_read())
    tires = [physics.model.name2id(P + w + '_tire', 'geom')
             for w in ('rear_wheel', 'front_wheel') if physics.has_joint(w)]
    self._geom_kind = np.where(physics.model.geom_bodyid == 0, _WORLD,
                               _OTHER).astype(np.int8)
    self._geom_kind[tires] = _TIRE
    # Read every control step: the MjData views (its buffers never move) and
    # each action's (apply, low, high - low), by slot.
    data = physics.raw_data
    term = self.spec.termination
    self._status_args = (
        data.qpos, data.qvel, physics.warning_counts,
        physics._frame_xmat, term.max_roll,  # pylint: disable=protected-access
        math.inf if term.max_pitch is None else term.max_pitch)
    self._action_maps = [
        (a.apply, a.low, (a.high if a.high is not None
                          else physics.brake_limit('front')) - a.low)
        for a in self._all_actions]

  def _update_commands(self) -> None:
    """Each command's value now: that of its last segment started by now
    (time only moves forward within an episode: each schedule keeps a
    cursor, reset when the episode starts)."""
    t, desired = self.context.time, self.context.desired
    for cursor in self._cursors:  # [name, segments, index]
      name, segments, k = cursor
      while k + 1 < len(segments) and segments[k + 1][0] <= t:
        k += 1
      cursor[2] = k
      desired[name] = segments[k][1]

  def _measure(self, physics) -> Dict[str, float]:
    self.context.step_cache.clear()  # a new step: nothing measured yet
    ctx = self.context
    return {name: fn(physics, ctx) for name, fn in self._measures}

  def action_spec(self, physics) -> specs.BoundedArray:
    del physics
    n = len(self._actions)
    return specs.BoundedArray((n,), np.float64, -np.ones(n), np.ones(n),
                              name='normalized_actions')

  def before_step(self, action, physics: physics_lib.BikePhysics) -> None:
    """Maps normalized actions onto the rider's targets and servos.

    With phases, `action` (the task's `actions`, from the searched policy)
    applies only in a `search` phase; the phase's frozen policies and holds
    drive their own actions, and undriven targets stay where they were.
    """
    # Python floats: faster (an array of any float or int type converts to
    # the same values either way).
    action = (action.tolist() if isinstance(action, np.ndarray)
              else np.asarray(action, float).tolist())
    self.step_phase = self.phase  # the phase this step runs in
    # (slot in `applied`, normalized value) of every action driven now.
    if not self._phases:
      pairs = zip(self._searched_slots, action)
    else:
      k = self.phase
      pairs = (list(zip(self._searched_slots, action))
               if self._phases[k].search else [])
      for frozen in self._phase_frozen[k]:
        out = np.asarray(frozen.act(self.policy_time, self._values)).tolist()
        pairs += [(self._slot[n], v) for n, v in zip(frozen.actions, out)]
      pairs += self._phase_hold[k]
      self.applied[:] = [math.nan] * len(self.applied)
    targets, applied, maps = self.targets, self.applied, self._action_maps
    dt = self.spec.control_dt
    for slot, value in pairs:
      apply, low, span = maps[slot]
      value = min(max(value, -1.0), 1.0)
      applied[slot] = value
      apply(targets, low + (value + 1.0) * 0.5 * span, dt)
    self.control.apply(targets.command())

  @property
  def policy_time(self) -> float:
    """The searched policy's clock: time since the current phase started
    (the episode's time without phases)."""
    return self.context.time - self.phase_start

  def after_step(self, physics: physics_lib.BikePhysics) -> None:
    """Advances time and commands; measures states; checks for a fall."""
    self.steps += 1
    self.context.time = self.steps * self.spec.control_dt
    self._update_commands()
    status = self._status(physics)
    if status == DIVERGED:
      self.diverged = True
      return
    values = self._values = self._measure(physics)
    sums = self._abs_sums
    for name in self._abs_states:
      sums[name] += abs(values[name])
    for name in self._tracked_commands:
      self._abs_commands[name] += abs(self.context.desired.get(name, 0.0))
    self.fallen = status == FALLEN
    if self._measuring_outcomes:
      self.outcomes.update(physics, self.context.time, not self.fallen,
                           physics.contact_geoms(), self.context)
    if self._phases and not self.fallen:
      self._advance_phase(physics)

  def _advance_phase(self, physics) -> None:
    """Ends the current phase if its end condition holds."""
    spec = self._phases[self.phase]
    signals = {**self._values, **self.outcomes.values}
    if not phases_lib.ended(spec, self.context.time - self.phase_start,
                            signals):
      return
    self.outcomes.values['phases_completed'] = self.phase + 1.0
    if self.phase + 1 == len(self._phases):
      self.done = True
      return
    self.phase += 1
    self.phase_start = self.context.time
    phases_lib.apply_start(self._phases[self.phase], self.targets,
                           self.spec.initial.speed, physics)

  def _status(self, physics) -> int:
    """RUNNING, DIVERGED or FALLEN (`_step_status`) as the physics is now."""
    if self.spec.termination.ground_contact:
      geoms, ncon = physics.contact_geom_buffer(), physics.raw_data.ncon
    else:
      geoms, ncon = _NO_GEOMS, 0
    return _step_status(*self._status_args, geoms, ncon, self._geom_kind)

  def _has_fallen(self, physics) -> bool:
    """Whether the cycle has fallen (past the roll or pitch limit, or
    touching the ground with anything but a tire)."""
    return self._status(physics) == FALLEN

  def observation_vector(self) -> np.ndarray:
    """What policies see: the task's states in order, each divided by its
    typical magnitude (`State.scale`)."""
    # np.fromiter: in the control loop, np.array on a list costs several
    # µs more (docs/performance.md).
    values = self._values
    return np.fromiter([values[name] / scale for name, scale in self._scales],
                       float, len(self._scales))

  def get_observation(self, physics) -> 'collections.OrderedDict':
    """The same normalized values as `observation_vector`, by state name."""
    del physics
    vector = self.observation_vector()
    return collections.OrderedDict(
        (s.name, vector[k:k + 1]) for k, s in enumerate(self._states))

  def get_reward(self, physics) -> float:
    """This step's reward: the sum of the terms (0 once fallen or diverged).

    Computed once per control step (later calls in the same step return the
    same value); each term's value is added to its episode sum.
    """
    del physics
    if self.diverged:
      return 0.0
    if self._scored_step != self.steps:
      self._scored_step = self.steps
      reward = 0.0
      if not self.fallen:
        values, dt, sums = self._values, self.spec.control_dt, self._term_sums
        for k, term in self._phase_terms[self.phase]:
          r = term(values, dt)
          sums[k] += r
          reward += r
      if self._final and self._ending():
        for k, term in enumerate(self._final):
          value = outcomes_lib.final_value(term, self.outcomes.values)
          self._final_sums[k] += value
          reward += value
      self._reward = reward
    return self._reward

  def _ending(self) -> bool:
    return self.fallen or self.done or self.steps >= self.spec.horizon

  def get_termination(self, physics) -> Optional[float]:
    del physics
    if self.diverged or self.fallen:
      return 0.0
    if self.steps >= self.spec.horizon or self.done:
      return 1.0
    return None

  # ---- evaluation --------------------------------------------------------
  def reward_terms(self) -> Dict[str, float]:
    """Each reward term's sum over the episode so far, by label (final
    terms as 'final/<outcome>', numbered where an outcome repeats)."""
    out = {t.label: v for t, v in zip(self._terms, self._term_sums)}
    for k, (term, v) in enumerate(zip(self._final, self._final_sums)):
      label = f"final/{term['outcome']}"
      out[label if label not in out else f'{label}_{k}'] = v
    return out

  def outcome_values(self) -> Dict[str, float]:
    """The episode's outcomes so far (tasks/outcomes.py); empty if they were
    not measured (`report_outcomes` off and none read by the task)."""
    if not self._measuring_outcomes:
      return {}
    return dict(self.outcomes.values)

  @property
  def action_names(self) -> list:
    """Every action any phase drives (the order of `applied`)."""
    return [a.name for a in self._all_actions]

  def mean_abs(self) -> Dict[str, float]:
    """Episode mean of |state| for the success criteria' states (0 for
    an episode that diverged before its first measurement)."""
    return {k: self._abs_sums[k] / max(self.steps, 1)
            for k in self._abs_states}

  def tracking_ratios(self) -> Dict[str, float]:
    """Per tracked command: mean |error| / mean |command| (0 if the command
    stayed at 0: there was nothing to track, and `max_mean_abs` bounds the
    error)."""
    out = {}
    for name in self.spec.success.tracking:
      error = self._abs_sums[name + '_error']
      command = self._abs_commands[name]
      out[name] = error / command if command > 0 else 0.0
    return out

  def criteria(self) -> Dict[str, bool]:
    """Whether the finished episode meets each success criterion, by a
    readable name ('upright', 'max_rear_height_m>=0.2', ...)."""
    rule = self.spec.success
    if rule.upright_steps is None:
      upright = not self.fallen and (self.done
                                     or self.steps >= self.spec.horizon)
    else:
      upright = self.steps - self.fallen >= rule.upright_steps
    out = {'upright': upright and not self.diverged}
    values = self.outcomes.values
    for k, v in rule.at_least.items():
      out[f'{k}>={v:g}'] = values[k] >= v
    for k, v in rule.at_most.items():
      out[f'{k}<={v:g}'] = values[k] <= v
    means = self.mean_abs()
    for k, v in rule.max_mean_abs.items():
      out[f'mean_abs_{k}<={v:g}'] = means[k] <= v
    ratios = self.tracking_ratios()
    for k, v in rule.tracking.items():
      out[f'tracking_{k}<={v:g}'] = ratios[k] <= v
    return out

  def succeeded(self) -> bool:
    """Whether the finished episode meets all the task's success criteria."""
    return all(self.criteria().values())
