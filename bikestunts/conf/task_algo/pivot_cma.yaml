# @package _global_
# pivot with CMA over the pivot phase's spline (4 knots per action over
# 0.3 s), refined from zoo:pivot_parts/turn (an earlier CMA search's spline,
# docs/stunts.md), sigma 0.01: 16 candidates x 6 episodes, 20 generations,
# all of them run; each generation's best two re-scored on 100 fixed
# validation episodes (the outcome jumps with the approach speed, in bands
# 0.002-0.004 m/s wide, so fewer validation episodes crown a lucky one).
policy:
  horizon: 0.3
validation:
  candidates: 2
  episodes: 100
algo:
  initial: zoo:pivot_parts/turn
  sigma0: 0.01
  pop_size: 16
  generations: 20
  patience: null
