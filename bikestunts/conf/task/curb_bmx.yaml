# @package _global_
# The curb lift (conf/task/curb.yaml) on the BMX: the third BMX stunt of
# the chained courses (course=chain_bmx: bunny hop, endo lift, curb lift;
# docs/interactive.md). Same phases, rewards and success; the BMX's Table 4
# limits are task_base's.
#   bikestunts-train task=curb_bmx algo=cma policy=spline
defaults:
  - /task/curb
  - override /bike: bmx

task:
  name: curb_bmx
