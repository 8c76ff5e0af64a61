"""A stunt course: the ride driven by a script instead of keys.

A course (conf/course/<name>.yaml) names a cycle, a terrain (a `course`
terrain: run-up, curb, stairs, a route to a goal) and the commands a person
would give, each fired once when the bike's frame passes an x position:

```yaml
bike: road
terrain: {kind: course, curb_x: 8.0, stairs_x: 24.0, path: [...], goal: [...]}
speed: 3.0                     # desired speed at the start, m/s
events:
  - {x: 2.0, stunt: curb}      # armed: the lift starts where it was learned
  - {x: 15.0, gust: 1.0}       # a crosswind gust (seeded side)
  - {x: 20.0, balance: zoo:stairs, speed: 3.5}
  - {x: 30.0, balance: zoo:balance_steer}
stills: [7.0, 15.5, 25.0, 40.0]  # x positions of the still strip's frames
```

Between stunts a path follower (pure pursuit) sets the desired handlebar
angle toward the route; the ride's balance policy does the balancing and
the actual steering. The seed draws the start (as the balance task does),
the gust's side and its place (± `gust_jitter_m`). A run ends at the goal,
at a fall, or at `time_limit_s`.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict, List, Mapping, Sequence

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.ride import controller as controller_lib

STEER_LIMIT = 0.2   # rad: the handlebar commands balance_steer learned
EVENT_KEYS = ('x', 'stunt', 'gust', 'balance', 'speed')
COURSE_KEYS = ('name', 'bike', 'terrain', 'speed', 'events', 'stills',
               'lookahead_m', 'steer_gain', 'time_limit_s', 'gust_jitter_m')


@dataclasses.dataclass
class Course:
  """A parsed course (see the module docstring)."""
  name: str
  bike: str
  terrain: Dict[str, Any]
  speed: float
  events: List[Dict[str, Any]]
  stills: Sequence[float] = ()
  lookahead_m: float = 5.0
  steer_gain: float = 0.25
  time_limit_s: float = 60.0
  gust_jitter_m: float = 2.0

  @classmethod
  def from_config(cls, cfg: Mapping[str, Any], where: str = 'course'
                  ) -> 'Course':
    """Checks a course config.

    Raises:
      ConfigError: naming the bad key or value and what is valid.
    """
    unknown = sorted(set(cfg) - set(COURSE_KEYS))
    if unknown:
      raise config_lib.ConfigError(f'{where}: unknown key(s) {unknown}; '
                                   f'valid: {list(COURSE_KEYS)}')
    terrain = cfg.get('terrain')
    if isinstance(terrain, str):   # a conf/terrain config
      terrain = config_lib.load_config('terrain', terrain)
    if not isinstance(terrain, Mapping) or terrain.get('kind') != 'course':
      raise config_lib.ConfigError(
          f'{where}.terrain: must be a terrain of kind course (got '
          f'{config_lib.show(terrain)})')
    config_lib.load_config('bike', cfg.get('bike', 'road'))
    events = []
    for k, event in enumerate(cfg.get('events') or []):
      at = f'{where}.events[{k}]'
      if not isinstance(event, Mapping) or 'x' not in event:
        raise config_lib.ConfigError(f'{at}: must be a mapping with an x '
                                     f'and any of {list(EVENT_KEYS[1:])}')
      bad = sorted(set(event) - set(EVENT_KEYS))
      if bad:
        raise config_lib.ConfigError(f'{at}: unknown key(s) {bad}; valid: '
                                     f'{list(EVENT_KEYS)}')
      config_lib.check_number(f'{at}.x', event['x'])
      if 'speed' in event:
        config_lib.check_positive(f'{at}.speed', event['speed'])
      events.append(dict(event))
    course = cls(name=str(cfg.get('name', 'course')),
                 bike=cfg.get('bike', 'road'), terrain=dict(terrain),
                 speed=config_lib.check_positive(f'{where}.speed',
                                                 cfg.get('speed', 4.0)),
                 events=sorted(events, key=lambda e: e['x']),
                 stills=[float(x) for x in cfg.get('stills') or ()])
    for key in ('lookahead_m', 'steer_gain', 'time_limit_s',
                'gust_jitter_m'):
      if key in cfg:
        value = cfg[key]
        setattr(course, key, value if key == 'gust_jitter_m' and value == 0
                else config_lib.check_positive(f'{where}.{key}', value))
    return course


def pursuit(xy: Sequence[float], yaw: float, path: Sequence[Sequence[float]],
            lookahead: float) -> float:
  """Heading error to the point `lookahead` m along the route past its
  nearest point (pure pursuit), rad, positive to the left."""
  p = np.asarray(xy, float)
  pts = np.asarray(path, float)
  best, along, total = np.inf, 0.0, 0.0
  for a, b in zip(pts[:-1], pts[1:]):
    seg = b - a
    length = float(np.hypot(*seg))
    if length < 1e-9:
      continue
    u = float(np.clip(np.dot(p - a, seg) / length ** 2, 0.0, 1.0))
    d = float(np.hypot(*(a + u * seg - p)))
    if d < best:
      best, along = d, total + u * length
    total += length
  target = _point_at(pts, min(along + lookahead, total))
  if total - along < lookahead:   # past the end: aim beyond it, straight on
    end = pts[-1] - pts[-2]
    target = pts[-1] + end / np.hypot(*end) * (lookahead - (total - along))
  heading = math.atan2(target[1] - p[1], target[0] - p[0])
  return math.remainder(heading - yaw, 2 * math.pi)


def _point_at(pts: np.ndarray, s: float) -> np.ndarray:
  for a, b in zip(pts[:-1], pts[1:]):
    length = float(np.hypot(*(b - a)))
    if s <= length:
      return a + (b - a) * (s / max(length, 1e-9))
    s -= length
  return pts[-1]


def stunts_of(course: Course) -> List[str]:
  """The zoo stunts a course's events start."""
  return sorted({e['stunt'] for e in course.events if 'stunt' in e})


