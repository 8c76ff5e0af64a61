"""Rider momentum reaches the cycle through the hand, foot and seat joints."""

import pytest

from bikestunts.framework.rider import scripted


@pytest.fixture(scope='module')
def bmx():
  return scripted.make_physics('bmx')


def test_throwing_the_torso_back_lifts_the_bmx_front_wheel(bmx):
  lift = scripted.front_wheel_lift(bmx)
  assert lift.max_lift == pytest.approx(0.19, abs=0.03)  # docs/rider.md
  assert lift.max_abs_roll < 0.5
  assert lift.max_attachment_error < 0.02  # hands and feet stayed on
  # Control: no lean and no pedalling burst, balance controller only.
  still = scripted.front_wheel_lift(bmx, rider_motion=False)
  assert still.max_lift < 0.01
  assert still.max_abs_roll < 0.5


def test_twisting_the_torso_yaws_the_unicycle_the_other_way():
  physics = scripted.make_physics('unicycle')
  left, none, right = (scripted.twist_yaw(physics, twist)
                       for twist in (0.3, 0.0, -0.3))
  for run, sign in ((left, 1.0), (right, -1.0)):
    torso = sign * (run.torso_yaw_change - none.torso_yaw_change)
    cycle = sign * (run.yaw_change - none.yaw_change)
    assert torso > 0.1  # the torso turned the commanded way...
    assert cycle < -0.02  # ...and the unicycle the opposite way,
    assert -cycle > 0.2 * torso  # by a sizeable fraction of it.
    assert run.max_abs_roll < 0.2
