"""The 14 actions of Table 2 (Tan et al. 2014), by readable name.

A policy outputs normalized actions in [-1, 1]; each action maps its value
linearly onto its physical range and updates the rider's `Targets`, the
command that persists from one control step to the next. Rate actions
(θ̇, v̇, ẋ ...) integrate a target over the control period; target actions
(x̃, φ̃ ...) set it. Pelvis and torso targets are offsets from the default
riding pose in the bicycle frame.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Any, Callable, Dict, Mapping, Optional, Sequence

from bikestunts.framework.rider import control as rider_control

# Bounds of the integrated targets.
HANDLEBAR_LIMIT = 1.0    # rad
WHEEL_SPEED_LIMIT = (0.0, 12.0)  # m/s
PELVIS_LIMIT = 0.2       # m
TORSO_LIMIT = 0.7        # rad


def three_floats(key: str, value) -> list:
  """A pelvis or torso setting as a list of three floats.

  Raises:
    ValueError: naming `key`, unless `value` is three numbers.
  """
  try:
    floats = [float(v) for v in value]
  except (TypeError, ValueError):
    floats = []
  if len(floats) != 3:
    raise ValueError(f'{key}={value!r}: must be three numbers '
                     '(forward, left, up offsets in m for the pelvis; '
                     'sagittal, coronal, transverse angles in rad for the '
                     'torso)')
  return floats


@dataclasses.dataclass
class Targets:
  """The rider's command as built up by the actions (persists per episode)."""
  handlebar: float = 0.0
  wheel_speed: Optional[float] = None
  front_brake: float = 0.0
  rear_brake: float = 0.0
  # Three floats each, as lists (read and written every control step:
  # Python floats cost less there than numpy's scalars).
  pelvis: list = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
  torso: list = dataclasses.field(default_factory=lambda: [0.0, 0.0, 0.0])
  seated: Optional[bool] = None
  # Lowest wheel-speed target rear_accel/front_accel can reach, m/s (< 0:
  # pedalling backward, e.g. a unicycle's start; task.rider.wheel_speed_min).
  wheel_speed_min: float = WHEEL_SPEED_LIMIT[0]

  def command(self) -> rider_control.Command:
    # Positional, in Command's field order: keywords cost ~0.4 µs a step.
    return rider_control.Command(
        self.handlebar, self.wheel_speed, self.front_brake, self.rear_brake,
        tuple(self.pelvis), tuple(self.torso), self.seated)


@dataclasses.dataclass(frozen=True)
class Action:
  """An action: name, the paper's symbol, physical range and its effect.

  Attributes:
    name: Readable name used in task configs.
    symbol: The paper's symbol.
    description: What it does.
    unit: Unit of the physical value.
    low: Physical value at normalized -1.
    high: Physical value at normalized +1 (None: the bike's front brake limit).
    apply: (targets, physical value, dt) -> None.
    needs: What the cycle must have: 'steer', 'rear_drive', 'front_drive',
      'front_brake', or None.
  """
  name: str
  symbol: str
  description: str
  unit: str
  low: float
  high: Optional[float]
  apply: Callable[[Targets, float, float], None]
  needs: Optional[str] = None


def _steer_rate(t: Targets, v: float, dt: float) -> None:
  # min/max, not np.clip (here and below): a scalar np.clip costs ~4 µs,
  # and NaN passes either way.
  t.handlebar = float(min(max(t.handlebar + v * dt, -HANDLEBAR_LIMIT),
                          HANDLEBAR_LIMIT))


def _accelerate(t: Targets, v: float, dt: float) -> None:
  t.wheel_speed = float(min(max((t.wheel_speed or 0.0) + v * dt,
                                t.wheel_speed_min), WHEEL_SPEED_LIMIT[1]))


def _front_brake(t: Targets, v: float, dt: float) -> None:
  del dt
  t.front_brake = v


# Per-axis actions: module-level functions bound to their axis with
# functools.partial (called, not built, at every step).
def _pelvis_rate(t: Targets, v: float, dt: float, *, axis: int) -> None:
  t.pelvis[axis] = min(max(t.pelvis[axis] + v * dt, -PELVIS_LIMIT),
                       PELVIS_LIMIT)


def _torso_rate(t: Targets, v: float, dt: float, *, axis: int) -> None:
  t.torso[axis] = min(max(t.torso[axis] + v * dt, -TORSO_LIMIT),
                      TORSO_LIMIT)


def _pelvis_target(t: Targets, v: float, dt: float, *, axis: int) -> None:
  del dt
  t.pelvis[axis] = v


def _torso_target(t: Targets, v: float, dt: float, *, axis: int) -> None:
  del dt
  t.torso[axis] = v


