# @package _global_
# stairs with NEAT: the paper's 90 candidates, 12 generations, all of them
# run (as balance_steer_neat.yaml).
algo:
  generations: 12
  patience: null
