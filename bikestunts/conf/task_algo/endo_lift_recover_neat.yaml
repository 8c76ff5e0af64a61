# @package _global_
# endo_lift_recover with NEAT: the paper's 90 candidates, 20 generations,
# all of them run (about 4 min on 2 cores).
algo:
  generations: 20
  patience: null
