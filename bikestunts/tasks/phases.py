"""Phases: a stunt as a sequence of controllers, each with its own end.

A task config may list `task.phases`. Each phase says which policy drives
which actions, what it is rewarded for, and when it ends:

```yaml
phases:
  - name: approach                 # ride up to the curb on a frozen policy
    search: false
    frozen: [zoo:balance_steer]    # its run.yaml gives its states, actions
    end: {signal: feature_distance_m, below: 1.2}
  - name: lift                     # the searched spline, clocked from here
    frozen: [zoo:balance_steer]
    end: {signal: curb_climbed, above: 0.5, time: 1.6}
  - name: balance
    search: false
    frozen: [zoo:balance_steer]
    start: {torso: [0, 0, 0], wheel_speed: nominal}
    end: {time: 3.5}               # the last phase's end ends the episode
```

* `search` (default true): the run's policy drives the task's `actions`,
  and sees the time since the phase started.
* `frozen`: policies loaded from files (`zoo:<task>` or a path), never
  changed by the search; each reads its own states and drives its own
  actions, as in the run it was trained in, and sees the phase's clock (a
  frozen spline replays as it was searched).
* `hold`: action name -> normalized value held through the phase.
* `start`: rider targets set as the phase starts (`seated`, `pelvis`,
  `torso`, `wheel_speed`: a number or `nominal`, the task's initial speed;
  `handlebar`, `front_brake`; `chain`: false lets the rear wheel freewheel,
  true engages the pedals again).
* `reward`: this phase's step-reward terms (default: the task's `reward`).
* `end`: `time` (s since the phase started) and/or a `signal` (a state or
  an outcome, tasks/outcomes.py) going `above` or `below` a value; the
  first met ends the phase. No `end`: the phase runs to the horizon.

An entry `{replay: zoo:<stunt>, until: <phase>}` stands for that trained
stunt's phases, up to and including `until` (default: all), replayed
frozen: each runs as in the stunt's run, its searched phase driven by the
stunt's policy, and pays no reward. A task that follows it with its own
searched phase learns what comes after the stunt (a recovery controller,
conf/task/endo_lift_recover.yaml) from the states the stunt leaves.

Actions that no source drives in a phase are not applied: their targets
stay where they were.
"""

from __future__ import annotations

import dataclasses
import functools
import os
from typing import Any, List, Mapping, Optional, Sequence

import numpy as np
import yaml

from bikestunts import policies
from bikestunts.framework import config as config_lib
from bikestunts.policies import zoo
from bikestunts.tasks import actions as actions_lib
from bikestunts.tasks import states as states_lib

START_KEYS = ('seated', 'pelvis', 'torso', 'wheel_speed', 'handlebar',
              'front_brake', 'chain')
END_KEYS = ('time', 'signal', 'above', 'below')
REPLAY_KEYS = ('replay', 'until')


@dataclasses.dataclass
class PhaseSpec:
  """One phase of a task (see the module docstring)."""
  name: str
  search: bool = True
  frozen: Sequence[str] = ()
  hold: Mapping[str, float] = dataclasses.field(default_factory=dict)
  start: Mapping[str, Any] = dataclasses.field(default_factory=dict)
  reward: Optional[Sequence[Mapping[str, Any]]] = None
  end: Mapping[str, Any] = dataclasses.field(default_factory=dict)


@dataclasses.dataclass(frozen=True)
class Frozen:
  """A policy trained earlier, run on its own states and actions."""
  source: str
  policy: Any
  states: tuple    # states.State
  actions: tuple   # action names

  def act(self, time: float, values: Mapping[str, float]) -> np.ndarray:
    obs = np.array([values[s.name] / s.scale for s in self.states])
    return self.policy.act(time, obs)


def _run_task(source: str) -> tuple:
  """(policy path, task config of the run.yaml beside it) of `source`."""
  path = zoo.resolve(source)
  run = os.path.join(os.path.dirname(path), 'run.yaml')
  if not os.path.isfile(path) or not os.path.isfile(run):
    raise config_lib.ConfigError(
        f'frozen policy {source!r}: needs a policy file and the run.yaml '
        f'beside it ({path}); valid zoo policies: '
        f'{[zoo.PREFIX + n for n in zoo.names()]}')
  with open(run) as f:
    return path, yaml.safe_load(f)['task']


@functools.lru_cache(maxsize=16)
def load_frozen(source: str) -> Frozen:
  """Loads `zoo:<task>` or a policy file with the run.yaml beside it.

  Raises:
    ConfigError: if the file, its run.yaml, or its states or actions are
      missing.
  """
  path, task = _run_task(source)
  policy = policies.load(path)
  return Frozen(source, policy, tuple(states_lib.lookup(task['states'])),
                tuple(task['actions']))


