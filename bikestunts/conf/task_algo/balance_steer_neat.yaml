# @package _global_
# The default run (`bikestunts-train` with no arguments) is sized to finish
# in under 60 s on a 2-core machine: 7 generations of the paper's 90
# candidates, all of them run (no patience). Seeds 0, 1, 2 score 97%, 96%
# and 95% on 100 fresh episodes (docs/performance.md). The paper's 50
# generations and patience 3 stay the defaults for other tasks;
# `algo.generations=50 algo.patience=3` restores them here. See
# docs/learning.md.
algo:
  generations: 7
  patience: null
