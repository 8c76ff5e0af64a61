import sys, json, numpy as np
sys.path.insert(0, '/tmp/stunts')
import hop_stunt
from common import *
theta = np.load(sys.argv[1])
for sit in (False, True):
  for lat_land in (False, True):
    for g0 in (-0.5, -0.3, -0.8):
      cfg = hop_stunt.make_cfg(lat_fb='fixed', lat_gains=[g0, 0.0], sit_after=sit, lat_land=lat_land); task, ph = rollout.build(cfg); hop_stunt.setup(cfg, task, ph)
      res = [hop_stunt.episode(task, ph, theta, s) for s in (1000000, 1000001, 1000002, 1000003)]
      print('sit' if sit else 'stand', 'latland' if lat_land else '-', g0, [round(r[0], 2) for r in res], [(round(r[1]['max_roll'], 2), round(r[1]['max_dyaw'], 2), r[1]['clean'], round(r[1]['up_after'], 2)) for r in res])
