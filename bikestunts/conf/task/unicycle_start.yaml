# @package _global_
# The unicycle from rest (the paper, §6: "To start riding, the clown first
# pedals backward, which leans the unicycle to the front. He then
# accelerates until the actual speed matches the user-specified desired
# speed."): the unicycle task starting at 0 m/s, balanced, pedalling allowed
# down to -1 m/s (backward). The desired speed is a ramp: 0 until 0.5 s,
# then up to 2 m/s by 3.5 s (the success rule's mean |Δv_r| <= 0.3 is
# against it). zoo:unicycle_start is NEAT on the frozen zoo:unicycle (see its
# COMMAND: 40 generations, 4 x 20 validation episodes): 86% / 92%, pedalling
# backward first, then forward (docs/stunts.md). From the upright start of
# before (centre of mass 6.9 cm ahead of the contact) the learned start
# pedalled forward. With a constant 2 m/s desired speed from rest, no search
# found a policy that reached 2 m/s and stayed up (0, 8 and 32 of 100).
defaults:
  - /task/unicycle

task:
  name: unicycle_start
  # At rest and at static balance: the frame leans back 0.0857 rad about the
  # hub, which puts the centre of mass of clown and unicycle over the contact
  # (upright, it is 6.9 cm ahead of it), ± 0.01 rad.
  initial: {speed: 0.0, speed_noise: 0.0, roll_noise: 0.01, roll_rate_noise: 0.05, pitch: 0.0857, pitch_noise: 0.01}
  rider: {seated: true, wheel_speed_min: -1.0}
  commands:
    rear_wheel_speed: {kind: ramp, value: 0.0, high: 2.0, start: 0.5, ramp: 3.0}
