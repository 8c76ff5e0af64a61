# @package _global_
# The wheelie's first step of two-step learning (the paper's "training
# wheels", §7): longitudinal balance only, by pedalling, on tires widened to
# 20 cm so that the BMX cannot fall sideways. The second step is the
# wheelie itself on the normal tires, with this network frozen:
#   bikestunts-train task=wheelie algo.freeze=<this run>/best.policy
# (docs/learning.md, two-step learning).
defaults:
  - /task/wheelie

bike:
  rear_wheel: {tire_width: 0.2}
  front_wheel: {tire_width: 0.2}

task:
  name: wheelie_step1
  states: [pitch, pitch_rate, pitch_error, rear_wheel_speed]
  actions: [rear_accel]
