# @package _global_
# wheelie with CMA over the linear feedback policy (algo=cma selects
# policy=linear: a = tanh(W obs + b), 8 states -> 2 actions, 18 parameters):
# 32 candidates x 3 episodes, 60 generations, all of them run
# (docs/stunts.md, wheelie).
task:
  episodes: 3
algo:
  pop_size: 32
  generations: 60
  patience: null
