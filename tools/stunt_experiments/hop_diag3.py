"""Level cranks + freewheel before the hop vs pedalling through it."""
import sys, math, json, numpy as np
from common import *
cfg = compose_cfg('bunny_hop', ['terrain=flat'])
cfg['task']['actions'] = ['steer_rate', 'pelvis_up_target', 'pelvis_forward_target', 'pelvis_left_target']
cfg['task']['initial'] = {'speed': 4.0, 'speed_noise': 0.0, 'roll_noise': 0.0, 'roll_rate_noise': 0.0}
cfg['task']['rider'] = {'seated': True}
cfg['task']['horizon'] = 400
if len(sys.argv) > 1: cfg['rider']['torque_limits'].update(json.loads(sys.argv[1]))
task, ph = rollout.build(cfg)
bal = Balance()
def pedal_dz():
  return ph.named.data.site_xpos['bike/pedal_left'][2] - ph.named.data.site_xpos['bike/pedal_right'][2]
def run(t_min, level=True, crouch=0.3, up=0.25, steer='hold', verbose=False, seed=0):
  start_episode(task, ph, seed); bal.reset()
  out = dict(rollmax=0, yawmax=0, air=0, steer_max=0)
  t_hop = None; yaw0 = None; prev = pedal_dz()
  for k in range(300):
    t = task.context.time
    if t >= 0.2: task.targets.seated = False
    dz = pedal_dz()
    if t_hop is None and t >= t_min:
      if not level or (prev * dz <= 0):       # pedals level: release the chain here
        t_hop = t + crouch + 0.05
        if level:
          ph.set_chain(False); task.targets.wheel_speed = None
        yaw0 = ph.yaw(); out['dz0'] = dz
    prev = dz
    a = np.zeros(4); a[0] = bal(ph)
    if t_hop is not None:
      if steer == 'hold': a[0] = 0.0
      if t < t_hop - 0.05: a[1] = 0.0
      elif t < t_hop: a[1] = -1.0
      elif t < t_hop + up: a[1] = 1.0
      else: a[1] = 0.0
    step(task, ph, a)
    if yaw0 is not None:
      out['rollmax'] = max(out['rollmax'], abs(ph.roll())); out['yawmax'] = max(out['yawmax'], abs(ph.yaw() - yaw0))
      out['steer_max'] = max(out['steer_max'], abs(ph.steer_angle()))
      out['air'] = max(out['air'], min(states_lib.tire_height(ph, 'front_wheel'), states_lib.tire_height(ph, 'rear_wheel')))
    if verbose and k % 4 == 0: print(f"{t:.2f} roll={ph.roll():.2f} yaw={ph.yaw():.2f} steer={ph.steer_angle():.2f} hf={states_lib.tire_height(ph,'front_wheel'):.2f} hr={states_lib.tire_height(ph,'rear_wheel'):.2f} dz={pedal_dz():.3f}")
    if task.fallen or task.diverged: break
  out['t_end'] = round(task.context.time, 2); out['t_hop'] = t_hop
  return {k: round(float(v), 3) for k, v in out.items()}
if __name__ == '__main__':
  for level in (True, False):
    for t_min in (0.5, 0.7, 0.9, 1.1):
      print('level' if level else 'pedal', t_min, run(t_min, level))
