import sys, numpy as np
from common import *
cfg = compose_cfg('endo_lift')
cfg['task']['actions'] = ['steer_rate', 'front_brake', 'pelvis_up_target', 'pelvis_forward_target']
cfg['task']['horizon'] = 400
task, ph = rollout.build(cfg)
bal = Balance()
def run(brake, fwd, up, t0=0.5, dur=0.3, steer=True, verbose=False, seed=0):
  start_episode(task, ph, seed); bal.reset()
  task.targets.seated = True
  hmax, tmax = 0, None
  for k in range(300):
    t = task.context.time
    a = np.zeros(4)
    if steer: a[0] = bal(ph)
    if t >= t0:
      task.targets.seated = False
      if t < t0 + dur:
        a[1] = brake; a[3] = fwd; a[2] = up
      else:
        a[1] = -1; a[3] = 0; a[2] = 0
    else:
      a[1] = -1
    step(task, ph, a)
    h = states_lib.tire_height(ph, 'rear_wheel')
    if h > hmax: hmax, tmax = h, t
    if verbose and k % 5 == 0: print(f"{t:.2f} hr={h:.3f} hf={states_lib.tire_height(ph,'front_wheel'):.3f} pitch={ph.pitch():.2f} roll={ph.roll():.2f} v={ph.forward_speed():.2f}")
    if task.fallen or task.diverged: break
  return round(hmax, 3), tmax, round(task.context.time, 2), task.fallen
if __name__ == "__main__":
  for brake in (0.0, 1.0):
   for fwd in (1.0, -1.0):
     for up in (1.0, -1.0, 0.0):
       for dur in (0.2, 0.4):
         print(brake, fwd, up, dur, run(brake, fwd, up, dur=dur))
