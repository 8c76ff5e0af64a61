# @package _global_
# Riding down a staircase (0.15 m steps) with the balance and steering task.
# Table 4, staircase: task_base's torque limits.
defaults:
  - /task_base
  - override /bike: road
  - override /terrain: stairs

task:
  name: stairs
  states: [handlebar, handlebar_error, roll, roll_rate]
  actions: [steer_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: handlebar_error, weight: 0.05, eps: 0.1}
  initial: {speed: 4.0, speed_noise: 0.5, roll_noise: 0.03, roll_rate_noise: 0.3}
  commands:
    handlebar: {kind: piecewise, value: 0.0, low: -0.2, high: 0.2, hold: [2.0, 4.0], start: 1.0}
