# @package _global_
# bunny_hop with CMA over the hop spline (2 actions x 4 points over 1 s: 16
# parameters), a small population.
algo:
  pop_size: 16
  sigma0: 0.4
  generations: 40
  patience: 12
task:
  episodes: 4
