# @package _global_
# The default run (`bikestunts-train` with no arguments) is sized to finish
# in under 5 minutes on a 2-core machine: at most 11 generations of the
# paper's 90 candidates (the paper's 50 stay the default for other tasks;
# `algo.generations=50` restores them here). See docs/learning.md.
algo:
  generations: 11