_ACTIONS = [
    Action('steer_rate', 'θ̇', 'steering: turns the handlebar target',
           'rad/s', -3.0, 3.0, _steer_rate, needs='steer'),
    Action('rear_accel', 'v̇_r', 'accelerating or braking the rear wheel '
           '(changes the pedalling speed target)', 'm/s²', -4.0, 4.0,
           _accelerate, needs='rear_drive'),
    Action('front_accel', 'v̇_f', 'accelerating or braking a front-driven '
           'wheel (high wheeler)', 'm/s²', -4.0, 4.0, _accelerate,
           needs='front_drive'),
    Action('front_brake', 'τ_f', 'front brake torque', 'N m', 0.0, None,
           _front_brake, needs='front_brake'),
    Action('pelvis_forward_rate', 'ẋ (paper: ż)', 'pelvis motion forward',
           'm/s', -1.0, 1.0, functools.partial(_pelvis_rate, axis=0)),
    Action('pelvis_left_rate', 'ẏ (paper: ẋ)', 'pelvis motion to the left',
           'm/s', -1.0, 1.0, functools.partial(_pelvis_rate, axis=1)),
    Action('pelvis_up_rate', 'ż (paper: ẏ)', 'pelvis motion up', 'm/s',
           -1.0, 1.0, functools.partial(_pelvis_rate, axis=2)),
    Action('torso_sagittal_rate', 'φ̇', 'torso motion in the sagittal plane',
           'rad/s', -3.0, 3.0, functools.partial(_torso_rate, axis=0)),
    Action('torso_coronal_rate', 'ψ̇', 'torso motion in the coronal plane',
           'rad/s', -3.0, 3.0, functools.partial(_torso_rate, axis=1)),
    Action('torso_transverse_rate', 'χ̇', 'torso motion in the transverse '
           'plane', 'rad/s', -3.0, 3.0,
           functools.partial(_torso_rate, axis=2)),
    Action('pelvis_forward_target', 'x̃ (paper: z̃)', 'desired pelvis '
           'position, forward', 'm', -0.15, 0.15,
           functools.partial(_pelvis_target, axis=0)),
    Action('pelvis_left_target', 'ỹ (paper: x̃)', 'desired pelvis position, '
           'to the left', 'm', -0.15, 0.15,
           functools.partial(_pelvis_target, axis=1)),
    Action('pelvis_up_target', 'z̃ (paper: ỹ)', 'desired pelvis position, '
           'up', 'm', -0.15, 0.15,
           functools.partial(_pelvis_target, axis=2)),
    Action('torso_sagittal_target', 'φ̃', 'desired torso orientation in the '
           'sagittal plane (> 0 bent forward)', 'rad', -0.6, 0.6,
           functools.partial(_torso_target, axis=0)),
]

ACTIONS: Dict[str, Action] = {a.name: a for a in _ACTIONS}
assert len(ACTIONS) == 14, 'Table 2 lists 14 actions'


def lookup(names: Sequence[str], where: str = 'actions') -> list:
  """Actions by name; raises ValueError naming unknown ones and valid names."""
  unknown = [n for n in names if n not in ACTIONS]
  if unknown:
    raise ValueError(f'unknown action(s) {unknown} in {where}; valid '
                     f'actions: {sorted(ACTIONS)}')
  return [ACTIONS[n] for n in names]


def with_ranges(actions: Sequence[Action], ranges: Mapping[str, Any],
                where: str = 'task.action_ranges') -> list:
  """The actions, each named in `ranges` with its physical range replaced.

  Args:
    actions: The task's actions.
    ranges: {name: [low, high]}: the physical values at normalized -1 and
      +1 (e.g. a faster pelvis, {pelvis_up_rate: [-2.0, 2.0]}).
    where: Config key for messages.

  Raises:
    ValueError: naming an action the task does not drive, or a range that
      is not two numbers, low < high.
  """
  by_name = {a.name: a for a in actions}
  unknown = sorted(set(ranges) - set(by_name))
  if unknown:
    raise ValueError(f'{where}: {unknown} not among the task\'s actions '
                     f'{list(by_name)}')
  out = dict(by_name)
  for name, value in ranges.items():
    try:
      low, high = (float(v) for v in value)
    except (TypeError, ValueError):
      low = high = math.nan
    if not low < high:
      a = by_name[name]
      high_text = 'the brake limit' if a.high is None else f'{a.high:g}'
      raise ValueError(f'{where}.{name}={value!r}: must be [low, high], two '
                       f'numbers with low < high ({a.unit}; the default: '
                       f'[{a.low:g}, {high_text}])')
    out[name] = dataclasses.replace(by_name[name], low=low, high=high)
  return [out[a.name] for a in actions]


def check_bike(actions: Sequence[Action], bike, task: str) -> None:
  """Raises ValueError if the cycle lacks what an action needs.

  Args:
    actions: The task's actions.
    bike: The cycle's `BicycleSpec`.
    task: Task name for the message.
  """
  has = {
      'steer': not bike.is_unicycle,
      'rear_drive': bike.drive.kind != 'none' and bike.drive.wheel == 'rear',
      'front_drive': bike.drive.kind != 'none' and bike.drive.wheel == 'front',
      'front_brake': (not bike.is_unicycle
                      and bike.brake_torque.get('front', 0.0) > 0),
  }
  for action in actions:
    if action.needs and not has[action.needs]:
      available = [a.name for a in ACTIONS.values()
                   if a.needs is None or has[a.needs]]
      raise ValueError(
          f'task {task!r}: action {action.name!r} needs a cycle with '
          f'{action.needs.replace("_", " ")}, which bike {bike.name!r} '
          f'lacks; actions this bike supports: {available}')
