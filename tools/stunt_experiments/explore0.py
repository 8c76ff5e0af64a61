import time, numpy as np
from common import *
for task in ['curb', 'endo_lift', 'pivot', 'bunny_hop']:
  cfg = compose_cfg(task)
  t, ph = rollout.build(cfg)
  class Zero:
    def act(self, t, obs): return np.zeros(len(cfg['task']['actions']))
  t0 = time.time()
  task_ = t
  print(task, 'states', cfg['task']['states'], 'actions', cfg['task']['actions'])
  rw = ph.named.data.xpos['bike/rear_wheel'].copy(); fw = ph.named.data.xpos['bike/front_wheel'].copy()
  ep = rollout.run_episode(t, ph, Zero(), 0)
  print('  after: rear', ph.named.data.xpos['bike/rear_wheel'], 'front', ph.named.data.xpos['bike/front_wheel'], ep.steps, ep.ret, ep.fallen, 'wall', time.time()-t0)
  t.initialize_episode(ph)
  print('  start rear', ph.named.data.xpos['bike/rear_wheel'], 'front', ph.named.data.xpos['bike/front_wheel'])
  print('  seated', t.targets.seated, 'wheel_speed', t.targets.wheel_speed, 'brake limit', ph.brake_limit('front'))
