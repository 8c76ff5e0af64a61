"""Stunt outcomes: what an episode did, measured every control step.

`Outcomes.update` runs in `BikeTask.after_step`; its values are what a
task's `success:` rule (`at_least`, `at_most`), its `final_reward` and its
phase ends (`end: {signal: ...}`) are written in, and what
`bikestunts-eval` reports. Heights are above the terrain directly below each
tire (`BikePhysics.tire_height`); a tire is *up* at 2 cm or more.

| outcome | meaning |
|---|---|
| upright_s | time before a fall (the whole episode if none), s |
| front_up_s, rear_up_s | longest continuous time with that tire up and the other tire on the ground, s |
| both_up_s | longest continuous time with both tires up and off the ground, s |
| front_lifted_s | longest continuous time with the front tire up, whatever the rear tire does (a back hop's hops do not break it), s |
| rear_hops | most take-offs of the rear tire (from the ground to up, out of contact) within one front_lifted run: a back hop's hops |
| max_front_height_m, max_rear_height_m | highest tire height, m |
| max_clearance_m | highest min(front, rear) height with both tires up, m |
| heading_change_deg | largest |yaw change| from the start, deg |
| rear_up_turn_deg | largest |yaw change| within one rear-up run (a pivot), deg |
| distance_m | horizontal distance of the frame from its start, m |
| backward_m | farthest the frame has been behind its start, along the start heading (a unicycle pedalling backward to start), m |
| after_landing_s | time upright since both tires came down after the last tire-up run of 0.1 s or more (0 if none), s |
| settled_s | time, up to now, that the cycle has been settled: upright, every tire on the ground, lean at most 0.1 rad, yaw rate at most 0.3 rad/s (0 when it is not): ready for the next stunt, s |
| phases_completed | phases of the task that ended upright (0 without phases) |
| front_climbed, curb_climbed | the front tire / both tires on top of the curb (0 or 1; curb terrain) |
| after_climb_s | time upright since both tires were on the curb, s |
| obstacle_touched | anything of the cycle or rider touched the obstacle (0 or 1; obstacle terrain) |
| obstacle_passed | both hubs beyond the obstacle (0 or 1) |
| feature_distance_m | front hub's distance to the next curb face, obstacle centre or first drop ahead (along x; negative once past the last), m |
| feature_time_s | feature_distance_m over the forward speed (at least 0.1 m/s): when the front hub gets there at this speed, s |
| steps_descended | drops of the stairs that both hubs have passed upright (riding back beside them does not undo it) |
| after_stairs_s | time upright since both hubs passed the last drop, s |
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict, Mapping, Sequence

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.sim import names as names_lib
from bikestunts.tasks import states as states_lib

UP = 0.02          # m: a tire at this height or more is up
LANDING_MIN = 0.1  # s: a tire-up run this long ends in a landing
SETTLED_ROLL = 0.1       # rad: settled (`settled_s`) at most this lean
SETTLED_YAW_RATE = 0.3   # rad/s: and at most this turning rate

COMMON = ('upright_s', 'front_up_s', 'rear_up_s', 'both_up_s',
          'front_lifted_s', 'rear_hops',
          'max_front_height_m', 'max_rear_height_m', 'max_clearance_m',
          'heading_change_deg', 'rear_up_turn_deg', 'distance_m', 'backward_m',
          'after_landing_s', 'settled_s', 'phases_completed')
_AHEAD = ('feature_distance_m', 'feature_time_s')
BY_FEATURE = {
    'curb': ('front_climbed', 'curb_climbed', 'after_climb_s', *_AHEAD),
    'obstacle': ('obstacle_touched', 'obstacle_passed', *_AHEAD),
    'steps': ('steps_descended', 'after_stairs_s', *_AHEAD),
}
ALL = COMMON + tuple(dict.fromkeys(n for v in BY_FEATURE.values() for n in v))


def names(features: Mapping[str, Any]) -> tuple:
  """The outcomes measured on a terrain with these features."""
  out = list(COMMON)
  for feature in features:
    out += [n for n in BY_FEATURE.get(feature, ()) if n not in out]
  return tuple(out)


def calm(roll: float, yaw_rate: float) -> bool:
  """Lean and turning rate small enough to count as settled (rad, rad/s)."""
  return abs(roll) <= SETTLED_ROLL and abs(yaw_rate) <= SETTLED_YAW_RATE


def check_names(used: Sequence[str], available: Sequence[str],
                where: str) -> None:
  """Raises ConfigError for an outcome that is unknown or not measured on
  this terrain."""
  for name in used:
    if name not in available:
      kind = 'unknown outcome' if name not in ALL else (
          'an outcome this terrain does not have')
      raise config_lib.ConfigError(
          f'{where}.{name}: {kind}; valid here: {sorted(available)}')


@dataclasses.dataclass
class Sample:
  """What one control step's outcomes are built from (by wheel name)."""
  height: Dict[str, float]
  contact: Dict[str, bool]
  hub_x: Dict[str, float]
  bottom_z: Dict[str, float]
  yaw: float
  xy: Any
  touched_obstacle: bool = False
  speed: float = 0.0
  roll: float = 0.0
  yaw_rate: float = 0.0


