"""`RiderControl.advance` (raw MuJoCo calls) steps exactly as `physics.step`."""

import numpy as np
import pytest

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.rider import control as rider_control
from bikestunts.framework.rider import scripted


def _riding(bike):
  """(physics, RiderControl) of `bike` + adult rider rolling at 4 m/s."""
  physics = scripted.make_physics(bike)
  control = rider_control.RiderControl(physics)
  rider_control.start_riding(physics, 4.0)
  return physics, control


def _ride(bike, use_advance, steps=30):
  physics, control = _riding(bike)
  out = []
  for i in range(steps):
    command = rider_control.Command(handlebar=0.05, wheel_speed=4.0,
                                    rear_brake=5.0 * (i % 3 == 0),
                                    seated=i < 20)
    control.apply(command)
    if use_advance:
      control.advance()
    else:
      physics.step(nstep=control.substeps)
    out.append(np.concatenate([physics.data.qpos, physics.data.qvel,
                               physics.data.site_xpos.ravel()]))
  return np.array(out)


@pytest.mark.parametrize('bike', ['road', 'unicycle'])
def test_advance_matches_physics_step(bike):
  np.testing.assert_array_equal(_ride(bike, True), _ride(bike, False))


def test_brake_commands_reach_the_wheel_every_step():
  # RiderControl writes the brakes only when the command changes them; the
  # wheel's friction must still follow every command (clipped to the limit).
  physics, control = _riding('road')
  friction = physics.named.model.dof_frictionloss
  limit = physics.brake_limit('rear')
  for rear, front in [(0.0, 0.0), (5.0, 0.0), (5.0, 0.0), (0.0, 2.0),
                      (10 * limit, 2.0), (0.0, 0.0)]:
    control.apply(rider_control.Command(rear_brake=rear, front_brake=front))
    assert friction[physics_lib.P + 'rear_wheel'] == min(rear, limit)
    assert friction[physics_lib.P + 'front_wheel'] == front
  physics.set_brake('rear', 7.0)  # changed behind the control layer's back
  control.reset()
  control.apply(rider_control.Command())
  assert friction[physics_lib.P + 'rear_wheel'] == 0.0
