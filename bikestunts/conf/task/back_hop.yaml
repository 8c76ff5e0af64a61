# @package _global_
# Back hop (balance-driven, §6): from a pose with the centre of mass behind
# the rear tire's contact and the front wheel up, the standing rider
# balances on the rear wheel by small hops, moving the pelvis (Table 3).
# The rear wheel is held still (wheel-speed target 0, a rear brake). The
# phase, and the episode, end when the front tire comes down.
#   bikestunts-train task=back_hop
defaults:
  - /task_base
  - override /bike: bmx
  - override /terrain: flat

rider:
  torque_limits:   # Table 4, back hop (N m; the rest as in task_base)
    wrist: 250.0
    elbow: 500.0
    scapula: 500.0

task:
  name: back_hop
  states: [roll, roll_rate, pitch, pitch_rate, pitch_error, pelvis_forward, pelvis_left, pelvis_up]
  actions: [pelvis_forward_rate, pelvis_left_rate, pelvis_up_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}
  # At rest, pitched 0.6 rad: the centre of mass 0.05 m behind the rear
  # contact (it is above it at 0.52 rad with the rider standing).
  initial: {speed: 0.0, pitch: 0.6, pitch_noise: 0.03, roll_noise: 0.02, roll_rate_noise: 0.2}
  commands:
    pitch: {kind: constant, value: 0.52}
  rider: {seated: false, wheel_speed: 0.0}
  phases:
    - name: hop
      end: {signal: front_tire_height, below: 0.02, time: 10.5}
  horizon: 1100
  success:               # front wheel up 10 s with 3 hops or more, no fall
    at_least: {front_lifted_s: 10.0, rear_hops: 3}
