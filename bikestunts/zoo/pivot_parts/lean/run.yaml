task:
  actions:
  - steer_rate
  name: pivot_hand_lean
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
