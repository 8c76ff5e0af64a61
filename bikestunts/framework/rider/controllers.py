"""Hand-written controllers that act only through the rider's commands.

A controller is a callable `(physics) -> rider_control.Command`, called once
per control step. Configs in `conf/controller/` build them with Hydra's
`_target_`.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import control as rider_control


@dataclasses.dataclass
class BalancePD:
  """Steer toward the fall, hold the speed (Rankine's strategy).

  The handlebar target is -(roll_gain·α + roll_rate_gain·α̇): a bicycle
  leaning right (α > 0) steers right (θ < 0), which brings the wheels back
  under the rider. The legs pedal toward `speed`.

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
    steer = -(self.roll_gain * physics.roll()
              + self.roll_rate_gain * physics.roll_rate())
    return rider_control.Command(
        handlebar=float(np.clip(steer, -self.max_handlebar,
                                self.max_handlebar)),
        wheel_speed=self.speed, seated=self.seated)


@dataclasses.dataclass
class Coast:
  """No balance control: the rider holds the default pose and coasts."""

  def __call__(self, physics: physics_lib.BikePhysics
               ) -> rider_control.Command:
    del physics  # unused
    return rider_control.Command()
