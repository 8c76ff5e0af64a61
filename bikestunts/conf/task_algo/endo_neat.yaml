# @package _global_
# endo with NEAT: the paper's 90 candidates, 40 generations, all of them run
# (about 15 min on one core; the value still rose at 40).
algo:
  generations: 40
  patience: null
