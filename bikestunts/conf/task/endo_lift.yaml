# @package _global_
# Initiating an endo on a 2.5° downhill (momentum-driven): R_t = -β.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: slope

rider:
  torque_limits:   # Table 4, endo (N m; the rest as in task_base)
    elbow: 100.0
    scapula: 100.0

task:
  name: endo_lift
  states: [time, pitch]
  actions: [front_brake, pelvis_up_target, pelvis_forward_target]
  reward:
    - {term: state, state: pitch, scale: -1.0}
  horizon: 150          # control steps of 0.01 s
  initial: {speed: 3.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  rider: {seated: false}
