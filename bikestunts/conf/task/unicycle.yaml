# @package _global_
# Riding a unicycle (balance-driven): pedalling for fore-aft balance,
# twisting the upper body (χ) to steer and keep lateral balance.
# zoo:unicycle is two-step learning: `bikestunts-train task=unicycle
# algo.freeze=zoo:unicycle_step1` (NEAT, 20 generations,
# conf/task_algo/unicycle_neat.yaml, on the frozen network of
# conf/task/unicycle_step1.yaml): 91% of 100 fresh episodes (seeds 0 and
# 1) up 10 s within 0.3 m/s of the desired speed. In one step (no freeze)
# the same 20 generations give 32% (docs/stunts.md).
defaults:
  - /task_base
  - override /bike: unicycle
  - override /terrain: flat
  - override /rider: clown       # the paper's figure 11

rider:
  torque_limits:   # Table 4, unicycle (N m; pelvis as in task_base)
    wrist: 10.0
    elbow: 100.0
    scapula: 100.0
    shoulder: 150.0
    hip: 100.0
    knee: 100.0
    ankle: 60.0

task:
  name: unicycle
  states: [roll, roll_rate, pitch, pitch_rate, rear_wheel_speed, rear_wheel_speed_error, torso_transverse]
  actions: [rear_accel, torso_transverse_rate]
  reward:
    - {term: upright}
    # Weight 0.5 (up to 5 a step at Δv = 0): at 0.05 the search balanced
    # 100% of episodes but rode at 2.5 m/s (mean |Δv| 0.55 m/s, no success).
    - {term: inverse, state: rear_wheel_speed_error, weight: 0.5, eps: 0.1}
  initial: {speed: 2.0, speed_noise: 0.2, roll_noise: 0.02, roll_rate_noise: 0.2}
  commands:
    rear_wheel_speed: {kind: constant, value: 2.0}
  # Success: upright the whole 10 s and a mean |rear wheel speed error| of
  # at most 0.3 m/s (the state is a linear speed, m/s: tasks/states.py).
  success:
    max_mean_abs: {rear_wheel_speed_error: 0.3}
