import sys, numpy as np
from common import *
cfg = compose_cfg('pivot')
cfg['task']['initial'] = {'speed': float(sys.argv[1]), 'speed_noise': 0.2, 'roll_noise': 0.03, 'roll_rate_noise': 0.3}
task, ph = rollout.build(cfg)
bal = Balance()
acts = cfg['task']['actions']
for seated in (True, False):
  for ctl in ('neat', 'lean', 'none'):
    ups = []
    for seed in range(10):
      start_episode(task, ph, seed); bal.reset()
      task.targets.seated = seated
      n = 0
      for k in range(800):
        a = np.zeros(len(acts))
        if ctl == 'neat': a[0] = bal(ph)
        elif ctl == 'lean':
          from bikestunts.framework.rider.controllers import LeanSteer
          task.targets.handlebar = LeanSteer()(ph.roll(), ph.roll_rate())
        step(task, ph, a)
        if task.fallen or task.diverged: break
        n += 1
      ups.append(n * 0.01)
    print('seated', seated, ctl, 'upright s', np.round(ups, 2))
