# @package _global_
# Endo balance (balance-driven; Table 3 "endo (balance)", Figure 12's task):
# the zoo's endo lift is replayed frozen up to the end of its lift, then
# the searched feedback controller holds the BMX on its front wheel on the
# 2.5° downhill with Table 3's states and actions: the front brake for
# the pitch, the handlebar toward the lean. The phase, and the episode,
# end when the rear tire comes back down (or after 10 s), so the return
# counts the time on the front wheel. The paper's desired pitch is not
# given; -0.45 rad did best of -0.3 to -0.55 (docs/stunts.md, endo).
#   bikestunts-train task=endo_balance
defaults:
  - /task/endo_lift

task:
  name: endo_balance
  states: [handlebar, roll, roll_rate, pitch, pitch_rate, pitch_error]
  actions: [steer_rate, front_brake]
  reward:   # eq. 3 while on the front wheel, and the pitch regularizer
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}
  final_reward: []
  commands:
    pitch: {kind: constant, value: -0.45}
  phases:
    - {replay: zoo:endo_lift, until: lift}
    - name: balance     # the pelvis stays where the lift left it
      end: {signal: rear_tire_height, below: 0.02, time: 10.0}
  horizon: 1200
  episodes: 3
  success:              # the lift's rule, and the rear tire up 5 s after the
    upright_steps: 0    # lift (its run starts 0.2-0.3 s before the balance)
    at_least: {max_rear_height_m: 0.2, phases_completed: 2, rear_up_s: 5.5}
    at_most: {max_front_height_m: 0.05}
