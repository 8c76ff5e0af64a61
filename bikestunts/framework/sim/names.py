"""Names shared by the scene builder and everything that reads the scene.

dm_control prefixes every element of an attached model with the model's
name: the cycle's elements are 'bike/…', the rider's 'rider/…'. The scene
adds the rider's constraints under the plain names below.
"""

from __future__ import annotations

import mujoco

BIKE_PREFIX = 'bike/'
RIDER_PREFIX = 'rider/'

# Equalities the scene adds (no prefix): ball joints hand-grip and foot-pedal
# (the paper's toe clips) and the pelvis-seat weld for seated tasks.
SEAT_WELD = 'rider_seat_weld'
HAND_GRIP = '{side}_hand_grip'
FOOT_PEDAL = '{side}_foot_pedal'


def free_joint_id(model, prefix: str, what: str) -> int:
  """Id of the first free joint whose name starts with `prefix`.

  dm_control names a free joint added to an attachment frame
  '<model>/<name>/', so attached models are found by their prefix.

  Raises:
    ValueError: naming `what` if there is none.
  """
  for j in range(model.njnt):
    if (model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE
        and model.id2name(j, 'joint').startswith(prefix)):
      return j
  raise ValueError(f'the scene has no free joint on {what}')
