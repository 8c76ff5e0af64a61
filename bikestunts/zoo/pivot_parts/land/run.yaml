task:
  actions:
  - steer_rate
  name: pivot_hand_land
  states:
  - handlebar
  - roll
  - roll_rate
  - yaw_rate
