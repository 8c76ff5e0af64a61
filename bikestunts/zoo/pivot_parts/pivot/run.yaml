task:
  actions:
  - steer_rate
  name: pivot_parts/pivot
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
