"""Curb: approach (balance) -> spline lift (event-triggered) -> balance.

Task actions: [steer_rate, rear_accel, torso_sagittal_target].
steer_rate: frozen balance_steer NEAT in every phase.
lift phase: spline over (rear_accel, torso_sagittal_target), time since the
  front hub reached CX - TRIGGER_D.
balance phase (after the rear wheel climbed, or the spline timed out):
  torso target 0, wheel-speed target back to nominal.
"""
import numpy as np
from common import *

TRIGGER_D = 1.2     # m: front hub this far before the curb face starts the lift
LIFT_H = 1.0        # s: spline horizon
LIFT_TIMEOUT = 1.6  # s: lift phase ends at the latest here
AFTER = 3.0         # s upright after the rear climbed for success
TRAIN_AFTER = 3.5   # s simulated after the rear climbed
MAX_T = 8.0
POINTS = 4
NUM_PARAMS = 2 * POINTS * 2

def make_cfg(speed=3.0, speed_noise=0.25, roll_noise=0.02, roll_rate_noise=0.2, hold_initial_speed=False):
  cfg = compose_cfg('curb')
  cfg['stunt'] = dict(hold_initial_speed=hold_initial_speed)
  cfg['task']['actions'] = ['steer_rate', 'rear_accel', 'torso_sagittal_target']
  cfg['task']['horizon'] = int(MAX_T / 0.01)
  cfg['task']['initial'] = dict(speed=speed, speed_noise=speed_noise, roll_noise=roll_noise,
                                roll_rate_noise=roll_rate_noise)
  return cfg

G = {}
def setup(cfg, task, physics):
  G['cfg'] = cfg; G['bal'] = Balance(); G['CX'] = cfg['terrain']['distance']
  G['H'] = cfg['terrain']['height']
  G['factory'] = policies.make_policy_factory({'family': 'spline', 'points_per_action': POINTS,
                                               'horizon': LIFT_H}, 0, 2)
  G['nominal'] = cfg['task']['initial']['speed']
  G['hold'] = cfg.get('stunt', {}).get('hold_initial_speed', False)

X0 = policies.make_policy_factory({'family': 'spline', 'points_per_action': POINTS, 'horizon': LIFT_H}, 0, 2).initial_theta

def episode(task, ph, theta, seed, recorder=None):
  bal, CX, H = G['bal'], G['CX'], G['H']
  spline = G['factory'].build(theta)
  start_episode(task, ph, seed); bal.reset()
  nominal = G['nominal']
  if G['hold']:  # approach at the perturbed initial speed (harder than D)
    nominal = task.targets.wheel_speed = ph.rear_wheel_speed()
  v_trig = None
  r_r, r_f = ph.wheel_radius('rear_wheel'), ph.wheel_radius('front_wheel')
  phase, t_trig, t_front, t_rear, t_bal = 'approach', None, None, None, None
  max_rx, clear, max_pitch, min_pitch = -1e9, -1.0, 0.0, 0.0
  n = task.spec.horizon
  for k in range(n):
    t = task.context.time
    fx, _, fz = ph.named.data.xpos['bike/front_wheel']
    rx, _, rz = ph.named.data.xpos['bike/rear_wheel']
    if phase == 'approach' and fx >= CX - TRIGGER_D:
      phase, t_trig = 'lift', t
      v_trig = ph.rear_wheel_speed()
    if phase == 'lift' and (t_rear is not None or t - t_trig >= LIFT_TIMEOUT):
      phase, t_bal = 'balance', t
      task.targets.torso = [0.0, 0.0, 0.0]
      task.targets.wheel_speed = nominal
    a = np.zeros(3)
    a[0] = bal(ph)
    if phase == 'lift':
      a[1:] = spline.act(t - t_trig)
    if phase == 'balance':
      a[2] = 0.0
    step(task, ph, a)
    if recorder: recorder(task, ph, phase)
    fx, _, fz = ph.named.data.xpos['bike/front_wheel']
    rx, _, rz = ph.named.data.xpos['bike/rear_wheel']
    max_rx = max(max_rx, rx)
    p = ph.pitch(); max_pitch = max(max_pitch, p); min_pitch = min(min_pitch, p)
    if CX - 0.4 < fx < CX and t_front is None:
      clear = max(clear, fz - r_f - H)   # front tire bottom above curb top
    if t_front is None and fx > CX + 0.05 and fz > H + r_f - 0.03:
      t_front = task.context.time
    if t_rear is None and rx > CX + 0.05 and rz > H + r_r - 0.03:
      t_rear = task.context.time
    if task.fallen or task.diverged:
      break
    if t_rear is not None and task.context.time >= t_rear + TRAIN_AFTER:
      break
  t_end = task.context.time
  fell = bool(task.fallen or task.diverged)
  up_after = 0.0 if t_rear is None else (t_end - t_rear)
  success = (t_front is not None and t_rear is not None and up_after >= AFTER - 1e-9
             and not (fell and up_after < AFTER))
  progress = float(np.clip((max_rx - (CX - 1.3)) / 1.4, 0, 1))
  ret = (t_front is not None) + (t_rear is not None) + min(up_after, TRAIN_AFTER) + progress
  return float(ret), dict(success=bool(success), t_trigger=t_trig, v_trigger=v_trig, t_front=t_front, t_rear=t_rear,
                          up_after=up_after, fell=fell, front_clearance=clear,
                          max_pitch=max_pitch, min_pitch=min_pitch, t_end=t_end)
