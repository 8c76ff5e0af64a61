task:
  actions:
  - steer_rate
  name: pivot_hand_pivot
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
