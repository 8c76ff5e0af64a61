# @package _global_
# Tiny fixed_vs_evolving for tests: 3 algos x 1 seed, seconds per run.
#   bikestunts-train -m experiment=fixed_vs_evolving_smoke
defaults:
  - fixed_vs_evolving
  - override /evaluator: serial

algo:
  pop_size: 12
  generations: 4

task:
  horizon: 200
  episodes: 1

hydra:
  sweeper:
    params:
      algo: neat,neat_fixed,cma
      seed: '0'
