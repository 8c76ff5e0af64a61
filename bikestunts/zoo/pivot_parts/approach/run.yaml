task:
  actions:
  - steer_rate
  name: pivot_parts/approach
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
