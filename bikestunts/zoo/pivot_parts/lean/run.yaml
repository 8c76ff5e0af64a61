task:
  actions:
  - steer_rate
  name: pivot_parts/lean
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