class Outcomes:
  """Per-episode outcome accumulator over one scene's physics."""

  def __init__(self, physics, dt: float):
    self.dt = dt
    features = physics.scene.arena.features
    self.features = features
    self.names = names(features)
    model = physics.model
    self._two_wheels = physics.has_joint('front_wheel')
    self._wheels = (('rear_wheel', 'front_wheel') if self._two_wheels
                    else ('rear_wheel',))
    self._tire = {w: model.name2id(names_lib.BIKE_PREFIX + w + '_tire', 'geom')
                  for w in self._wheels}
    self._hub = {w: model.name2id(names_lib.BIKE_PREFIX + w, 'body')
                 for w in self._wheels}
    self._world = tuple((np.asarray(model.geom_bodyid) == 0).tolist())
    self._tire_wheel = {g: w for w, g in self._tire.items()}
    self._frame = model.name2id(names_lib.BIKE_PREFIX + 'frame', 'body')
    self._need_bottom = 'curb' in features
    obstacle = features.get('obstacle')
    self._obstacle = (model.name2id(obstacle['geom'], 'geom')
                      if obstacle else -1)

  # ---- episode -------------------------------------------------------------
  def reset(self, physics) -> None:
    """Starts a new episode from the current state."""
    self.start(self.measure(physics))

  def start(self, first: 'Sample') -> None:
    """Starts a new episode whose first step measured `first`."""
    self.values: Dict[str, float] = {n: 0.0 for n in self.names}
    self._yaw = first.yaw
    self._unwrapped = 0.0
    self._xy0 = first.xy
    self._ahead0 = (math.cos(first.yaw), math.sin(first.yaw))
    self._runs = {'front': 0, 'rear': 0, 'both': 0, 'lifted': 0}
    self._hops, self._rear_down = 0, True
    self._turn0 = None
    self._was_up = False
    self._landed_at = None
    self._climbed_at = None
    self._descended_at = None
    self.last = first

  def measure(self, physics, contacts=None, context=None) -> 'Sample':
    """The instantaneous quantities the outcomes are built from.

    Args:
      physics: The scene's physics.
      contacts: The (geom1, geom2) pairs of the active contacts, if the
        caller already listed them this step (`BikeTask.after_step` does).
      context: The episode's `states.Context`, if the states were measured
        this step: tire heights go through its step cache (made once).
    """
    d = physics.raw_data
    if contacts is None:
      contacts = physics.contact_geoms()
    contact = dict.fromkeys(self._wheels, False)
    touched = False
    tires, world, obstacle = self._tire_wheel, self._world, self._obstacle
    for g1, g2 in contacts:
      if g1 in tires and world[g2]:
        contact[tires[g1]] = True
      if g2 in tires and world[g1]:
        contact[tires[g2]] = True
      if (g2 == obstacle and not world[g1]) or (g1 == obstacle
                                                and not world[g2]):
        touched = True
    x, y, _ = d.xpos[self._frame].tolist()
    return Sample(
        height={w: states_lib.tire_height(physics, w, context)
                for w in self._wheels},
        contact=contact,
        hub_x={w: float(d.xpos[self._hub[w], 0]) for w in self._wheels},
        bottom_z=({w: physics.tire_bottom(w)[2] for w in self._wheels}
                  if self._need_bottom else {}),
        yaw=physics.yaw(), xy=(x, y), touched_obstacle=touched,
        speed=physics.forward_speed(), roll=physics.roll(),
        yaw_rate=physics.yaw_rate())

  def update(self, physics, time: float, upright: bool,
             contacts=None, context=None) -> None:
    """Adds one control step; `upright` is False on the step of a fall
    (`contacts`, `context`: as in `measure`)."""
    self.add(self.measure(physics, contacts, context), time, upright)

  def add(self, m: 'Sample', time: float, upright: bool) -> None:
    """Adds one control step's sample (what `update` measured)."""
    self.last = m
    v = self.values
    if upright:
      v['upright_s'] = time
    self._unwrapped += math.remainder(m.yaw - self._yaw, 2 * math.pi)
    self._yaw = m.yaw
    v['heading_change_deg'] = max(v['heading_change_deg'],
                                  abs(math.degrees(self._unwrapped)))
    dx, dy = m.xy[0] - self._xy0[0], m.xy[1] - self._xy0[1]
    v['distance_m'] = math.hypot(dx, dy)
    v['backward_m'] = max(v['backward_m'],
                          -(dx * self._ahead0[0] + dy * self._ahead0[1]))
    hr = m.height['rear_wheel']
    v['max_rear_height_m'] = max(v['max_rear_height_m'], hr)
    if self._two_wheels:
      hf = m.height['front_wheel']
      v['max_front_height_m'] = max(v['max_front_height_m'], hf)
      front_up, rear_up = hf >= UP, hr >= UP
      both = front_up and rear_up and not any(m.contact.values())
      if both:
        v['max_clearance_m'] = max(v['max_clearance_m'], min(hf, hr))
      self._run('front', front_up and m.contact['rear_wheel'], 'front_up_s')
      self._run('rear', rear_up and m.contact['front_wheel'], 'rear_up_s')
      self._run('both', both, 'both_up_s')
      self._run('lifted', front_up, 'front_lifted_s', landing=False)
      self._count_hops(front_up, rear_up and not m.contact['rear_wheel'],
                       m.contact['rear_wheel'])
      if self._runs['rear'] == 1:
        self._turn0 = self._unwrapped
      if self._runs['rear']:
        v['rear_up_turn_deg'] = max(v['rear_up_turn_deg'], abs(
            math.degrees(self._unwrapped - self._turn0)))
      if all(m.contact.values()) and not front_up and not rear_up:
        if self._was_up:
          self._landed_at = time
        self._was_up = False
    if self._landed_at is not None and upright:
      v['after_landing_s'] = time - self._landed_at
    settled = upright and all(m.contact.values()) and calm(m.roll,
                                                           m.yaw_rate)
    v['settled_s'] = v['settled_s'] + self.dt if settled else 0.0
    self._features(m, time, upright)

  def _run(self, key: str, on: bool, name: str, landing: bool = True) -> None:
    """Extends or ends run `key`; a run of `landing` kind that lasts
    LANDING_MIN makes the next all-down step a landing."""
    self._runs[key] = self._runs[key] + 1 if on else 0
    length = self._runs[key] * self.dt
    self.values[name] = max(self.values[name], length)
    if landing and length >= LANDING_MIN - 1e-9:
      self._was_up = True

  def _count_hops(self, front_up: bool, rear_off: bool,
                  rear_contact: bool) -> None:
    """Counts the rear tire's take-offs within the front tire's run up."""
    if not front_up:
      self._hops = 0
    elif rear_off and self._rear_down:
      self._hops += 1
      self.values['rear_hops'] = max(self.values['rear_hops'], self._hops)
    if rear_off:
      self._rear_down = False
    elif rear_contact:
      self._rear_down = True

  def _features(self, m: 'Sample', time: float, upright: bool) -> None:
    v = self.values
    front = 'front_wheel' if self._two_wheels else 'rear_wheel'
    curb = self.features.get('curb')
    if curb:
      on = {w: m.hub_x[w] > curb['x'] + 0.05
            and m.bottom_z[w] > curb['height'] - 0.03 for w in self._wheels}
      if on[front] and upright:
        v['front_climbed'] = 1.0
      if all(on.values()) and upright and self._climbed_at is None:
        self._climbed_at = time
        v['curb_climbed'] = 1.0
      if self._climbed_at is not None and upright:
        v['after_climb_s'] = time - self._climbed_at
    obstacle = self.features.get('obstacle')
    if obstacle:
      if m.touched_obstacle:
        v['obstacle_touched'] = 1.0
      if upright and min(m.hub_x.values()) > obstacle['x']:
        v['obstacle_passed'] = 1.0
    steps = self.features.get('steps')
    if steps and upright:
      rear = min(m.hub_x.values())
      v['steps_descended'] = max(v['steps_descended'], float(
          sum(rear > e for e in steps['edges'])))   # riding back beside
      if self._descended_at is None and rear > steps['edges'][-1]:
        self._descended_at = time
      if self._descended_at is not None:
        v['after_stairs_s'] = time - self._descended_at
    # The next feature ahead of the front hub (the last one once all are
    # passed: then negative).
    ahead = sorted(x for x in (steps['edges'][0] if steps else None,
                               (curb or {}).get('x'),
                               (obstacle or {}).get('x')) if x is not None)
    if ahead:
      hub = m.hub_x[front]
      x0 = next((x for x in ahead if x > hub), ahead[-1])
      v['feature_distance_m'] = x0 - hub
      v['feature_time_s'] = v['feature_distance_m'] / max(m.speed, 0.1)

  def signals(self) -> Dict[str, float]:
    """The current values (for phase ends and final rewards)."""
    return self.values


