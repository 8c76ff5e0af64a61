# @package _global_
# Going over a curb (momentum-driven): lift the front wheel, R_t = β.
# Feed-forward actions (splines in time); β only enters the reward.
defaults:
  - override /bike: road
  - override /terrain: curb

rider:
  torque_limits:   # Table 4, going over curbs (N m)
    wrist: 50.0
    elbow: 150.0
    scapula: 200.0
    shoulder: 550.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 500.0

task:
  name: curb
  states: [time, pitch]
  actions: [rear_accel, torso_sagittal_target]
  reward:
    - {term: state, state: pitch, scale: 1.0}
  horizon: 150          # control steps of 0.01 s
  control_dt: 0.01
  episodes: 3            # K initial states per evaluation
  initial: {speed: 3.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  commands:
    {}
  rider: {seated: true}
  termination: {max_roll: 0.8, max_pitch: 1.2, ground_contact: true}
