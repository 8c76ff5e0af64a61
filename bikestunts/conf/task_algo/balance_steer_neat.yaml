# @package _global_
# The default run (`bikestunts-train` with no arguments) is sized to finish
# in under 5 minutes on a 2-core machine: 11 generations of the paper's 90
# candidates, all of them run (no patience: on this budget a seed that
# plateaus for 3 generations still improves later). The paper's 50
# generations and patience 3 stay the defaults for other tasks;
# `algo.generations=50 algo.patience=3` restores them here. See
# docs/learning.md.
algo:
  generations: 11
  patience: null
