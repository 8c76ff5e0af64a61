"""Bunny hop (BMX, 0.3 m lying cylinder at x = OX): seated approach (balance)
-> stand + spline hop (pelvis_up_target, pelvis_forward_target[, torso]) triggered
when the front hub is TRIGGER_D before the obstacle -> land: pelvis home,
balance. Steering: the frozen balance_steer NEAT throughout.
"""
import math, numpy as np
from common import *

TRIGGER_D = 2.0
HOP_H = 1.2         # s spline horizon (hop phase)
AFTER = 2.0         # s upright after landing for success
TRAIN_AFTER = 2.5
MAX_T = 7.0
POINTS = 4
ACTIONS = ['pelvis_up_target', 'pelvis_forward_target']

def spline_cfg():
  return {'family': 'spline', 'points_per_action': POINTS, 'horizon': HOP_H}

def make_cfg(speed=4.0, speed_noise=0.25, roll_noise=0.02, roll_rate_noise=0.2, actions=None,
             trigger_d=TRIGGER_D, reward='shaped', sit_after=False, hop_steer='balance', stand_t=None, w_roll=0.0, w_yaw=0.0, lat_fb=None, lat_gains=None, lat_land=False, balance=None, obstacle_x=None, coast=False, smooth_land=False):
  cfg = compose_cfg('bunny_hop')
  if obstacle_x is not None: cfg['terrain']['distance'] = float(obstacle_x)
  acts = actions or ACTIONS
  cfg['stunt'] = dict(actions=acts, trigger_d=trigger_d, reward=reward, sit_after=sit_after, hop_steer=hop_steer, stand_t=stand_t, w_roll=w_roll, w_yaw=w_yaw, lat_fb=lat_fb, lat_gains=lat_gains, lat_land=lat_land, balance=balance, coast=coast, smooth_land=smooth_land)
  cfg['task']['actions'] = ['steer_rate'] + acts
  if lat_fb and 'pelvis_left_target' not in acts:
    cfg['task']['actions'].append('pelvis_left_target')
  cfg['task']['horizon'] = int(MAX_T / 0.01)
  cfg['task']['initial'] = dict(speed=speed, speed_noise=speed_noise, roll_noise=roll_noise,
                                roll_rate_noise=roll_rate_noise)
  cfg['task']['rider'] = {'seated': True}
  return cfg

G = {}
def setup(cfg, task, physics):
  st = cfg['stunt']
  G.update(acts=st['actions'], bal=Balance(st.get('balance') or BALANCE_PATH), OX=cfg['terrain']['distance'], OH=cfg['terrain']['height'],
           na=len(st['actions']), trigger_d=st['trigger_d'], reward=st['reward'], sit_after=st['sit_after'], hop_steer=st.get('hop_steer', 'balance'), stand_t=st.get('stand_t'), w_roll=st.get('w_roll', 0.0), w_yaw=st.get('w_yaw', 0.0), lat_fb=st.get('lat_fb'), lat_gains=st.get('lat_gains'), lat_land=st.get('lat_land', False), coast=st.get('coast', False), smooth_land=st.get('smooth_land', False), nominal=cfg['task']['initial']['speed'])
  G['factory'] = policies.make_policy_factory(spline_cfg(), 0, G['na'])
  m = physics.model
  G['obst'] = m.name2id('obstacle', 'geom')
  G['tires'] = tire_geoms(physics)

def x0(na=len(ACTIONS), extra=0):
  return np.concatenate([policies.make_policy_factory(spline_cfg(), 0, na).initial_theta, np.zeros(extra)])
X0 = x0()