class Runner:
  """Runs a course, seed after seed, on one ride (built once).

  Args:
    course: The course.
  """

  def __init__(self, course: Course):
    self.course = course
    self.ride = controller_lib.Ride(course.bike, course.terrain,
                                    stunts=stunts_of(course))
    missing = [s for s in stunts_of(course) if s not in self.ride.stunts]
    if missing:
      raise config_lib.ConfigError(
          f'course {course.name}: stunt(s) {missing} cannot start here: '
          f'{ {s: self.ride.unavailable.get(s) for s in missing} }')
    for event in course.events:   # bad balance policies: now, not mid-run
      if 'balance' in event:
        self.ride.use_balance(event['balance'])
    features = self.ride.physics.scene.arena.features
    self.path, self.goal = features['path'], features['goal']

  def run(self, seed: int, on_step=None) -> Dict[str, Any]:
    """One run from the start drawn with `seed`; returns the result.

    Args:
      seed: Draws the start, the gust's side and place.
      on_step: Optionally called as on_step(ride) after each control step
        (a video recorder).
    """
    course, ride = self.course, self.ride
    ride.use_balance('zoo:' + controller_lib.BALANCE)
    ride.reset(seed)
    ride.set_speed(course.speed)
    rng = np.random.default_rng(seed)
    side = 1.0 if rng.uniform() < 0.5 else -1.0
    shift = rng.uniform(-1.0, 1.0) * course.gust_jitter_m
    pending = [dict(e, x=e['x'] + (shift if 'gust' in e else 0.0))
               for e in course.events]
    log, waiting = [], None
    reached = False
    gx, gy = self.goal['xy']
    while ride.time < course.time_limit_s:
      x, y = ride.physics.frame_position()[:2].tolist()
      while pending and x >= pending[0]['x']:
        event = pending.pop(0)
        if 'speed' in event:
          ride.set_speed(event['speed'])
        if 'balance' in event:
          ride.use_balance(event['balance'])
        if 'gust' in event:   # logged with the side it blew to
          event['gust'] = side * float(event['gust'])
          ride.gust(event['gust'])
        if 'stunt' in event:
          waiting = event['stunt']
        log.append(dict(time=round(ride.time, 2), x=round(x, 2),
                        **{k: v for k, v in event.items() if k != 'x'}))
      if waiting and ride.stunt is None:
        ok, message = ride.start_stunt(waiting)   # retried until it starts
        if ok:
          log.append(dict(time=round(ride.time, 2), x=round(x, 2),
                          started=waiting, message=message))
          waiting = None
      if ride.stunt is None:   # within the angles balance_steer learned
        ride.set_handlebar(float(np.clip(course.steer_gain * pursuit(
            (x, y), ride.physics.yaw(), self.path, course.lookahead_m),
                                         -STEER_LIMIT, STEER_LIMIT)))
      ride.step()
      if on_step is not None:
        on_step(ride)
      if ride.fallen:
        break
      if math.hypot(x - gx, y - gy) <= self.goal['radius']:
        reached = True
        break
    x, y = ride.physics.frame_position()[:2].tolist()
    # The curb as the stunts measured it (the curb lift climbs it); the
    # stairs as the balance task did, since the last stunt handed back.
    measured = dict(
        curb_climbed=max((v.get('curb_climbed', 0.0)
                          for v in ride.outcomes.values()), default=0.0),
        steps_descended=ride.task.outcomes.values.get('steps_descended',
                                                      0.0))
    return dict(course=course.name, seed=seed, reached_goal=reached,
                time_s=round(ride.time, 2), falls=int(ride.fallen),
                message=ride.message, performed=list(ride.performed),
                **measured,
                position=[round(x, 2), round(y, 2)],
                goal_distance_m=round(math.hypot(x - gx, y - gy), 2),
                waiting_for=waiting, events=log)


def load(name: str) -> Course:
  """conf/course/<name>.yaml, checked."""
  return Course.from_config(config_lib.load_config('course', name),
                            f'course={name}')
