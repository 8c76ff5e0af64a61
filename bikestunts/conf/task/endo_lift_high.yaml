# @package _global_
# The endo lift thrown higher, for the endo's balance (conf/task/endo.yaml):
# the same phases and rule as endo_lift, its reward paying for the rear
# tire's height up to 0.5 m (endo_lift: 0.3 m). The higher the lift, the
# nearer the centre of mass comes to over the front contact when the
# balance takes over (docs/stunts.md, endo).
#   bikestunts-train task=endo_lift_high algo=cma policy=spline
defaults:
  - /task/endo_lift

task:
  name: endo_lift_high
  final_reward:
    - {outcome: max_rear_height_m, scale: 5.0, cap: 0.5}
    - {outcome: phases_completed}           # up through each phase: +1
    - {outcome: max_front_height_m, scale: -10.0, offset: 0.05}
