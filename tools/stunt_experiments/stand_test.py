"""Standing balance on the BMX after standing up from seated riding (frozen NEAT steering)."""
import sys, numpy as np
from common import *
task_name = sys.argv[1] if len(sys.argv) > 1 else 'bunny_hop'
speed = float(sys.argv[2]) if len(sys.argv) > 2 else 4.0
cfg = compose_cfg(task_name, ['terrain=flat'])
cfg['task']['initial'] = {'speed': speed, 'speed_noise': 0.2, 'roll_noise': 0.02, 'roll_rate_noise': 0.2}
cfg['task']['rider'] = {'seated': True}
cfg['task']['horizon'] = 600
task, ph = rollout.build(cfg)
bal = Balance()
na = len(cfg['task']['actions'])
for mode in ('stand_at_1', 'stand_at_1_sit_at_2.5', 'seated'):
  ups = []
  for seed in range(8):
    start_episode(task, ph, seed); bal.reset()
    n = 0
    for k in range(600):
      t = task.context.time
      if mode.startswith('stand') and t >= 1.0: task.targets.seated = False
      if mode.endswith('sit_at_2.5') and t >= 2.5: task.targets.seated = True
      task.targets.handlebar += 0  # NEAT drives steer through targets below
      s = bal(ph)
      task.targets.handlebar = float(np.clip(task.targets.handlebar + 3.0 * s * 0.01, -1, 1))
      step(task, ph, np.zeros(na))
      if task.fallen or task.diverged: break
      n += 1
    ups.append(n * 0.01)
  print(task_name, speed, mode, np.round(ups, 2))
