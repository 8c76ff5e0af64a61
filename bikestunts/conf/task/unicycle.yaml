# @package _global_
# Riding a unicycle (balance-driven): pedalling for fore-aft balance,
# twisting the upper body (χ) to steer and keep lateral balance.
defaults:
  - /task_base
  - override /bike: unicycle
  - override /terrain: flat
  - override /rider: clown       # the paper's figure 11

rider:
  torque_limits:   # Table 4, unicycle (N m; pelvis as in task_base)
    wrist: 10.0
    elbow: 100.0
    scapula: 100.0
    shoulder: 150.0
    hip: 100.0
    knee: 100.0
    ankle: 60.0

task:
  name: unicycle
  states: [roll, roll_rate, pitch, pitch_rate, rear_wheel_speed, rear_wheel_speed_error, torso_transverse]
  actions: [rear_accel, torso_transverse_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: rear_wheel_speed_error, weight: 0.05, eps: 0.1}
  initial: {speed: 2.0, speed_noise: 0.2, roll_noise: 0.02, roll_rate_noise: 0.2}
  commands:
    rear_wheel_speed: {kind: constant, value: 2.0}
