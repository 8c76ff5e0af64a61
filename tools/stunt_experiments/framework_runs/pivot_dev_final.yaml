# @package _global_
# scratch (to be removed)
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
  name: pivot_dev
  states: [time, yaw_rate]
  actions: [front_brake, pelvis_up_target, pelvis_forward_target]
  reward: []
  final_reward:
    - {outcome: rear_up_turn_deg, scale: 0.05, cap: 180}
    - {outcome: after_landing_s, cap: 2.0, scale: 1.5}
  commands:   # carve a left turn on the balance controller, then straight
    handlebar: {kind: piecewise, value: 0.15, low: 0.0, high: 0.0, hold: [10.0, 10.0], start: 1.2}
  phases:
    - name: approach
      search: false
      frozen: [zoo:balance_steer]
      hold: {front_brake: -1.0}
      end: {time: 1.0}
    - name: turn
      frozen: [zoo:balance_steer]
      start: {wheel_speed: 0.0}
      end: {signal: after_landing_s, above: 0.0, time: 2.0}
    - name: balance     # standing: the seat weld snaps the pelvis down (a rear pop)
      search: false
      frozen: [/tmp/pivot/bal1/best.policy]
      start: {wheel_speed: 2.0, pelvis: [0.0, 0.0, 0.0], torso: [0.0, 0.0, 0.0]}
      hold: {front_brake: -1.0}
      end: {time: 2.2}
  horizon: 600
  episodes: 4
  initial: {speed: 3.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  rider: {seated: false}
  success:
    upright_steps: 0
    at_least: {rear_up_turn_deg: 150.0, after_landing_s: 2.0}
    at_most: {rear_up_s: 3.0}
