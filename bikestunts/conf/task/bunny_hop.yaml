# @package _global_
# American bunny hop over an obstacle (momentum-driven): R_t = h_f h_r.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: obstacle

rider:
  torque_limits:   # Table 4, bunny hop (N m; the rest as in task_base)
    wrist: 20.0
    elbow: 50.0
    scapula: 500.0

task:
  name: bunny_hop
  states: [time, front_tire_height, rear_tire_height]
  actions: [pelvis_up_target, pelvis_forward_target]
  reward:
    - {term: product, states: [front_tire_height, rear_tire_height], scale: 100.0}
  horizon: 450          # control steps of 0.01 s: the hop, 2 s upright after
  initial: {speed: 4.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  rider: {seated: false}
  success:              # both tires over the obstacle without touching it,
    upright_steps: 0    # landed and upright 2 s after (tasks/outcomes.py)
    at_least: {obstacle_passed: 1, both_up_s: 0.05, after_landing_s: 2.0}
    at_most: {obstacle_touched: 0}
