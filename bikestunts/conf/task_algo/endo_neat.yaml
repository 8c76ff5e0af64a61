# @package _global_
# endo with NEAT: the paper's 90 candidates, 40 generations, all of them run
# (about 15 min on one core with Table 3's states, before the torso lever;
# the value still rose at 40). The zoo's endo is CMA's (task_algo/endo_cma).
algo:
  generations: 40
  patience: null
