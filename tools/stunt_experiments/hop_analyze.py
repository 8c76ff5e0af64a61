import sys, json, math, numpy as np
sys.path.insert(0, '/tmp/stunts')
import hop_stunt
from common import *
theta = np.load(sys.argv[1]); kw = json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
n = int(sys.argv[3]) if len(sys.argv) > 3 else 12
cfg = hop_stunt.make_cfg(**kw); task, ph = rollout.build(cfg); hop_stunt.setup(cfg, task, ph)
for s in range(1000000, 1000000 + n):
  st = {}
  def rec(task, ph, phase):
    t = task.context.time
    hf = states_lib.tire_height(ph, 'front_wheel'); hr = states_lib.tire_height(ph, 'rear_wheel')
    if phase == 'hop' and 'trig' not in st: st['trig'] = (round(ph.yaw(), 2), round(ph.roll(), 2), round(ph.roll_rate(), 2), round(ph.steer_angle(), 2))
    if phase != 'approach' and 'takeoff' not in st and min(hf, hr) > 0.10: st['takeoff'] = (round(t, 2), round(ph.yaw(), 2), round(ph.roll(), 2), round(ph.roll_rate(), 2), round(ph.steer_angle(), 2))
    if 'takeoff' in st and 'touch' not in st and min(hf, hr) < 0.005: st['touch'] = (round(t, 2), round(ph.yaw(), 2), round(ph.roll(), 2), round(ph.roll_rate(), 2), round(ph.steer_angle(), 2), 'f' if hf < hr else 'r')
  ret, m = hop_stunt.episode(task, ph, theta, s, recorder=rec)
  print(s, 'succ', m['success'], 'clean', m['clean'], 'trig(yaw,roll,steer)', st.get('trig'), 'takeoff(t,yaw,roll,rr,steer)', st.get('takeoff'), 'touch', st.get('touch'), 'land', m['t_land'], 'end', round(m['t_end'], 2))
