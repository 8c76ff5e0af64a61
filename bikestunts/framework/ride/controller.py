"""The interactive ride: high-level commands drive the learned policies.

A person (bikestunts-ride) or a script (a course) gives only what the
paper's joystick gave: the desired handlebar angle, the desired speed, and
when to start a stunt. The zoo's `balance_steer` policy balances and steers
between stunts; a stunt is a zoo policy of a phased task, run from the
ride as it is (`BikeTask.continue_ride`) and handing back to the balance
policy when its last phase ends. Each control step is the step the search
and `bikestunts-eval` run (`BikeTask.before_step`, the physics substeps,
`after_step`).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Dict, List, Optional, Tuple, Union

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.sim import names as names_lib
from bikestunts.policies import base as policy_base
from bikestunts.policies import zoo
from bikestunts.tasks import base as task_lib
from bikestunts.tasks import outcomes as outcomes_lib
from bikestunts.tasks import phases as phases_lib
from bikestunts.tasks import rollout

BALANCE = 'balance_steer'
HANDLEBAR_LIMIT = 0.3       # rad: the commanded angles balance_steer learned (±0.2)
SPEED_LIMITS = (2.0, 6.0)   # m/s: the desired speeds offered
GUST_FORCE = 120.0          # N, sideways on the rider's torso and the frame
GUST_DURATION = 1.0         # s
# A first phase that ends on the terrain feature ahead is the approach: on
# a terrain with that feature a key press arms the stunt (the approach
# rides on to the distance the stunt was learned from, which no key press
# can hit to the centimetre); elsewhere the approach (with its start
# settings, e.g. the bunny hop's coasting) lasts APPROACH_S: the rider
# settles from pedalling into the stunt's pose first (the bunny hop from the
# ride, before LEVEL_CRANKS_RAD: 36 of 40 start times landed with 2 s, 31
# with 1 s).
_APPROACH_SIGNALS = ('feature_distance_m', 'feature_time_s')
_FEATURE_OF_TERRAIN = {'curb': 'curb', 'obstacle': 'obstacle',
                       'stairs': 'steps'}
APPROACH_S = 2.0
# Every stunt was learned from episodes that start with the cranks level
# (crank angle 0); the ride starts one when the cranks next come level
# (within this many rad, either foot forward), at most half a crank turn
# after the key. Measured on the BMX: the bunny hop from the ride (seeds 0
# and 2, keys at 1-4 s every 0.05 s) fell in 14 of the 18 cases begun
# 14-32 deg before level and landed in the other 102; at level cranks all
# 120 land. course=chain_bmx went from 15 to 20 of 20 seeds, its
# endo-recover variant from 19 to 20 (tests/test_ride.py, test_course.py).
LEVEL_CRANKS_RAD = 0.15
LEVEL_CRANKS_WAIT_S = 1.0   # then it begins anyway (cranks that do not turn)


@dataclasses.dataclass
class Stunt:
  """A zoo stunt the ride can start.

  Attributes:
    name: Its zoo (task) name.
    task: Its task, bound to the ride's physics when first run.
    policy: Its searched policy.
    speeds: (low, high) speeds it was trained from, m/s.
    approach: The approach's end {signal, below} when the stunt is armed
      (phase 0 ends on the feature ahead), else None.
  """
  name: str
  task: task_lib.BikeTask
  policy: policy_base.Policy
  speeds: Tuple[float, float]
  approach: Optional[dict] = None


def available_stunts(bike: str) -> List[str]:
  """The zoo stunts (tasks with phases) trained on this cycle."""
  out = []
  for name in zoo.names():
    run = zoo.run_config(name)
    if run['task'].get('phases') and run['bike']['name'] == bike:
      out.append(name)
  return out


class Ride:
  """The balance policy and the zoo stunts on one scene.

  Args:
    bike: Name of a conf/bike config.
    terrain: Name of a conf/terrain config, or a terrain config.
    seed: Draws the start (speed, lean) as the balance task draws it.
    stunts: Zoo stunts to offer (default: every one trained on this bike
      whose phases the terrain can end).
  """

  def __init__(self, bike: str = 'road', terrain: Union[str, dict] = 'flat',
               seed: int = 0, stunts: Optional[List[str]] = None):
    cfg = zoo.run_config(BALANCE)
    cfg['bike'] = config_lib.load_config('bike', bike)
    cfg['terrain'] = (config_lib.load_config('terrain', terrain)
                      if isinstance(terrain, str) else dict(terrain))
    self.task, self.physics = rollout.build(cfg, decorate=True)
    self.task.report_outcomes = True   # distances to the terrain ahead
    self.policy = policy_base.load(zoo.path(BALANCE))
    self.stunts: Dict[str, Stunt] = {}
    self.unavailable: Dict[str, str] = {}
    for name in (available_stunts(bike) if stunts is None else stunts):
      self._add_stunt(name)
    body = self.physics.model.jnt_bodyid[self.physics.root_joint_id()]
    torso = self.physics.model.name2id(names_lib.RIDER_PREFIX + 'torso',
                                       'body')
    self._gust_bodies = (int(body), int(torso))
    self.reset(seed)

  def _add_stunt(self, name: str) -> None:
    if name not in zoo.names():
      self.unavailable[name] = 'not in the zoo'
      return
    run = zoo.run_config(name)
    if run['bike']['name'] != self.physics.scene.bike.name:
      self.unavailable[name] = f"learned on the {run['bike']['name']}"
      return
    spec = task_lib.TaskSpec.from_config(run['task'])
    arena = self.physics.scene.arena.features
    features = outcomes_lib.names(arena)
    approach = None
    first = spec.phases[0].end if spec.phases else {}
    if first.get('signal') in _APPROACH_SIGNALS:
      # Armed against the kind of feature it was learned on (the bunny
      # hop's obstacle, not a curb that happens to be ahead).
      own = _FEATURE_OF_TERRAIN.get(run['terrain']['kind'])
      if own in arena:
        approach = dict(first)
      else:
        spec.phases = [dataclasses.replace(spec.phases[0],
                                           end={'time': APPROACH_S}),
                       *spec.phases[1:]]
    task = task_lib.BikeTask(spec)
    missing = [s for s in phases_lib.outcome_signals(spec.phases)
               if s not in features]
    if missing:
      self.unavailable[name] = (f'needs terrain with {missing} (this '
                                'terrain has none)')
      return
    init = spec.initial
    self.stunts[name] = Stunt(
        name, task, policy_base.load(zoo.path(name)),
        (init.speed - 2 * init.speed_noise, init.speed + 2 * init.speed_noise),
        approach)

  # ---- commands -------------------------------------------------------------
  def reset(self, seed: int = 0) -> None:
    """A new start: the balance policy rides, commands at their defaults."""
    self.task._random = np.random.RandomState(seed)  # pylint: disable=protected-access
    self.task.initialize_episode(self.physics)
    self.active = self.task
    self.active_policy = self.policy
    self.stunt: Optional[str] = None
    self.queued: Optional[str] = None   # started when the cranks come level
    self._queued_at = 0.0
    self.handlebar = 0.0
    self.speed = float(self.task.spec.initial.speed)
    self.task.set_command('handlebar', 0.0)
    self.task.targets.wheel_speed = self.speed
    self.time = 0.0
    self.fallen = False
    self.message = 'riding'
    self.performed: List[str] = []   # stunts that ended all phases upright
    self.outcomes: Dict[str, Dict[str, float]] = {}  # each one's last run
    self._gust_until = -1.0
    self._gust_sign = 1.0

  def use_balance(self, source: str) -> None:
    """Rides on with another balance policy between stunts (`zoo:stairs`
    down a flight of stairs): one trained on the balance task's states and
    actions, its commands set as they are now.

    Raises:
      ConfigError: if `source` reads other states or drives other actions.
    """
    frozen = phases_lib.load_frozen(source)
    names = [s.name for s in frozen.states]
    if (names != list(self.task.spec.states)
        or list(frozen.actions) != list(self.task.spec.actions)):
      raise config_lib.ConfigError(
          f'balance policy {source!r} reads {names} and drives '
          f'{list(frozen.actions)}; the ride needs '
          f'{list(self.task.spec.states)} and {list(self.task.spec.actions)}')
    self.policy = frozen.policy
    if hasattr(self.policy, 'reset'):
      self.policy.reset()
    if self.stunt is None:
      self.active_policy = self.policy

  def steer(self, delta: float) -> None:
    """Changes the desired handlebar angle by `delta` rad."""
    self.handlebar = float(np.clip(self.handlebar + delta, -HANDLEBAR_LIMIT,
                                   HANDLEBAR_LIMIT))
    self.task.set_command('handlebar', self.handlebar)

  def set_handlebar(self, angle: float) -> None:
    """Sets the desired handlebar angle, rad."""
    self.steer(angle - self.handlebar)

  def change_speed(self, delta: float) -> None:
    """Changes the desired speed by `delta` m/s (the rider pedals to it)."""
    self.speed = float(np.clip(self.speed + delta, *SPEED_LIMITS))
    if self.stunt is None:
      self.task.targets.wheel_speed = self.speed

  def set_speed(self, speed: float) -> None:
    """Sets the desired speed, m/s (within SPEED_LIMITS)."""
    self.change_speed(speed - self.speed)

  def gust(self, direction: float = 1.0) -> None:
    """A sideways gust on the rider and the bike for GUST_DURATION s,
    toward +y (the rider's left) or, with a negative `direction`, -y."""
    self._gust_until = self.time + GUST_DURATION
    self._gust_sign = 1.0 if direction >= 0 else -1.0
    self.message = 'gust'

  def start_stunt(self, name: str) -> Tuple[bool, str]:
    """Starts a stunt if its start conditions hold.

    Returns:
      (started, message): the message says why not (riding speed, a wheel
      up, another stunt running, not available here).
    """
    if name not in self.stunts:
      why = self.unavailable.get(name, 'not in the zoo for this cycle')
      return self._say(False, f'{name}: {why}')
    if self.fallen:
      return self._say(False, f'{name}: fallen (reset first)')
    if self.stunt is not None:
      return self._say(False, f'{name}: {self.stunt} is running')
    if self.queued is not None:
      return self._say(False, f'{name}: {self.queued} waits for level '
                              'cranks')
    stunt = self.stunts[name]
    speed = self.physics.forward_speed()
    low, high = stunt.speeds
    if not low <= speed <= high:
      return self._say(False, f'{name}: needs {low:.1f}-{high:.1f} m/s '
                              f'(now {speed:.1f})')
    heights = [self.physics.tire_height(w) for w in ('rear_wheel',
                                                     'front_wheel')]
    if max(heights) >= outcomes_lib.UP:
      return self._say(False, f'{name}: needs both wheels down')
    roll, yaw_rate = self.physics.roll(), self.physics.yaw_rate()
    if not outcomes_lib.calm(roll, yaw_rate):
      return self._say(False, f'{name}: needs the bike upright and going '
                              f'straight (leaning {math.degrees(roll):.0f} '
                              f'deg, turning {math.degrees(yaw_rate):.0f} '
                              'deg/s)')
    if stunt.approach is not None:
      ahead = self.task.outcomes.values.get(stunt.approach['signal'], 0.0)
      if not ahead > stunt.approach['below']:
        return self._say(False, f'{name}: no {stunt.approach["signal"][:-2]}'
                                f' ahead beyond {stunt.approach["below"]:g}')
    if not self.cranks_level():
      self.queued, self._queued_at = name, self.time
      return self._say(True, f'{name}: at level cranks')
    return self._begin(stunt)

  def cranks_level(self) -> bool:
    """Whether the cranks are level (LEVEL_CRANKS_RAD), either foot
    forward; True for a cycle without cranks."""
    if not self.physics.has_joint('crank'):
      return True
    off = math.remainder(self.physics.crank_angle(), math.pi)
    return abs(off) <= LEVEL_CRANKS_RAD

  def _begin(self, stunt: Stunt) -> Tuple[bool, str]:
    stunt.task.continue_ride(self.physics, self.task.targets,
                             self.task.control)
    if hasattr(stunt.policy, 'reset'):
      stunt.policy.reset()
    self.active, self.active_policy = stunt.task, stunt.policy
    self.stunt, self.queued = stunt.name, None
    return self._say(True, f'{stunt.name}!' if stunt.approach is None
                     else f'{stunt.name}: armed')

  def _say(self, ok: bool, message: str) -> Tuple[bool, str]:
    self.message = message
    return ok, message

  # ---- stepping -------------------------------------------------------------
  def step(self) -> None:
    """One control step of the active task (nothing once fallen)."""
    if self.fallen:
      self.time += self.task.spec.control_dt   # the clock runs on
      return
    if self.queued is not None and (
        self.cranks_level()
        or self.time - self._queued_at >= LEVEL_CRANKS_WAIT_S):
      self._begin(self.stunts[self.queued])
    task = self.active
    xfrc = self.physics.raw_data.xfrc_applied
    force = GUST_FORCE if self.time < self._gust_until else 0.0
    for body in self._gust_bodies:
      xfrc[body, 1] = force * 0.5 * self._gust_sign
    rollout.control_step(task, self.physics, self.active_policy)
    self.time += task.spec.control_dt
    if task.fallen or task.diverged:
      self.fallen, self.queued = True, None
      self.message = 'fell' if task.fallen else 'simulation diverged'
      return
    if self.stunt is not None and task.done:
      self.performed.append(self.stunt)
      self.outcomes[self.stunt] = dict(task.outcomes.values)
      self.message = f'{self.stunt} done'
      self.stunt = None
      self.task.continue_ride(self.physics, self.task.targets,
                              self.task.control)
      self.task.set_command('handlebar', self.handlebar)
      self.task.targets.wheel_speed = self.speed
      # A stunt that coasted (the bunny hop) leaves the chain off: without
      # it the rider cannot pedal to the next stunt's speed.
      if self.physics.has_chain() and not self.physics.chain_engaged():
        self.physics.set_chain(True)
      self.active, self.active_policy = self.task, self.policy

  def status(self) -> Dict[str, float]:
    """What the screen shows and a course logs."""
    return dict(time=self.time, speed=self.physics.forward_speed(),
                desired_speed=self.speed, handlebar=self.handlebar,
                heading_deg=math.degrees(self.physics.yaw()),
                yaw_rate=self.physics.yaw_rate(),
                stunt=self.stunt or '', fallen=self.fallen,
                message=self.message, performed=list(self.performed))
