"""Endo lift (BMX, 2.5 deg downhill): seated approach (balance) -> stand +
spline lift (front_brake, pelvis_up_target, pelvis_forward_target), steering by
the frozen balance policy -> recovery check (brake off, default pose).

Task actions: [steer_rate, front_brake, pelvis_up_target, pelvis_forward_target].
"""
import numpy as np
from common import *

T_TRIGGER = 0.5     # s of seated riding before the lift
LIFT_H = 1.0        # s: spline horizon = the lift phase
RECOVER = 1.0       # s: check after the lift phase (brake off, pelvis home)
POINTS = 4
H_TARGET = 0.20
H_CAP = 0.30        # reward saturates here (margin above the target)
FRONT_MAX = 0.05    # endo: the front tire stays on the ground

SPLINE = {'family': 'spline', 'points_per_action': POINTS, 'horizon': LIFT_H}
X0 = policies.make_policy_factory(SPLINE, 0, 3).initial_theta

def make_cfg(speed=3.0, speed_noise=0.25, roll_noise=0.02, roll_rate_noise=0.2, reward='capped'):
  cfg = compose_cfg('endo_lift')
  cfg['stunt'] = dict(reward=reward)
  cfg['task']['actions'] = ['steer_rate', 'front_brake', 'pelvis_up_target', 'pelvis_forward_target']
  cfg['task']['horizon'] = int((T_TRIGGER + LIFT_H + RECOVER) / 0.01) + 1
  cfg['task']['initial'] = dict(speed=speed, speed_noise=speed_noise, roll_noise=roll_noise,
                                roll_rate_noise=roll_rate_noise)
  cfg['task']['rider'] = {'seated': True}
  return cfg

G = {}
def setup(cfg, task, physics):
  G['bal'] = Balance(); G['factory'] = policies.make_policy_factory(SPLINE, 0, 3)
  G['reward'] = cfg.get('stunt', {}).get('reward', 'capped')

def episode(task, ph, theta, seed, recorder=None):
  bal = G['bal']; spline = G['factory'].build(theta)
  start_episode(task, ph, seed); bal.reset()
  phase = 'approach'
  hr_max, hf_max, t_hmax, min_pitch, sum_negpitch = 0.0, 0.0, None, 0.0, 0.0
  fell_lift = fell_rec = False
  for k in range(task.spec.horizon):
    t = task.context.time
    if phase == 'approach' and t >= T_TRIGGER - 1e-9:
      phase = 'lift'; task.targets.seated = False
    if phase == 'lift' and t >= T_TRIGGER + LIFT_H - 1e-9:
      phase = 'recover'
    a = np.zeros(4); a[0] = bal(ph)
    if phase == 'approach': a[1] = -1.0          # no brake
    elif phase == 'lift': a[1:] = spline.act(t - T_TRIGGER)
    else: a[1] = -1.0; a[2:] = 0.0                # brake off, pelvis home
    step(task, ph, a)
    if recorder: recorder(task, ph, phase)
    if phase == 'lift':
      hr = states_lib.tire_height(ph, 'rear_wheel'); hf = states_lib.tire_height(ph, 'front_wheel')
      if hr > hr_max: hr_max, t_hmax = hr, task.context.time - T_TRIGGER
      hf_max = max(hf_max, hf); min_pitch = min(min_pitch, ph.pitch())
      sum_negpitch += -ph.pitch()
    if task.fallen or task.diverged:
      if phase == 'recover': fell_rec = True
      else: fell_lift = True
      break
  lift_ok = hr_max >= H_TARGET and not fell_lift and hf_max < FRONT_MAX and phase != 'approach'
  success = lift_ok
  strict = lift_ok and not fell_rec
  if G['reward'] == 'paper':   # R_t = -beta summed over the lift phase (the paper's)
    ret = sum_negpitch
  else:
    ret = (5.0 * min(hr_max, H_CAP) + 1.0 * (not fell_lift and phase != 'approach') + 1.0 * (not fell_lift and not fell_rec)
           - 10.0 * max(0.0, hf_max - FRONT_MAX))
  return float(ret), dict(success=bool(success), success_strict=bool(strict), rear_max=hr_max,
                          t_rear_max=t_hmax, front_max=hf_max, min_pitch=min_pitch,
                          fell_lift=fell_lift, fell_recover=fell_rec)
