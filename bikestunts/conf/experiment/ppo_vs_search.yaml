# @package _global_
# Beyond the paper (docs/learning.md): PPO (Stable-Baselines3) against NEAT
# and CMA on balance_steer, each run stopped by the same wall-clock budget.
#   bikestunts-train -m experiment=ppo_vs_search
# runs algo = ppo, neat, cma x seed = 0, 1, 2 (9 runs, one after the other)
# into multirun/<date>/balance_steer/<algo>/seed_<n>/; plot with
#   bikestunts-plot root=multirun/<date>/balance_steer x=wall_time tag=value/validation
# and score each run's best as of a time with tools/budget_curve.py.
defaults:
  - override /task: balance_steer

time_limit_s: 360   # s of wall time per run, whatever the algorithm

# The budget alone ends a run (no patience, no generation limit reached).
algo:
  patience: null
  generations: 100000

hydra:
  sweeper:
    params:
      algo: ppo,neat,cma
      seed: 0,1,2
