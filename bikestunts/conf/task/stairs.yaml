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
  # 6 s: at 3.5 m/s the rear hub passes the last drop (x <= 8.84 m, the
  # front hub starts 0.99 m ahead of it) by 2.6 s, 2 s upright after it by
  # 4.6 s.
  horizon: 600
  # Success: both hubs past every drop (5) upright, upright 2 s after the
  # last. Evaluate on stairs the run did not train on: terrain.seed=7.
  success:
    upright_steps: 0
    at_least: {steps_descended: 5, after_stairs_s: 2.0}
