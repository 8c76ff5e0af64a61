# @package _global_
# wheelie with CMA over the linear feedback policy (algo=cma selects
# policy=linear: a = tanh(W obs + b), 8 states -> 2 actions, 18 parameters):
# 32 candidates x 3 episodes, 60 generations, all of them run; each
# generation's best two re-scored on 20 fixed validation episodes, which
# pick best.policy (with 6, a run kept an 85% policy over a 95% one;
# docs/stunts.md, wheelie).
task:
  episodes: 3
validation:
  episodes: 20
algo:
  pop_size: 32
  generations: 60
  patience: null
