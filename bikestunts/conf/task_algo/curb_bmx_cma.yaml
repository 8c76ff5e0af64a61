# @package _global_
# As curb_cma.yaml (a task's task_algo file is not inherited by the tasks
# built on it).
algo:
  pop_size: 16
  sigma0: 0.4
  generations: 40
  patience: 5
task:
  episodes: 8
