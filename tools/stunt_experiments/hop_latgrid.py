import sys, json, numpy as np
sys.path.insert(0, '/tmp/stunts')
import hop_stunt
from common import *
theta = np.load(sys.argv[1])
base = json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
for g0 in (-0.5, 0.0, 0.5):
  for g1 in (-0.5, 0.0, 0.5):
    cfg = hop_stunt.make_cfg(lat_fb='fixed', lat_gains=[g0, g1], **base); task, ph = rollout.build(cfg); hop_stunt.setup(cfg, task, ph)
    res = [hop_stunt.episode(task, ph, theta, s) for s in (1000000, 1000001, 1000002)]
    print(g0, g1, [round(r[0], 2) for r in res], [(round(r[1]['max_roll'], 2), round(r[1]['max_dyaw'], 2), r[1]['clean'], round(r[1]['up_after'], 2)) for r in res])
