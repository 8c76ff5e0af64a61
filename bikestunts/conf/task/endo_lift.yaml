# @package _global_
# Initiating an endo on a 2.5° downhill (momentum-driven, §6): after 0.5 s of
# seated riding the rider stands, and a searched spline over the front brake
# and the pelvis lifts the rear wheel; the learned balance controller steers
# throughout. The paper's R_t = -β (pitch forward) rewards going over the
# bars as much as lifting; this task scores the rear tire's height with the
# front tire down and the cycle still up (docs/stunts.md).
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
  reward: []
  final_reward:
    - {outcome: max_rear_height_m, scale: 5.0, cap: 0.3}
    - {outcome: phases_completed}           # up through each phase: +1
    - {outcome: max_front_height_m, scale: -10.0, offset: 0.05}
  phases:
    - name: approach
      search: false
      frozen: [zoo:balance_steer]
      hold: {front_brake: -1.0}
      end: {time: 0.5}
    - name: lift          # the searched spline, standing
      frozen: [zoo:balance_steer]
      start: {seated: false}
      end: {time: 1.0}
    - name: recover       # brake off, pelvis home: does the cycle come back?
      search: false
      frozen: [zoo:balance_steer]
      hold: {front_brake: -1.0, pelvis_up_target: 0.0, pelvis_forward_target: 0.0}
      end: {time: 1.0}
  horizon: 300
  initial: {speed: 3.0, speed_noise: 0.25, roll_noise: 0.02, roll_rate_noise: 0.2}
  rider: {seated: true}
  success:                # rear tire 0.2 m up, front down, not over the bars
    upright_steps: 0      # by the end of the lift
    at_least: {max_rear_height_m: 0.2, phases_completed: 2}
    at_most: {max_front_height_m: 0.05}
