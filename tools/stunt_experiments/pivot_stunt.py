"""Front wheel pivot (BMX, flat): seated approach (balance) -> stand + spline
pivot (steer_rate, front_brake, pelvis_up_target, pelvis_forward_target) for up
to PIVOT_H s -> after the rear wheel is back down: balance (frozen NEAT steering,
pedal to the nominal speed; optionally sit down).

Returns: the paper's R_t1 = yaw_rate*dt while h_r > 0.01 (counted in the turn
direction, capped at CAP rad) + R_t2 = dt per step upright after the rear came
down (up to TRAIN_AFTER s), plus options.
"""
import math, numpy as np
from common import *

T_TRIGGER = 0.5
PIVOT_H = 3.0
AFTER = 2.0
TRAIN_AFTER = 2.5
POINTS = 4
TARGET = math.radians(150)
ACTIONS = ['steer_rate', 'front_brake', 'pelvis_up_target', 'pelvis_forward_target']

def spline_cfg(points=POINTS):
  return {'family': 'spline', 'points_per_action': points, 'horizon': PIVOT_H}

def make_cfg(speed=3.0, speed_noise=0.25, roll_noise=0.02, roll_rate_noise=0.2, cap=math.pi,
             w_after=1.0, sit_after=False, points=POINTS, w_roll=0.0, torque=None, land_speed=None, balance=None, reward='paper2'):
  cfg = compose_cfg('pivot')
  cfg['stunt'] = dict(cap=cap, w_after=w_after, sit_after=sit_after, points=points, w_roll=w_roll,
                      land_speed=land_speed, balance=balance, reward=reward)
  cfg['task']['actions'] = list(ACTIONS)
  cfg['task']['horizon'] = int((T_TRIGGER + PIVOT_H + TRAIN_AFTER) / 0.01) + 1
  cfg['task']['initial'] = dict(speed=speed, speed_noise=speed_noise, roll_noise=roll_noise,
                                roll_rate_noise=roll_rate_noise)
  cfg['task']['rider'] = {'seated': True}
  if torque: cfg['rider']['torque_limits'].update(torque)
  return cfg

G = {}
def setup(cfg, task, physics):
  st = cfg['stunt']
  G.update(st); G['bal'] = Balance(st.get('balance') or BALANCE_PATH); G['nominal'] = cfg['task']['initial']['speed']
  G['factory'] = policies.make_policy_factory(spline_cfg(st['points']), 0, 4)

def x0(points=POINTS):
  return policies.make_policy_factory(spline_cfg(points), 0, 4).initial_theta

def episode(task, ph, theta, seed, recorder=None):
  bal = G['bal']; spline = G['factory'].build(theta)
  start_episode(task, ph, seed); bal.reset()
  phase = 'approach'
  t_piv = t_down = None
  turn = 0.0            # R_t1 sum: yaw_rate dt while h_r > 0.01 (signed)
  yaw_up = 0.0          # net heading change while the rear was up
  lifted, hr_max, max_roll = False, 0.0, 0.0
  yaw_prev = ph.yaw(); yaw0 = None; total_yaw = 0.0; t150 = None
  for k in range(task.spec.horizon):
    t = task.context.time
    if phase == 'approach' and t >= T_TRIGGER - 1e-9:
      phase, t_piv = 'pivot', t; task.targets.seated = False
    if phase == 'pivot' and (t_down is not None or t - t_piv >= PIVOT_H - 1e-9):
      phase = 'balance'
      task.targets.front_brake = 0.0; task.targets.pelvis = [0.0, 0.0, 0.0]
      task.targets.wheel_speed = G['land_speed'] or G['nominal']
      if G['sit_after']: task.targets.seated = True
    a = np.zeros(4)
    if phase == 'approach':
      a[0] = bal(ph); a[1] = -1.0
    elif phase == 'pivot':
      a[:] = spline.act(t - t_piv)
    else:
      a[0] = bal(ph); a[1] = -1.0; a[2:] = 0.0
    step(task, ph, a)
    if recorder: recorder(task, ph, phase)
    y = ph.yaw(); dy = math.remainder(y - yaw_prev, 2 * math.pi); yaw_prev = y
    if phase != 'approach': total_yaw += dy
    if phase == 'pivot':
      hr = states_lib.tire_height(ph, 'rear_wheel'); hr_max = max(hr_max, hr)
      max_roll = max(max_roll, min(abs(ph.roll()), 0.8))
      if hr > 0.01:
        turn += ph.yaw_rate() * 0.01; yaw_up += dy; lifted = True
        if t150 is None and abs(yaw_up) >= TARGET: t150 = task.context.time - t_piv
      elif lifted and hr < 0.005 and t_down is None:
        t_down = task.context.time
    if task.fallen or task.diverged:
      break
  t_end = task.context.time
  fell = bool(task.fallen or task.diverged)
  up_after = 0.0 if t_down is None else t_end - t_down
  success = (t150 is not None and t150 <= 3.0 and t_down is not None and up_after >= AFTER - 1e-9)
  r1 = min(abs(turn), G['cap'])
  if G.get('reward', 'paper2') == 'gated':   # the balance reward counts fully only after a >= 150 deg turn
    w = 1.0 if abs(yaw_up) >= TARGET else 0.1
    ret = 2.0 * min(abs(yaw_up), G['cap']) + w * G['w_after'] * min(up_after, TRAIN_AFTER) - G['w_roll'] * max_roll
  else:
    ret = r1 + G['w_after'] * min(up_after, TRAIN_AFTER) - G['w_roll'] * max_roll
  return float(ret), dict(success=bool(success), turn_up=float(yaw_up), r_t1=float(turn), t150=t150,
                          t_down=None if t_down is None else t_down - t_piv, up_after=up_after,
                          rear_max=hr_max, max_roll=max_roll, fell=fell, total_yaw=total_yaw, t_end=t_end)
