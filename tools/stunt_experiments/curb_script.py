import sys, numpy as np
from common import *
cfg = compose_cfg('curb')
cfg['task']['actions'] = ['steer_rate', 'rear_accel', 'torso_sagittal_target']
cfg['task']['horizon'] = 600
task, ph = rollout.build(cfg)
bal = Balance()
CX = cfg['terrain']['distance']
def run(lean_start_d, lean, dur, accel, seed=0, verbose=False):
  start_episode(task, ph, seed); bal.reset()
  t_ev = None; fclimb = rclimb = None
  for k in range(500):
    fx = ph.named.data.xpos['bike/front_wheel'][0]; rx = ph.named.data.xpos['bike/rear_wheel'][0]
    if t_ev is None and fx >= CX - lean_start_d: t_ev = task.context.time
    a = np.zeros(3); a[0] = bal(ph)
    if t_ev is not None:
      tau = task.context.time - t_ev
      if tau < dur: a[2] = lean / 0.6; a[1] = accel
    step(task, ph, a)
    fz = ph.named.data.xpos['bike/front_wheel'][2]; rz = ph.named.data.xpos['bike/rear_wheel'][2]
    if fclimb is None and fx > CX + 0.05 and fz > 0.12 + 0.30: fclimb = task.context.time
    if rclimb is None and rx > CX + 0.05 and rz > 0.12 + 0.30: rclimb = task.context.time
    if verbose and k % 10 == 0: print(f"{task.context.time:.2f} fx={fx-CX:.2f} fz={fz:.3f} rx={rx-CX:.2f} rz={rz:.3f} pitch={ph.pitch():.2f} roll={ph.roll():.2f} v={ph.rear_wheel_speed():.2f}")
    if task.fallen or task.diverged: break
    if rclimb and task.context.time > rclimb + 3: break
  return fclimb, rclimb, task.context.time, task.fallen
if __name__ == "__main__":
  for d in (0.6, 0.9, 1.2, 1.5):
   for lean in (-0.6, -0.4):
     for dur in (0.2, 0.35):
       for acc in (0.0, 1.0):
         print(d, lean, dur, acc, run(d, lean, dur, acc))