# ---- final reward: terms on the outcomes, paid once at the episode's end ----


def parse_final(entries: Sequence[Mapping[str, Any]], where: str) -> list:
  """Checks `task.final_reward` entries: {outcome, scale, offset, cap}."""
  out = []
  for k, entry in enumerate(entries or ()):
    if not hasattr(entry, 'get') or 'outcome' not in entry:
      raise config_lib.ConfigError(
          f'{where}[{k}]={config_lib.show(entry)}: must be a mapping with '
          "'outcome' and optionally 'scale', 'offset', 'cap'")
    unknown = sorted(set(entry) - {'outcome', 'scale', 'offset', 'cap'})
    if unknown:
      raise config_lib.ConfigError(
          f'{where}[{k}]: unknown key(s) {unknown}; valid: '
          "['cap', 'offset', 'outcome', 'scale']")
    if entry['outcome'] not in ALL:
      raise config_lib.ConfigError(
          f"{where}[{k}].outcome={config_lib.show(entry['outcome'])}: "
          f'unknown outcome; valid: {sorted(ALL)}')
    cap = entry.get('cap')
    out.append(dict(outcome=entry['outcome'],
                    scale=float(entry.get('scale', 1.0)),
                    offset=float(entry.get('offset', 0.0)),
                    cap=math.inf if cap is None else float(cap)))
  return out


def final_value(term: Mapping[str, Any], values: Mapping[str, float]
                ) -> float:
  """scale · min(max(outcome − offset, 0), cap)."""
  x = values[term['outcome']] - term['offset']
  return term['scale'] * min(max(x, 0.0), term['cap'])
