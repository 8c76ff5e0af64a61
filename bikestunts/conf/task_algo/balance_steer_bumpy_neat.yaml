# @package _global_
# balance_steer_bumpy with NEAT: the paper's 90 candidates, 6 generations, all
# of them run (as balance_steer_neat.yaml). The zoo policy is generation 5's
# best; 6 more generations found none better on the validation episodes.
algo:
  generations: 6
  patience: null