def episode(task, ph, theta, seed, recorder=None):
  bal, OX, OH = G['bal'], G['OX'], G['OH']
  rc = OH / 2
  theta = np.asarray(theta, float)
  nsp = G['factory'].num_params
  spline = G['factory'].build(theta[:nsp])
  gains = theta[nsp:nsp + 2] if G['lat_fb'] == 'learn' else (G['lat_gains'] or [0.0, 0.0])
  start_episode(task, ph, seed); bal.reset()
  r = ph.wheel_radius('rear_wheel')
  phase, t_trig, t_land = 'approach', None, None
  cross = {'front_wheel': None, 'rear_wheel': None}      # tire bottom - OH when the hub crosses OX
  clear = {'front_wheel': 1.0, 'rear_wheel': 1.0}         # min circle-circle clearance
  touched = {'front_wheel': False, 'rear_wheel': False}
  prevx = {w: ph.named.data.xpos['bike/' + w][0] for w in cross}
  air_max = {'front_wheel': 0.0, 'rear_wheel': 0.0}
  sum_hfhr = 0.0
  pre = {'front_wheel': -0.3, 'rear_wheel': -0.3}
  max_roll, max_dyaw, yaw0 = 0.0, 0.0, 0.0
  max_pitch_abs = 0.0
  reair = 0.0
  na = G['na']
  for k in range(task.spec.horizon):
    t = task.context.time
    fx = ph.named.data.xpos['bike/front_wheel'][0]
    if G['stand_t'] is not None and t >= G['stand_t']:
      task.targets.seated = False     # stand up early, before the hop
    if phase == 'approach' and fx >= OX - G['trigger_d']:
      phase, t_trig = 'hop', t
      yaw0 = ph.yaw()
      if G['coast']:   # stop pedalling: freewheel, feet ride the pedals
        ph.set_chain(False); task.targets.wheel_speed = None
      task.targets.seated = False
    if phase == 'hop' and t - t_trig >= HOP_H - 1e-9:
      phase = 'land'
      if not G.get('smooth_land'):
        task.targets.pelvis = [0.0, 0.0, 0.0]; task.targets.torso = [0.0, 0.0, 0.0]
      if G['coast']:
        ph.set_chain(True); task.targets.wheel_speed = G['nominal']
    a = np.zeros(len(task.spec.actions)); a[0] = bal(ph)
    if phase == 'hop':
      a[1:1 + na] = spline.act(t - t_trig)
      if G['lat_fb']:   # linear lateral feedback on the pelvis: x = g0 roll/0.1 + g1 roll_rate/0.5
        a[-1] = float(np.clip(a[-1] + gains[0] * ph.roll() / 0.1 + gains[1] * ph.roll_rate() / 0.5, -1, 1)) if 'pelvis_left_target' in G['acts'] else float(np.clip(gains[0] * ph.roll() / 0.1 + gains[1] * ph.roll_rate() / 0.5, -1, 1))
      if G['hop_steer'] == 'hold':
        a[0] = 0.0   # hold the handlebar target during the hop phase
      elif G['hop_steer'] == 'ground':  # steer only while a tire is on the ground
        if min(states_lib.tire_height(ph, 'front_wheel'), states_lib.tire_height(ph, 'rear_wheel')) > 0.02:
          a[0] = 0.0
    if phase == 'land':
      if G.get('smooth_land'):   # pelvis home at <= 0.5 m/s; sit only once the pelvis is back
        p = task.targets.pelvis
        p[:] = np.sign(p) * np.maximum(np.abs(p) - 0.005, 0.0)
        if G['sit_after'] and t_land is not None and not task.targets.seated:
          off = states_lib.pelvis_position(ph) - task.context.pelvis0
          if np.all(np.abs(p[[0, 2]]) < 1e-9) and np.linalg.norm(off) < 0.03:
            task.targets.seated = True
      elif G['sit_after'] and t_land is not None: task.targets.seated = True
      if G['lat_fb'] and G['lat_land']:
        a[-1] = float(np.clip(gains[0] * ph.roll() / 0.1 + gains[1] * ph.roll_rate() / 0.5, -1, 1))
    step(task, ph, a)
    if recorder: recorder(task, ph, phase)
    for w in cross:
      x, _, z = ph.named.data.xpos['bike/' + w]
      if cross[w] is None and prevx[w] < OX <= x:
        cross[w] = z - r - OH
      prevx[w] = x
      if OX - 0.6 <= x <= OX:
        pre[w] = max(pre[w], z - r - OH)
      d = math.hypot(x - OX, z - rc) - r - rc
      clear[w] = min(clear[w], d)
      if contacts_with(ph, G['tires'][w], G['obst']):
        touched[w] = True
    if phase != 'approach' and (t_land is None or task.context.time < t_land + 1.0):
      max_roll = max(max_roll, min(abs(ph.roll()), 0.8))
      max_dyaw = max(max_dyaw, min(abs(math.remainder(ph.yaw() - yaw0, 2 * math.pi)), 1.5))
    if phase != 'approach':
      max_pitch_abs = max(max_pitch_abs, abs(ph.pitch()))
      hf = states_lib.tire_height(ph, 'front_wheel'); hr = states_lib.tire_height(ph, 'rear_wheel')
      air_max['front_wheel'] = max(air_max['front_wheel'], hf); air_max['rear_wheel'] = max(air_max['rear_wheel'], hr)
      sum_hfhr += max(hf, 0) * max(hr, 0) * 100.0
      rx = ph.named.data.xpos['bike/rear_wheel'][0]
      if t_land is None and rx > OX + rc + 0.1 and hf < 0.01 and hr < 0.01:
        t_land = task.context.time
      elif t_land is not None:
        reair = max(reair, max(hf, hr))
    if task.fallen or task.diverged:
      break
    if t_land is not None and task.context.time >= t_land + TRAIN_AFTER:
      break
  t_end = task.context.time
  up_after = 0.0 if t_land is None else t_end - t_land
  passed = all(cross[w] is not None for w in cross)
  clean = passed and not any(touched.values())
  success = clean and t_land is not None and up_after >= AFTER - 1e-9 and reair < 0.15
  if G['reward'] == 'paper':
    ret = sum_hfhr
  else:
    sh = sum(4.0 * float(np.clip(cross[w] if cross[w] is not None else pre[w] - 0.1, -0.4, 0.1)) for w in cross)
    ret = (sh + 1.0 * clean + (0.5 + min(up_after, TRAIN_AFTER) - 2.0 * min(reair, 0.5) if (clean and t_land is not None) else 0.0)
           - 0.5 * sum(touched.values()) - G['w_roll'] * max_roll - G['w_yaw'] * max_dyaw)
  return float(ret), dict(success=bool(success), clean=bool(clean), touched_front=touched['front_wheel'],
                          touched_rear=touched['rear_wheel'], cross_front=cross['front_wheel'],
                          cross_rear=cross['rear_wheel'], clear_front=clear['front_wheel'],
                          clear_rear=clear['rear_wheel'], t_trigger=t_trig, t_land=t_land,
                          up_after=up_after, air_front=air_max['front_wheel'], air_rear=air_max['rear_wheel'],
                          fell=bool(task.fallen or task.diverged), t_end=t_end, max_roll=max_roll, max_dyaw=max_dyaw, sat=bool(task.targets.seated), reair=reair, max_pitch_abs=max_pitch_abs)
