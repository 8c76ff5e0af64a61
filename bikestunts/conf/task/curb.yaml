# @package _global_
# Going over a curb (momentum-driven): lift the front wheel, R_t = β.
# Feed-forward actions (splines in time); β only enters the reward.
# Table 4, going over curbs: task_base's torque limits.
defaults:
  - /task_base
  - override /bike: road
  - override /terrain: curb

task:
  name: curb
  states: [time, pitch]
  actions: [rear_accel, torso_sagittal_target]
  reward:
    - {term: state, state: pitch, scale: 1.0}
  horizon: 150          # control steps of 0.01 s
  initial: {speed: 3.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
