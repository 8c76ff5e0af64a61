task:
  actions:
  - steer_rate
  name: pivot_parts/land
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
