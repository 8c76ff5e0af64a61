# @package _global_
# Balance after a front wheel pivot (balance-driven, BMX, standing): the
# pivot leaves the rider standing on a slow, leaning bicycle that pedals off
# again. The road-bike balance_steer falls within 1.0-1.4 s here (standing,
# roll ±0.1 rad, roll rate ±0.5 rad/s, 0.5 or 1.5 m/s, pedalling to 1.5 m/s:
# 0 of 12 episodes up 3 s), so the pivot's balance phase gets its
# own learned controller (the paper: "we switch to a learned balance
# controller", §6). `bikestunts-train task=pivot_balance` (NEAT, 11
# generations, 239 s on 2 cores): 92% of 100 fresh episodes (seed=7) up
# the whole 2.5 s. Table 4, front wheel pivot torque limits.
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: flat

rider:
  torque_limits:
    wrist: 250.0
    elbow: 500.0
    scapula: 500.0

task:
  name: pivot_balance
  states: [handlebar, roll, roll_rate, rear_wheel_speed]
  actions: [steer_rate]
  reward:
    - {term: upright}
  horizon: 250
  episodes: 2
  initial: {speed: 1.2, speed_noise: 0.8, roll_noise: 0.1, roll_rate_noise: 0.5}
  rider: {seated: false, wheel_speed: 2.0}
