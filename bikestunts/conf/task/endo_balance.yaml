# @package _global_
# Balancing an endo on the front wheel (balance-driven): front brake and
# steering keep the pitch near the desired (negative) pitch.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: slope

rider:
  torque_limits:   # Table 4, endo (N m; the rest as in task_base)
    elbow: 100.0
    scapula: 100.0

task:
  name: endo_balance
  states: [handlebar, roll, roll_rate, pitch, pitch_rate, pitch_error]
  actions: [steer_rate, front_brake]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.05, eps: 0.1}
  initial: {speed: 3.0, speed_noise: 0.3, roll_noise: 0.02, roll_rate_noise: 0.2}
  commands:
    pitch: {kind: constant, value: -0.25}
  rider: {seated: false}
