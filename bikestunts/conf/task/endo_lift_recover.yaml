# @package _global_
# A learned recovery controller after the endo lift (beyond the paper,
# issue 14; the paper suggests "intermediate controllers" to chain stunts).
# The zoo's endo lift is replayed frozen up to the end of its lift phase;
# then a searched balance controller, on balance_steer's states and action
# so that the ride can run it, brings the BMX back upright and straight
# from the states the lift leaves, with the brake off and the rider
# standing as the endo's own last phase has them. The endo lift's own last
# phase gives that job to the road bike's balance_steer, which loses 3 of
# the 20 chain_bmx runs there (docs/interactive.md). Flat ground: the
# chains ride the endo on the flat.
#   bikestunts-train task=endo_lift_recover
defaults:
  - /task/endo_lift
  - override /terrain: flat

task:
  name: endo_lift_recover
  states: [handlebar, handlebar_error, roll, roll_rate, yaw_rate]
  actions: [steer_rate]
  reward:                 # balance_steer's, and stop turning
    - {term: upright}
    - {term: inverse, state: handlebar_error, weight: 0.2, eps: 0.05}
    - {term: inverse, state: yaw_rate, weight: 0.1, eps: 0.1}
  final_reward: []
  phases:
    - {replay: zoo:endo_lift, until: lift}
    - name: recover       # the searched controller; brake off, pelvis home
      hold: {front_brake: -1.0, pelvis_up_target: 0.0, pelvis_forward_target: 0.0}
      end: {time: 3.0}
  horizon: 500           # a cap: the phases end it at 4.5 s
  episodes: 3
  success:                # the lift done, settled for the last second
    upright_steps: 0
    at_least: {max_rear_height_m: 0.2, phases_completed: 3, settled_s: 1.0}
    at_most: {max_front_height_m: 0.05}
