# @package _global_
# Front wheel pivot (momentum-driven, BMX, flat): standing at 2.5 m/s, a lean
# left, then a searched spline over the front brake and the pelvis (the
# paper's feed-forward controller) throws the rear up while the bars are
# turned; the BMX turns on its front wheel, lands and rides on. Hand-made
# linear steering controllers (bikestunts/zoo/pivot_parts, a = tanh(W obs +
# b): roll and yaw-rate feedback, tools/stunt_experiments/pivot_parts.py)
# steer in every phase; the phases' rear wheel-speed targets were found by
# grids (docs/stunts.md, pivot). The paper's R_t1 = γ̇Δt while the rear is up
# did not turn (docs/stunts.md): the reward is paid at the end, up to 4 for
# the turn on the front wheel (0.0222 a degree), up to 4 for the time
# upright after landing (2 s), and 4 more for each of the two thresholds of
# the success rule.
#   bikestunts-train task=pivot algo=cma policy=spline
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
  states: [time]
  actions: [front_brake, pelvis_up_target, pelvis_forward_target, pelvis_left_target]
  reward: []
  final_reward:
    - {outcome: rear_up_turn_deg, scale: 0.0222, cap: 180}
    - {outcome: after_landing_s, cap: 2.0, scale: 2.0}
    # and 4 each for the success rule's two thresholds (ramps 5 deg and
    # 0.1 s wide), so that the value ranks candidates by their success:
    # without them a 149 deg turn scores 98% of a 150 deg one
    - {outcome: rear_up_turn_deg, offset: 145.0, cap: 5.0, scale: 0.8}
    - {outcome: after_landing_s, offset: 1.9, cap: 0.1, scale: 40.0}
  phases:
    - name: approach          # ride straight, standing
      search: false
      frozen: [zoo:pivot_parts/approach]
      hold: {front_brake: -1.0}
      end: {time: 1.0}
    - name: lean              # lean left (the steering counter-steers)
      search: false
      frozen: [zoo:pivot_parts/lean]
      hold: {front_brake: -1.0}
      end: {time: 0.2566}
    - name: pivot             # the searched spline; bars to the left, freewheel
      frozen: [zoo:pivot_parts/pivot]
      start: {chain: false}
      end: {time: 0.2486}
    - name: spin              # the rear up: yaw-rate feedback steering
      search: false
      frozen: [zoo:pivot_parts/spin]
      start: {wheel_speed: 1.0201, chain: true}
      hold: {front_brake: -1.0, pelvis_up_target: 0.0, pelvis_forward_target: 0.0, pelvis_left_target: 0.0}
      end: {signal: after_landing_s, above: 0.0, time: 3.0}
    - name: turn              # the turn on the front wheel
      search: false
      frozen: [zoo:pivot_parts/land]
      start: {wheel_speed: 1.4}
      hold: {front_brake: -1.0, pelvis_up_target: 0.0, pelvis_forward_target: 0.0, pelvis_left_target: 0.0}
      end: {signal: rear_up_turn_deg, above: 120.0, time: 1.0}
    - name: brake             # past 120 deg, until the rear touches down
      search: false
      frozen: [zoo:pivot_parts/brake]
      end: {signal: rear_tire_height, below: 0.005, time: 1.5}
    - name: land              # touchdown at a slow wheel speed
      search: false
      frozen: [zoo:pivot_parts/spin]
      start: {wheel_speed: 0.5}
      hold: {front_brake: -1.0, pelvis_up_target: 0.0, pelvis_forward_target: 0.0, pelvis_left_target: 0.0}
      end: {time: 0.4}
    - name: ride              # ride on at 1 m/s
      search: false
      frozen: [zoo:pivot_parts/spin]
      start: {wheel_speed: 1.0}
      hold: {front_brake: -1.0, pelvis_up_target: 0.0, pelvis_forward_target: 0.0, pelvis_left_target: 0.0}
  horizon: 600          # control steps of 0.01 s: the turn, 2 s upright after
  episodes: 6
  initial: {speed: 2.5, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  rider: {seated: false}
  success:              # >= 150 deg on the front wheel within 3 s, the rear
    upright_steps: 0    # back down, upright 2 s after (tasks/outcomes.py)
    at_least: {rear_up_turn_deg: 150.0, after_landing_s: 2.0}
    at_most: {rear_up_s: 3.0}
