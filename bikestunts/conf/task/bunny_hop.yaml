# @package _global_
# American bunny hop over an obstacle (momentum-driven): R_t = h_f h_r.
defaults:
  - override /bike: bmx
  - override /terrain: obstacle

rider:
  torque_limits:   # Table 4, bunny hop (N m)
    wrist: 20.0
    elbow: 50.0
    scapula: 500.0
    shoulder: 550.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 500.0

task:
  name: bunny_hop
  states: [time, front_tire_height, rear_tire_height]
  actions: [pelvis_up_target, pelvis_forward_target]
  reward:
    - {term: product, states: [front_tire_height, rear_tire_height], scale: 100.0}
  horizon: 200          # control steps of 0.01 s
  control_dt: 0.01
  episodes: 3            # K initial states per evaluation
  initial: {speed: 4.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  commands:
    {}
  rider: {seated: false}
  termination: {max_roll: 0.8, max_pitch: 1.2, ground_contact: true}
