# @package _global_
# Back hop, second step (the paper's "training wheels", §7), on the normal
# 3 cm tires: back_hop's states and the four centre-of-mass states (ours,
# docs/mdp.md), the three pelvis rates and the torso's sideways lean (the
# wheelie's lateral action; ours, not Table 3's), and a reward for holding
# the centre of mass over the rear contact. Not learned yet: the best
# policy, CMA warm-started from back_hop_step1 through six stages, keeps
# the front up 4.5 s (2% of fresh episodes succeed) and falls sideways
# with the pelvis at its bound (docs/stunts.md, back hop).
#   bikestunts-train task=back_hop_step2 algo=cma
defaults:
  - /task/back_hop

task:
  name: back_hop_step2
  states: [roll, roll_rate, pitch, pitch_rate, pitch_error, pelvis_forward, pelvis_left, pelvis_up, com_ahead, com_forward_speed, com_left, com_left_speed]
  actions: [pelvis_forward_rate, pelvis_left_rate, pelvis_up_rate, torso_coronal_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}
    - {term: inverse, state: com_ahead, weight: 0.5, eps: 0.05}
    - {term: inverse, state: com_forward_speed, weight: 0.5, eps: 0.2}
    - {term: inverse, state: com_left, weight: 0.5, eps: 0.05}
