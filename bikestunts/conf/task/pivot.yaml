# @package _global_
# Front wheel pivot (momentum-driven): turn while the rear wheel is up,
# R_t1 = γ̇Δt if h_r > 0.01 m, then stay upright.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: flat

rider:
  torque_limits:   # Table 4, front wheel pivot (N m; the rest as in task_base)
    wrist: 250.0
    elbow: 500.0
    scapula: 500.0

task:
  name: pivot
  states: [time, yaw_rate]
  actions: [steer_rate, front_brake, pelvis_up_target, pelvis_forward_target]
  reward:
    - {term: gated, state: yaw_rate, gate: rear_tire_height, above: 0.01, scale: 1.0}
    - {term: upright}
  horizon: 600          # control steps of 0.01 s: the turn, 2 s upright after
  initial: {speed: 3.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  rider: {seated: false}
  success:              # >= 150 deg on the front wheel within 3 s, the rear
    upright_steps: 0    # back down, upright 2 s after (tasks/outcomes.py)
    at_least: {rear_up_turn_deg: 150.0, after_landing_s: 2.0}
    at_most: {rear_up_s: 3.0}
