# @package _global_
# unicycle_start with NEAT: as unicycle_neat.yaml (90 candidates, 20
# generations, no patience).
algo:
  generations: 20
  patience: null
