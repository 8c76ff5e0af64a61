"""Writes the pivot's hand-made steering controllers, bikestunts/zoo/pivot_parts.

    .venv/bin/python tools/stunt_experiments/pivot_parts.py [out_dir]

Each part is a linear policy a = tanh(W obs + b) with a run.yaml naming its
states and actions, used frozen by conf/task/pivot.yaml's phases. The
steering parts track a handlebar angle, a = tanh(G (want - handlebar)) with
want = bias + Σ k_s s over roll, roll rate and yaw rate; their gains come
from a scripted pivot found by grids (params.json beside them; docs/stunts.md,
pivot). `brake` is the `land` steering with the front brake released and the
pelvis at home, over the states and actions of a yaw-brake phase.
"""

import json
import os
import sys

import numpy as np
import yaml

from bikestunts.policies.linear import LinearPolicy

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(
    __file__))))
G = 33.0   # handlebar tracking gain of the steering parts
SCALES = {'handlebar': 0.2, 'roll': 0.1, 'roll_rate': 0.5, 'yaw_rate': 1.0}
STEER_STATES = ['handlebar', 'roll', 'roll_rate', 'yaw_rate']


def _save(out, name, policy, states, actions):
  folder = os.path.join(out, name)
  os.makedirs(folder, exist_ok=True)
  policy.save(os.path.join(folder, 'best.policy'))
  with open(os.path.join(folder, 'run.yaml'), 'w') as f:
    yaml.safe_dump({'task': {'name': f'pivot_parts/{name}', 'states': states,
                             'actions': actions}}, f)


def steering(gains, bias):
  """a = tanh(G (bias + Σ gains[s] s - handlebar)) on normalized states."""
  weight = np.array([[G * (gains.get(s, 0.0) - (s == 'handlebar'))
                      * SCALES[s] for s in STEER_STATES]])
  return LinearPolicy(4, 1, weight=weight, bias=np.array([G * bias]))


def main(out):
  with open(os.path.join(ROOT, 'bikestunts', 'zoo', 'pivot_parts',
                         'params.json')) as f:
    p = json.load(f)
  parts = {
      'approach': steering({'roll': -2.0, 'roll_rate': -0.4}, 0.0),
      'lean': steering({'roll': -2.0, 'roll_rate': -0.4}, 2.0 * p['lean']),
      'pivot': steering({'roll': -p['roll_fb'],
                         'roll_rate': -p['rollrate_fb']}, p['steer']),
      'spin': steering({'roll': -p['kl1'], 'roll_rate': -p['kl2'],
                        'yaw_rate': p['kw']}, 0.0),
      'land': steering({'roll': -p['ll1'], 'roll_rate': -p['ll2'],
                        'yaw_rate': p['lw']}, 0.0),
  }
  for name, policy in parts.items():
    _save(out, name, policy, STEER_STATES, ['steer_rate'])
  # brake: land's steering row (as typed: G x gain x scale, rounded), the
  # front brake released (tanh(-3)), the pelvis at home.
  weight, bias = np.zeros((4, 6)), np.zeros(4)
  weight[0, :4] = [-6.6, -28.05, -26.4, 0.0]
  bias[1] = -3.0
  _save(out, 'brake', LinearPolicy(6, 4, weight=weight, bias=bias),
        STEER_STATES + ['pitch', 'pitch_rate'],
        ['steer_rate', 'front_brake', 'pelvis_left_target',
         'pelvis_forward_target'])


if __name__ == '__main__':
  main(sys.argv[1] if len(sys.argv) > 1 else
       os.path.join(ROOT, 'bikestunts', 'zoo', 'pivot_parts'))
