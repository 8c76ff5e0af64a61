# @package _global_
# SCRATCH: endo_x3 + the wheelie's lateral lever: the torso's coronal lean
# (states torso_coronal, torso_coronal_rate; action torso_coronal_rate).
defaults:
  - /task/endo

task:
  name: endo_x4
  states: [handlebar, roll, roll_rate, pitch, pitch_rate, pitch_error, front_wheel_speed, torso_coronal, torso_coronal_rate]
  actions: [steer_rate, front_brake, torso_coronal_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}
    - {term: inverse, state: roll, weight: 1.0, eps: 0.1}
  commands:
    pitch: {kind: constant, value: -0.58}
