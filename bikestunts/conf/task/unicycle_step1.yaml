# @package _global_
# The unicycle's first step of two-step learning (the paper's "training
# wheels", §7): fore-aft balance and the desired speed only, by pedalling,
# on a tire widened to 20 cm so that the lateral balance matters less. The
# second step is the unicycle itself on its 3 cm tire, with this network
# frozen, adding the lean states and the torso twist:
#   bikestunts-train task=unicycle algo.freeze=<this run>/best.policy
# (docs/learning.md, two-step learning; docs/stunts.md, unicycle).
defaults:
  - /task/unicycle

bike:
  rear_wheel: {tire_width: 0.2}

task:
  name: unicycle_step1
  states: [pitch, pitch_rate, rear_wheel_speed, rear_wheel_speed_error]
  actions: [rear_accel]
