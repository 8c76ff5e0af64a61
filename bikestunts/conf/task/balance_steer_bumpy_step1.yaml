# @package _global_
# The first of balance_steer_bumpy's two runs: the bumpy task itself, under
# its own name so that the zoo keeps both. zoo:balance_steer_bumpy starts
# from this run's policy (algo.initial=zoo:balance_steer_bumpy_step1) and
# refines it with more episodes a candidate and smaller weight steps
# (docs/stunts.md). On its own: 89% / 96% on a held-out field.
defaults:
  - /task/balance_steer_bumpy

task:
  name: balance_steer_bumpy_step1
