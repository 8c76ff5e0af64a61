# @package _global_
# The unicycle from rest (the paper, §6: "To start riding, the clown first
# pedals backward, which leans the unicycle to the front. He then
# accelerates until the actual speed matches the user-specified desired
# speed."): the unicycle task starting at 0 m/s, upright, the pedalling
# target at 0 and allowed down to -1 m/s (pedalling backward). The earlier
# one-step rolling-start policy (docs/policies/unicycle_one_step) does this
# start when given these initial states (docs/stunts.md: 100/100 up 10 s,
# backward for 0.2 s, then forward); the two-step zoo:unicycle does not:
#   bikestunts-eval policy=docs/policies/unicycle_one_step/best.policy
#     task.initial.speed=0.0 task.initial.speed_noise=0.0
#     task.initial.roll_noise=0.01 task.initial.roll_rate_noise=0.05
#     +task.rider.wheel_speed_min=-1.0
# Trained on this config itself (NEAT, 20 generations; also on the frozen
# unicycle_step1), the search found no policy that reached 2 m/s and
# stayed up (0 and 8 of 100).
defaults:
  - /task/unicycle

task:
  name: unicycle_start
  initial: {speed: 0.0, speed_noise: 0.0, roll_noise: 0.01, roll_rate_noise: 0.05}
  rider: {seated: true, wheel_speed_min: -1.0}
