# @package _global_
# Balance and steering on a bumpy height field, h ~ U(0, 0.05) m.
# Table 4, balance and steering (bumpy): task_base's torque limits.
# zoo:balance_steer_bumpy is two runs: this task as balance_steer_bumpy_step1
# (NEAT, 6 generations), then a refinement warm-started from it (see its
# COMMAND: 6 episodes a candidate, 20 validation episodes, weight steps 0.2):
# 95% / 96% on a held-out field (docs/stunts.md).
defaults:
  - /task_base
  - override /bike: road
  - override /terrain: bumpy

task:
  name: balance_steer_bumpy
  states: [handlebar, handlebar_error, roll, roll_rate]
  actions: [steer_rate]
  reward:
    - {term: upright}
    # balance_steer's tracking weight: with 0.05 / (|e| + 0.1) the rider
    # balanced but 22% of episodes missed the 0.08 rad mean error (78%).
    - {term: inverse, state: handlebar_error, weight: 0.2, eps: 0.05}
  initial: {speed: 4.0, speed_noise: 0.5, roll_noise: 0.03, roll_rate_noise: 0.3}
  commands:
    handlebar: {kind: piecewise, value: 0.0, low: -0.2, high: 0.2, hold: [2.0, 4.0], start: 1.0}
  # Success: upright for the whole horizon (10 s) and a mean |handlebar
  # error| of at most 0.08 rad. Evaluate on a field the run did not train on:
  # bikestunts-eval ... terrain.seed=7.
  success: {max_mean_abs: {handlebar_error: 0.08}}
