# @package _global_
# Back hop (balance-driven): balance on the rear wheel with small hops,
# moving the pelvis.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: flat

rider:
  torque_limits:   # Table 4, back hop (N m; the rest as in task_base)
    wrist: 250.0
    elbow: 500.0
    scapula: 500.0

task:
  name: back_hop
  states: [roll, roll_rate, pitch, pitch_rate, pitch_error, pelvis_forward, pelvis_left, pelvis_up]
  actions: [pelvis_forward_rate, pelvis_left_rate, pelvis_up_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.05, eps: 0.1}
  initial: {speed: 0.5, speed_noise: 0.1, roll_noise: 0.02, roll_rate_noise: 0.2}
  commands:
    pitch: {kind: constant, value: 0.4}
  rider: {seated: false, wheel_speed: 0.0}
