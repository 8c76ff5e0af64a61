task:
  actions:
  - front_brake
  - pelvis_up_target
  - pelvis_forward_target
  - pelvis_left_target
  name: pivot_parts/turn
  states:
  - time
