# @package _global_
# unicycle with NEAT: the paper's 90 candidates, 20 generations, all of them
# run (no patience), as balance_steer_neat.yaml. See docs/stunts.md.
algo:
  generations: 20
  patience: null
