# @package _global_
# curb with CMA over the lift spline: 16 parameters, a small population
# (docs/stunts.md). 8 episodes a candidate: at the 1/300 s physics, 4 let a
# candidate that climbs 85% of the time score the maximum (6.5) and win by
# patience (tools/stunt_experiments/framework_runs/curb_retune.md).
algo:
  pop_size: 16
  sigma0: 0.4
  generations: 40
  patience: 5
task:
  episodes: 8
