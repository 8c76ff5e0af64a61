# @package _global_
# Initiating an endo on a 2.5° downhill (momentum-driven): R_t = -β.
defaults:
  - override /bike: bmx
  - override /terrain: slope

rider:
  torque_limits:   # Table 4, endo (N m)
    wrist: 50.0
    elbow: 100.0
    scapula: 100.0
    shoulder: 550.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 500.0

task:
  name: endo_lift
  states: [time, pitch]
  actions: [front_brake, pelvis_up_target, pelvis_forward_target]
  reward:
    - {term: state, state: pitch, scale: -1.0}
  horizon: 150          # control steps of 0.01 s
  control_dt: 0.01
  episodes: 3            # K initial states per evaluation
  initial: {speed: 3.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  commands:
    {}
  rider: {seated: false}
  termination: {max_roll: 0.8, max_pitch: 1.2, ground_contact: true}
