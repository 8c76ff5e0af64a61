import sys, json, numpy as np
sys.path.insert(0, '/tmp/stunts')
import hop_stunt
from common import *
theta = np.load(sys.argv[1])
for td in (1.9, 1.95, 2.0, 2.05, 2.1, 2.2, 2.3):
  cfg = hop_stunt.make_cfg(trigger_d=td); task, ph = rollout.build(cfg); hop_stunt.setup(cfg, task, ph)
  rolls = []
  crank = []
  def rec(task, ph, phase):
    if phase == 'hop': rolls.append(ph.roll())
    if phase == 'hop' and len(rolls) == 1: crank.append(ph.crank_angle() % (2*np.pi))
  ret, m = hop_stunt.episode(task, ph, theta, 1000000, recorder=rec)
  rolls = np.array(rolls)
  print(td, 'crank at trigger %.2f' % crank[0], 'roll min %.2f max %.2f' % (rolls.min(), rolls.max()), 'ret %.2f' % ret, m['cross_front'], m['cross_rear'], m['fell'])
