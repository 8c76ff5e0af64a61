"""Scripted hop on flat ground: where do the roll and yaw in the air come from?"""
import sys, math, numpy as np
from common import *
cfg = compose_cfg('bunny_hop', ['terrain=flat'])
cfg['task']['actions'] = ['steer_rate', 'pelvis_up_target', 'pelvis_forward_target', 'pelvis_left_target']
cfg['task']['initial'] = {'speed': 4.0, 'speed_noise': 0.0, 'roll_noise': 0.0, 'roll_rate_noise': 0.0}
cfg['task']['rider'] = {'seated': True}
cfg['task']['horizon'] = 400
import json
if len(sys.argv) > 1: cfg['rider']['torque_limits'].update(json.loads(sys.argv[1]))
task, ph = rollout.build(cfg)
bal = Balance()
def run(t_hop, steer='balance', crouch=0.3, up=0.25, verbose=False, pedal=True):
  start_episode(task, ph, 0); bal.reset()
  out = dict(rollmax=0, yawmax=0, air=0, steer_max=0)
  yaw0 = None
  for k in range(300):
    t = task.context.time
    if t >= 0.2: task.targets.seated = False
    a = np.zeros(4); a[0] = bal(ph)
    if t >= t_hop - crouch - 0.05:
      if yaw0 is None: yaw0 = ph.yaw(); crank0 = ph.crank_angle() % (2 * math.pi)
      if not pedal: task.targets.wheel_speed = None
      if steer == 'hold': a[0] = 0.0
      if t < t_hop: a[1] = -1.0
      elif t < t_hop + up: a[1] = 1.0
      else: a[1] = 0.0
    step(task, ph, a)
    if yaw0 is not None:
      out['rollmax'] = max(out['rollmax'], abs(ph.roll())); out['yawmax'] = max(out['yawmax'], abs(ph.yaw() - yaw0))
      out['steer_max'] = max(out['steer_max'], abs(ph.steer_angle()))
      out['air'] = max(out['air'], min(states_lib.tire_height(ph, 'front_wheel'), states_lib.tire_height(ph, 'rear_wheel')))
    if verbose and k % 4 == 0: print(f"{t:.2f} roll={ph.roll():.2f} yaw={ph.yaw():.2f} steer={ph.steer_angle():.2f} hf={states_lib.tire_height(ph,'front_wheel'):.2f} hr={states_lib.tire_height(ph,'rear_wheel'):.2f}")
    if task.fallen or task.diverged: break
  out['t_end'] = round(task.context.time, 2); out['crank0'] = round(crank0, 2)
  return {k: round(float(v), 2) for k, v in out.items()}
for steer in ('balance', 'hold'):
  for pedal in (True, False):
    for t_hop in (0.8, 0.95, 1.1, 1.25):
      print(steer, 'pedal' if pedal else 'coast', t_hop, run(t_hop, steer, pedal=pedal))
