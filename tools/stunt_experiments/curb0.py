import numpy as np
from common import *
cfg = compose_cfg('curb')
cfg['task']['actions'] = ['steer_rate', 'rear_accel', 'torso_sagittal_target']
cfg['task']['horizon'] = 600
task, ph = rollout.build(cfg)
bal = Balance()
for seed in range(4):
  start_episode(task, ph, seed); bal.reset()
  log = []
  for k in range(600):
    a = np.zeros(3); a[0] = bal(ph)
    step(task, ph, a)
    fx = ph.named.data.xpos['bike/front_wheel'][0]; rx = ph.named.data.xpos['bike/rear_wheel'][0]
    fz = ph.named.data.xpos['bike/front_wheel'][2]; rz = ph.named.data.xpos['bike/rear_wheel'][2]
    log.append((task.context.time, fx, fz, rx, rz, ph.pitch(), ph.roll(), ph.rear_wheel_speed()))
    if task.fallen or task.diverged: break
  log = np.array(log)
  print('seed', seed, 'steps', len(log), 'fallen', task.fallen, 'max front hub z', log[:,2].max().round(3), 'final', np.round(log[-1], 3))
  for row in log[::25]: print('   ', np.round(row, 3))
