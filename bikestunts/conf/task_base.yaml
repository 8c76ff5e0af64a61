# @package _global_
# What every task shares: each conf/task/<name>.yaml starts from this file
# (`- /task_base`, first in its defaults list) and says only what differs.
# A task must set the ??? keys. It lives outside conf/task/ so that it is not
# itself a task.

rider:
  torque_limits:   # Table 4, balance and steering (flat) (N m); a task lists
    wrist: 50.0    # the joints whose limit differs in its row
    elbow: 150.0
    scapula: 200.0
    shoulder: 550.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 500.0

task:
  name: ???
  states: ???            # Table 1 names (docs/mdp.md)
  actions: ???           # Table 2 names
  action_ranges: {}      # {action: [low, high]}: physical range at normalized -1/+1, if not actions.py's
  reward: ???            # reward terms
  horizon: 1000          # control steps of 0.01 s
  control_dt: 0.01       # s
  episodes: 3            # K initial states per evaluation
  initial: {}            # speed, roll, roll rate: value ± noise (tasks/base.py)
  commands: {}
  rider: {seated: true}
  termination: {max_roll: 0.8, max_pitch: 1.2, ground_contact: true}
