# @package _global_
# pivot with CMA over the pivot phase's spline (4 knots per action over
# 0.3 s), refined from zoo:pivot_parts/turn (an earlier CMA search's spline,
# docs/stunts.md), sigma 0.02: 16 candidates x 6 episodes, 20 generations,
# all of them run; each generation's best two re-scored on 20 fixed
# validation episodes.
policy:
  horizon: 0.3
validation:
  candidates: 2
  episodes: 20
algo:
  initial: zoo:pivot_parts/turn
  sigma0: 0.02
  pop_size: 16
  generations: 20
  patience: null
