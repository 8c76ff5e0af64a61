# @package _global_
# High wheeler stunt (balance-driven): ride backward on the big wheel,
# changing pedalling speed to hold the desired pitch.
# Table 4, high wheeler: task_base's torque limits.
defaults:
  - /task_base
  - override /bike: high_wheeler
  - override /terrain: flat

task:
  name: high_wheeler
  states: [pitch, pitch_rate, pitch_error, front_wheel_speed_error]
  actions: [front_accel]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.05, eps: 0.1}
  initial: {speed: 2.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.1}
  commands:
    pitch: {kind: constant, value: -0.3}
    front_wheel_speed: {kind: constant, value: 1.0}
