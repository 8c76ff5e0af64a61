# @package _global_
# Figure 12 (§7): fixed vs evolving topology on balance_steer.
#   bikestunts-train -m experiment=fixed_vs_evolving
# runs algo = neat, neat_fixed, cma x seed = 0, 1, 2 (9 runs) into
# multirun/<date>/balance_steer/<algo>/seed_<n>/; plot with
#   bikestunts-plot root=multirun/<date>/balance_steer out=fig12.png
# The policy follows the algo (conf/algo/cma.yaml): neat and neat_fixed evolve
# NEAT networks (policy=neat); cma optimizes policy=linear, the paper's fixed
# parametrization of Figure 12 Left (direct input -> output connections, no
# hidden nodes: a = tanh(W obs + b), a linear-like controller).
# The paper's Figure 12 is on the endo balance task; this study defaults to
# balance_steer (the default task, seconds per generation). Add
# task=endo_balance for the paper's task (its folder is then endo_balance/).
# The paper uses 50 generations x 90 individuals (conf/algo defaults) and 10
# seeds; override algo.generations / algo.pop_size / seed for smaller studies.
defaults:
  - override /task: balance_steer

# Every run goes the full number of generations, so the curves compare
# like with like (the everyday default stops after 3 without a new best).
algo:
  patience: null

hydra:
  sweeper:
    params:
      algo: neat,neat_fixed,cma
      seed: 0,1,2
