# @package _global_
# high_wheeler with CMA over the linear feedback policy (algo=cma selects
# policy=linear: a = tanh(W obs + b) on the stunt's four states, 5
# parameters), a small population: 16 candidates x 3 episodes, 10
# generations, all of them run (docs/stunts.md, high wheeler).
algo:
  pop_size: 16
  sigma0: 0.5
  generations: 10
  patience: null
