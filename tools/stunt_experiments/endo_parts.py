"""Pads an endo_x3 linear policy into task=endo's shape (docs/stunts.md, endo).

endo_x3 (7 states, 2 actions) has no torso lever; task=endo adds the states
torso_coronal, torso_coronal_rate and the action torso_coronal_rate. The
padded policy acts as endo_x3's (zero weights on the new inputs, a zero
torso action) and is the warm start of the search whose best is
zoo:endo_parts/start. Writes <out>/best.policy and, for `algo.initial=`,
the run.yaml naming its states and actions (zoo:endo_parts/start's).

    python tools/stunt_experiments/endo_parts.py <x3 best.policy> <out folder>
"""

import os
import shutil
import sys

from bikestunts.policies import base
from bikestunts.policies import linear
from bikestunts.policies import zoo


def pad(old: linear.LinearPolicy) -> linear.LinearPolicy:
  """endo_x3's policy with task=endo's two more states and one more action."""
  if (old.num_obs, old.num_actions) != (7, 2):
    raise ValueError(f'expected an endo_x3 policy (7 states, 2 actions), got '
                     f'{old.num_obs} states, {old.num_actions} actions')
  new = linear.LinearPolicy(9, 3)
  new.weight[:2, :7] = old.weight
  new.bias[:2] = old.bias
  return new


if __name__ == '__main__':
  out = sys.argv[2]
  os.makedirs(out, exist_ok=True)
  pad(base.load(sys.argv[1])).save(os.path.join(out, 'best.policy'))
  shutil.copy(os.path.join(os.path.dirname(zoo.path('endo_parts/start')),
                           'run.yaml'), out)
