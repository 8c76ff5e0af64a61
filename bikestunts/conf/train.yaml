# bikestunts-train task=<name> policy=<name> algo=<name> evaluator=<name> seed=<n>
# Composes a run: the task (states, actions, rewards; it selects its bike and
# terrain and sets the rider's torque limits, Table 4) x policy x search x
# evaluation back-end. Any value can be overridden on the command line.
defaults:
  - _self_          # first: every config below may set this file's keys (a task_algo file its validation, an experiment its budget)
  - bike: road
  - terrain: flat
  - rider: adult
  - task: balance_steer
  - policy: neat
  - algo: neat
  - evaluator: process
  - optional task_algo: ${task}_${algo}   # per-combination overrides, if any
  - sim: default
  - experiment: null                      # ready-made studies (conf/experiment)

seed: 0
resume: false       # continue a killed run in the same output folder
time_limit_s: null  # stop once the run's wall time passes this many s (a budget; null: none)

validation:         # each generation's best, re-scored on the run's own
  candidates: 2     # fixed episodes, decide best-ever, patience, best.policy
  episodes: 6       # validation episodes (0: use each generation's values)


hydra:
  run:
    dir: outputs/${task.name}/${algo.name}/seed_${seed}
  sweep:
    dir: multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${task.name}/${algo.name}/seed_${seed}
  job:
    chdir: false
