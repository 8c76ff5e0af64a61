# @package _global_
# pivot_balance with NEAT: the paper's 90 candidates, 11 generations, all of
# them run (as balance_steer_neat.yaml).
algo:
  generations: 11
  patience: null
