# @package _global_
# Back hop, first step (the paper's "training wheels", §7): the fore-aft hop
# balance alone, on 20 cm tires that keep the BMX from falling sideways,
# with the centre of mass over the rear contact as two more states (ours,
# not Table 1's: docs/mdp.md) and a reward for holding it there. With them
# CMA learned this step (57% of fresh episodes up 10 s with 3+ hops on the
# wide tires); without them, 0% (docs/stunts.md, back hop).
#   bikestunts-train task=back_hop_step1 algo=cma
defaults:
  - /task/back_hop

bike:
  rear_wheel: {tire_width: 0.2}
  front_wheel: {tire_width: 0.2}

task:
  name: back_hop_step1
  states: [pitch, pitch_rate, pitch_error, pelvis_forward, pelvis_up, com_ahead, com_forward_speed]
  actions: [pelvis_forward_rate, pelvis_up_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}
    - {term: inverse, state: com_ahead, weight: 0.5, eps: 0.05}
    - {term: inverse, state: com_forward_speed, weight: 0.5, eps: 0.2}
