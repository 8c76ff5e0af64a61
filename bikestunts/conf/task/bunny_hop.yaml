# @package _global_
# American bunny hop over a lying 0.3 m obstacle (momentum-driven, §6,
# figure 9). The standing rider coasts up on the learned balance controller
# (zoo:balance_steer) with the cranks level; 0.5 s before the front hub
# reaches the obstacle (2.0 m at 4 m/s: a time, so that the hop meets the
# obstacle at the same point of the spline at any start speed) a
# searched spline over the pelvis (Table 3: t -> ỹ, z̃) makes the hop with
# the bars held; from the landing on the balance controller steers again.
# The trigger was 0.375 s at the old physics (2 ms, damping 700, armature
# 0.01); at 1/300 s, damping 400, armature 0.04 the same search left the
# front tire only ~0.24 m up when it reached the obstacle and it hit its
# face in every episode (0%); 0.5 s gives the lift the time it now needs
# (tools/stunt_experiments/framework_runs/bunny_hop_retune.md).
# Pedalling through the approach made the take-off roll scatter, and
# steering in the air (balance_steer sees the roll) rolled and yawed the
# bike over: coasting and holding the bars remove both (docs/stunts.md).
# The paper's R_t = h_f h_r rewards height anywhere and not the landing
# (it jumps and crashes); this task pays, at the episode's end, the stunt
# itself: passing, not touching (a touch costs more than any landing earns),
# time upright after landing, clearance up to 0.4 m, each tire's height
# (to get off the ground at all), and a penalty on heading change beyond
# 10° (the hop that yaws ~100° in the air cannot be landed).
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
  states: [time, front_tire_height, rear_tire_height]   # Table 3; the spline reads its clock
  actions: [pelvis_up_target, pelvis_forward_target]
  reward: []
  final_reward:          # paid once, at the episode's end (tasks/outcomes.py)
    - {outcome: obstacle_passed}
    - {outcome: obstacle_touched, scale: -8.0}
    - {outcome: after_landing_s, scale: 3.0, cap: 2.0}
    - {outcome: max_clearance_m, scale: 8.0, cap: 0.4}
    - {outcome: max_rear_height_m, cap: 0.4}
    - {outcome: max_front_height_m, cap: 0.4}
    - {outcome: heading_change_deg, scale: -0.05, offset: 10.0, cap: 90.0}
  phases:
    - name: approach
      search: false
      frozen: [zoo:balance_steer]
      start: {chain: false, wheel_speed: null}   # coast, cranks level
      end: {signal: feature_time_s, below: 0.5}   # 2.0 m at 4 m/s, at any speed
    - name: hop           # the searched spline; bars held; ends at the landing
      hold: {steer_rate: 0.0}
      end: {signal: after_landing_s, above: 0.005, time: 1.2}
    - name: land
      search: false
      frozen: [zoo:balance_steer]
      start: {pelvis: [0.0, 0.0, 0.0]}
      end: {signal: after_landing_s, above: 2.05, time: 3.0}
  horizon: 900          # a cap: the phases end the episode first
  initial: {speed: 4.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.0}
  rider: {seated: false}
  success:              # both tires over the obstacle without touching it,
    upright_steps: 0    # landed and upright 2 s after (tasks/outcomes.py)
    at_least: {obstacle_passed: 1, both_up_s: 0.05, after_landing_s: 2.0}
    at_most: {obstacle_touched: 0}
