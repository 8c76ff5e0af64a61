# @package _global_
# Wheelie (balance-driven): balance on the rear wheel at the desired pitch
# with pedalling and a sideways lean of the upper body.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: flat

rider:
  torque_limits:   # Table 4, wheelie (N m; the rest as in task_base)
    wrist: 10.0
    elbow: 100.0
    scapula: 100.0
    shoulder: 150.0
    knee: 100.0
    ankle: 60.0

task:
  name: wheelie
  states: [roll, roll_rate, pitch, pitch_rate, pitch_error, rear_wheel_speed, torso_coronal, torso_coronal_rate]
  actions: [rear_accel, torso_coronal_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.05, eps: 0.1}
  initial: {speed: 3.0, speed_noise: 0.3, roll_noise: 0.02, roll_rate_noise: 0.2}
  commands:
    pitch: {kind: constant, value: 0.35}
