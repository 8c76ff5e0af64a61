# @package _global_
# endo_lift with CMA over the lift spline: 24 parameters, a small population
# (docs/stunts.md).
algo:
  pop_size: 16
  sigma0: 0.4
  generations: 40
  patience: 5
task:
  episodes: 4
