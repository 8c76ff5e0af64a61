task:
  actions:
  - steer_rate
  name: pivot_parts/spin
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
