# @package _global_
# High wheeler stunt (balance-driven): ride backward on the big wheel,
# changing pedalling speed to hold the desired pitch.
defaults:
  - override /bike: high_wheeler
  - override /terrain: flat

rider:
  torque_limits:   # Table 4, high wheeler (N m)
    wrist: 50.0
    elbow: 150.0
    scapula: 200.0
    shoulder: 550.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 500.0

task:
  name: high_wheeler
  states: [pitch, pitch_rate, pitch_error, front_wheel_speed_error]
  actions: [front_accel]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.05, eps: 0.1}
  horizon: 1000          # control steps of 0.01 s
  control_dt: 0.01
  episodes: 3            # K initial states per evaluation
  initial: {speed: 2.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.1}
  commands:
    pitch: {kind: constant, value: -0.3}
    front_wheel_speed: {kind: constant, value: 1.0}
  rider: {seated: true}
  termination: {max_roll: 0.8, max_pitch: 1.2, ground_contact: true}
