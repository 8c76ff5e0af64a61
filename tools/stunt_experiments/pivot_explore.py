import sys, math, numpy as np
from common import *
cfg = compose_cfg('pivot')
cfg['task']['initial'] = {'speed': 3.0, 'speed_noise': 0.0, 'roll_noise': 0.0, 'roll_rate_noise': 0.0}
cfg['task']['rider'] = {'seated': True}
cfg['task']['horizon'] = 500
task, ph = rollout.build(cfg)
bal = Balance()
def run(steer_t=0.3, steer_dir=1.0, brake_t=0.1, lift_t=0.2, up=1.0, fwd=1.0, dur=0.3, verbose=False):
  start_episode(task, ph, 0); bal.reset()
  yaw_prev = ph.yaw(); yaw_up = 0; hr_max = 0; lifted = False; t_down = None
  for k in range(400):
    t = task.context.time
    a = np.zeros(4)
    if t < 0.5:
      a[0] = bal(ph); a[1] = -1
    else:
      task.targets.seated = False
      tau = t - 0.5
      a[0] = steer_dir if tau < steer_t else 0.0
      a[1] = 1.0 if tau >= brake_t else -1.0
      a[2] = up if lift_t <= tau < lift_t + dur else 0.0
      a[3] = fwd if lift_t <= tau < lift_t + dur else 0.0
    step(task, ph, a)
    y = ph.yaw(); dy = math.remainder(y - yaw_prev, 2 * math.pi); yaw_prev = y
    hr = states_lib.tire_height(ph, 'rear_wheel'); hr_max = max(hr_max, hr)
    if hr > 0.01: yaw_up += dy; lifted = True
    elif lifted and t_down is None and hr < 0.005: t_down = t
    if verbose and k % 5 == 0: print(f"{t:.2f} hr={hr:.2f} yaw={y:.2f} roll={ph.roll():.2f} pitch={ph.pitch():.2f} steer={ph.steer_angle():.2f} v={ph.forward_speed():.2f}")
    if task.fallen or task.diverged: break
  return dict(yaw_up=round(math.degrees(yaw_up)), hr_max=round(hr_max, 2), t_down=t_down, t_end=round(task.context.time, 2), fell=task.fallen)
if __name__ == '__main__':
  for steer_t in (0.2, 0.35):
    for lift_t in (0.1, 0.3):
      for dur in (0.2, 0.4):
        for up in (1.0, 0.0):
          print(steer_t, lift_t, dur, up, run(steer_t=steer_t, lift_t=lift_t, dur=dur, up=up))