def expand_replays(cfgs: Sequence[Any], where: str) -> List[Any]:
  """The phase configs with each `replay` entry replaced by the phases it
  stands for (see the module docstring).

  Raises:
    ConfigError: for a replay of a run without phases, an unknown `until`
      phase, or other keys beside `replay` and `until`.
  """
  out = []
  for k, cfg in enumerate(cfgs or ()):
    if not (isinstance(cfg, Mapping) and 'replay' in cfg):
      out.append(cfg)
      continue
    at = f'{where}[{k}]'
    unknown = sorted(set(cfg) - set(REPLAY_KEYS))
    if unknown:
      raise config_lib.ConfigError(
          f'{at}: unknown key(s) {unknown} beside replay; valid: '
          f'{list(REPLAY_KEYS)}')
    source = cfg['replay']
    phases = expand_replays(_run_task(source)[1].get('phases'), at)
    names = [p['name'] for p in phases]
    if not names:
      raise config_lib.ConfigError(
          f'{at}.replay={source!r}: that run has no phases to replay')
    until = cfg.get('until', names[-1])
    if until not in names:
      raise config_lib.ConfigError(
          f'{at}.until={config_lib.show(until)}: not a phase of {source}; '
          f'valid: {names}')
    for phase in phases[:names.index(until) + 1]:
      phase = dict(phase)
      frozen = phase.get('frozen') or []
      frozen = [frozen] if isinstance(frozen, str) else list(frozen)
      if phase.get('search', True):   # the stunt's own searched policy
        frozen.append(source)
      out.append(dict(phase, search=False, frozen=frozen, reward=[]))
  return out


def parse(cfgs: Sequence[Mapping[str, Any]], searched: Sequence[str],
          where: str) -> List[PhaseSpec]:
  """Checks `task.phases` at config time.

  Args:
    cfgs: The phase configs.
    searched: The task's actions (driven by the searched policy).
    where: Config path for messages.

  Raises:
    ConfigError: naming the phase and key that are wrong and what is valid.
  """
  out, seen = [], set()
  for k, cfg in enumerate(expand_replays(cfgs, where)):
    at = f'{where}[{k}]'
    spec = config_lib.from_mapping(PhaseSpec, cfg, at)
    at = f'{where}.{spec.name}'
    if spec.name in seen:
      raise config_lib.ConfigError(f'{at}: phase names must be unique')
    seen.add(spec.name)
    if isinstance(spec.frozen, str):
      spec.frozen = [spec.frozen]
    driven = {n: 'the searched policy' for n in searched} if spec.search else {}
    for source in spec.frozen:
      for name in load_frozen(source).actions:
        if name in driven:
          raise config_lib.ConfigError(
              f'{at}: action {name!r} is driven by both {driven[name]} and '
              f'frozen {source!r}; one source per action')
        driven[name] = f'frozen {source!r}'
    actions_lib.lookup(list(spec.hold), f'{at}.hold')
    for name, value in dict(spec.hold).items():
      if name in driven:
        raise config_lib.ConfigError(
            f'{at}.hold.{name}: already driven by {driven[name]}')
      if not isinstance(value, (int, float)) or not -1 <= value <= 1:
        raise config_lib.ConfigError(
            f'{at}.hold.{name}={config_lib.show(value)}: must be a '
            'normalized action value in [-1, 1]')
    unknown = sorted(set(spec.start) - set(START_KEYS))
    if unknown:
      raise config_lib.ConfigError(
          f'{at}.start: unknown key(s) {unknown}; valid: {list(START_KEYS)}')
    for key in ('pelvis', 'torso'):
      if key in spec.start:
        try:
          actions_lib.three_floats(f'{at}.start.{key}', spec.start[key])
        except ValueError as e:
          raise config_lib.ConfigError(str(e)) from None
    unknown = sorted(set(spec.end) - set(END_KEYS))
    if unknown:
      raise config_lib.ConfigError(
          f'{at}.end: unknown key(s) {unknown}; valid: {list(END_KEYS)}')
    if 'signal' in spec.end and ('above' in spec.end) == (
        'below' in spec.end):
      raise config_lib.ConfigError(
          f'{at}.end: a signal needs exactly one of above: or below:')
    if 'time' in spec.end:
      config_lib.check_positive(f'{at}.end.time', spec.end['time'])
    out.append(spec)
  return out


def actions_of(phases: Sequence[PhaseSpec]) -> List[str]:
  """The actions the phases drive besides the searched ones."""
  names = []
  for p in phases:
    for source in p.frozen:
      names += load_frozen(source).actions
    names += list(p.hold)
  return list(dict.fromkeys(names))


def states_of(phases: Sequence[PhaseSpec]) -> List[str]:
  """The states the frozen policies read and the phase ends watch."""
  names = []
  for p in phases:
    for source in p.frozen:
      names += [s.name for s in load_frozen(source).states]
    signal = p.end.get('signal')
    if signal in states_lib.STATES:
      names.append(signal)
  return list(dict.fromkeys(names))


def outcome_signals(phases: Sequence[PhaseSpec]) -> List[str]:
  """The stunt outcomes the phase ends watch (the states they watch are
  measured every step; an outcome may need a terrain feature)."""
  return [p.end['signal'] for p in phases
          if 'signal' in p.end and p.end['signal'] not in states_lib.STATES]


def ended(spec: PhaseSpec, elapsed: float, signals: Mapping[str, float]
          ) -> bool:
  """Whether `spec`'s end condition holds after `elapsed` s in the phase."""
  end = spec.end
  if 'time' in end and elapsed >= end['time'] - 1e-9:
    return True
  if 'signal' in end:
    value = signals[end['signal']]
    if 'above' in end:
      return value > end['above']
    return value < end['below']
  return False


def apply_start(spec: PhaseSpec, targets: actions_lib.Targets,
                nominal_speed: float, physics) -> None:
  """Sets the rider targets (and the chain) a phase starts with."""
  for key, value in dict(spec.start).items():
    if key == 'chain':
      physics.set_chain(bool(value))
    elif key in ('pelvis', 'torso'):
      setattr(targets, key, actions_lib.three_floats(key, value))
    elif key == 'wheel_speed' and value == 'nominal':
      targets.wheel_speed = nominal_speed
    else:
      setattr(targets, key, value)
