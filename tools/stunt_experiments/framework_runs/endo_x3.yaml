# @package _global_
# SCRATCH: endo (zoo:endo_lift_high replayed), then CMA over a linear
# feedback policy with the pelvis forward as a third action, the front wheel
# speed as a state and a roll term (the wheelie's fix).
defaults:
  - /task/endo

task:
  name: endo_x3
  states: [handlebar, roll, roll_rate, pitch, pitch_rate, pitch_error, front_wheel_speed]
  actions: [steer_rate, front_brake]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}
    - {term: inverse, state: roll, weight: 1.0, eps: 0.1}
  commands:
    pitch: {kind: constant, value: -0.58}
