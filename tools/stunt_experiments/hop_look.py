import sys, json, numpy as np
sys.path.insert(0, '/tmp/stunts')
import hop_stunt
from common import *
theta = np.load(sys.argv[1]); kw = json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
cfg = hop_stunt.make_cfg(**kw); task, ph = rollout.build(cfg); hop_stunt.setup(cfg, task, ph)
rows = []
def rec(task, ph, phase):
  k = round(task.context.time * 100)
  if k % 3 == 0:
    f = ph.named.data.xpos['bike/front_wheel']; r = ph.named.data.xpos['bike/rear_wheel']
    print(f"{task.context.time:.2f} {phase:8s} fx={f[0]-6:.2f} fz={f[2]:.2f} rx={r[0]-6:.2f} rz={r[2]:.2f} pitch={ph.pitch():.2f} roll={ph.roll():.2f} yaw={ph.yaw():.2f} steer={ph.steer_angle():.2f} pel={np.round(task.targets.pelvis,3)} v={ph.forward_speed():.2f}")
for s in (1000000, 1000001):
  print(hop_stunt.episode(task, ph, theta, s, recorder=rec if s == 1000000 else None))
p = hop_stunt.G['factory'].build(theta); print(np.round(p.times, 2)); print(np.round(p.values, 2))
