"""Hand-written controllers that act only through the rider's commands.

`LeanSteer` is the one balance law of the project (steer into the lean);
`BalancePD`, the scripted motions (`scripted`) and the benchmark's hand
policy (`bench.rollout`) all use it. A controller is a callable
`(physics) -> control.Command`, called once per control step. Configs in
`conf/controller/` build them with Hydra's `_target_`.
"""

from __future__ import annotations

import dataclasses
from typing import Optional

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import control as rider_control


@dataclasses.dataclass(frozen=True)
class LeanSteer:
  """Rankine's balance law: steer toward the fall.

  The handlebar target is -(roll_gain·α + roll_rate_gain·α̇): a bicycle
  leaning right (α > 0) steers right (θ < 0), which brings the wheels back
  under the rider.

  Attributes:
    roll_gain: Handlebar rad per rad of roll.
    roll_rate_gain: Handlebar rad per rad/s of roll rate.
    max_handlebar: Bound on the target, rad (None: unbounded).
  """
  roll_gain: float = 3.0
  roll_rate_gain: float = 0.8
  max_handlebar: Optional[float] = 0.5

  def __call__(self, roll: float, roll_rate: float) -> float:
    """The handlebar target, rad."""
    target = -(self.roll_gain * roll + self.roll_rate_gain * roll_rate)
    if self.max_handlebar is None:
      return target
    return min(max(target, -self.max_handlebar), self.max_handlebar)


@dataclasses.dataclass
class BalancePD:
  """Steer toward the fall (`LeanSteer`), hold the speed.

  The legs pedal toward `speed`.

  Attributes:
    speed: Target driven-wheel speed, m/s.
    roll_gain: Handlebar rad per rad of roll.
    roll_rate_gain: Handlebar rad per rad/s of roll rate.
    max_handlebar: Bound on the handlebar target, rad.
    seated: Ride seated (seat weld on) or standing.
  """
  speed: float = 4.0
  roll_gain: float = 3.0
  roll_rate_gain: float = 0.8
  max_handlebar: float = 0.5
  seated: bool = True

  def __call__(self, physics: physics_lib.BikePhysics
               ) -> rider_control.Command:
    law = LeanSteer(self.roll_gain, self.roll_rate_gain, self.max_handlebar)
    return rider_control.Command(
        handlebar=float(law(physics.roll(), physics.roll_rate())),
        wheel_speed=self.speed, seated=self.seated)


@dataclasses.dataclass
class Coast:
  """No balance control: the rider holds the default pose and coasts."""

  def __call__(self, physics: physics_lib.BikePhysics
               ) -> rider_control.Command:
    del physics  # unused
    return rider_control.Command()
