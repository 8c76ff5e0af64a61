task:
  actions:
  - steer_rate
  - front_brake
  - pelvis_left_target
  - pelvis_forward_target
  name: pivot_parts/brake
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
  - pitch
  - pitch_rate
