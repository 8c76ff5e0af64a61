# @package _global_
# Figure 12 (§7) on the endo balance, as run for docs/learning.md: algo =
# neat, neat_fixed, cma (policy=linear) x seed = 0..4, 90 candidates x 20
# generations (the paper: 10 seeds x 50), every generation run, serial
# evaluation inside each run and two runs at a time on a 2-core machine:
#   bikestunts-train -m experiment=fig12_endo hydra.sweep.dir=study
#   bikestunts-plot root=study/endo_balance tag=value/validation out=fig12.png
# A run that stopped continues with resume=true (the same command).
defaults:
  - fixed_vs_evolving
  - override /task: endo_balance
  - override /evaluator: serial
  - override /hydra/launcher: joblib

algo:
  generations: 20

hydra:
  launcher:
    n_jobs: 2
  sweeper:
    params:
      algo: neat,neat_fixed,cma
      seed: 0,1,2,3,4
