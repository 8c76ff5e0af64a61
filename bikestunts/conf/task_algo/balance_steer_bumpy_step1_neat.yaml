# @package _global_
# balance_steer_bumpy_step1 with NEAT: as balance_steer_bumpy_neat.yaml (90
# candidates, 6 generations, all of them run).
algo:
  generations: 6
  patience: null
