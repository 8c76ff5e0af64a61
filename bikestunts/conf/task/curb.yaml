# @package _global_
# Going over a curb (momentum-driven, §6, figure 6): ride up on the learned
# balance controller, a searched spline lifts the front wheel and pulls the
# rear wheel up, the balance controller rides on. The paper's R_t = β
# rewards a lift, not getting over; this task scores the climb itself
# (docs/stunts.md). Table 4, going over curbs: task_base's torque limits.
defaults:
  - /task_base
  - override /bike: road
  - override /terrain: curb

task:
  name: curb
  states: [time, pitch]   # the spline reads only its phase's clock
  actions: [rear_accel, torso_sagittal_target]
  reward: []
  final_reward:           # paid once, at the episode's end (tasks/outcomes.py)
    - {outcome: front_climbed}
    - {outcome: curb_climbed}
    - {outcome: after_climb_s, cap: 3.5}
    - {outcome: distance_m, offset: 3.5, cap: 1.5, scale: 0.667}  # progress to the curb
  phases:
    - name: approach      # the curb's face 1.2 m ahead of the front hub ends it
      search: false
      frozen: [zoo:balance_steer]
      end: {signal: feature_distance_m, below: 1.2}
    - name: lift          # the searched spline over rear_accel, torso_sagittal_target
      frozen: [zoo:balance_steer]
      end: {signal: curb_climbed, above: 0.5, time: 1.6}
    - name: balance       # torso upright, the approach speed again
      search: false
      frozen: [zoo:balance_steer]
      start: {torso: [0.0, 0.0, 0.0], wheel_speed: nominal}
      hold: {torso_sagittal_target: 0.0}
      end: {time: 3.5}
  horizon: 900            # a cap: the phases end the episode first
  initial: {speed: 3.0, speed_noise: 0.25, roll_noise: 0.02, roll_rate_noise: 0.2}
  success:                # both wheels on the curb, upright 3 s after
    upright_steps: 0
    at_least: {curb_climbed: 1, after_climb_s: 3.0}
