# @package _global_
# endo with CMA over the linear feedback policy, refined from
# zoo:endo_parts/start (the last of three earlier CMA searches, docs/
# stunts.md, endo) at sigma 0.15: 32 candidates x 3 episodes, 40
# generations, all of them run; each generation's best two re-scored on 10
# fixed validation episodes.
validation:
  candidates: 2
  episodes: 10
algo:
  initial: zoo:endo_parts/start
  sigma0: 0.15
  pop_size: 32
  generations: 40
  patience: null
