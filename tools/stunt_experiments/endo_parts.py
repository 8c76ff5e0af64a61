"""Pads an endo_x3 linear policy into endo_x4's shape (docs/stunts.md, endo).

endo_x3 (7 states, 2 actions) has no torso lever; endo_x4 adds the states
torso_coronal, torso_coronal_rate and the action torso_coronal_rate. The
padded policy acts as endo_x3's (zero weights on the new inputs, a zero
torso action) and is the warm start of the search whose best is
zoo:endo_parts/start.

    python tools/stunt_experiments/endo_parts.py <x3 best.policy> <out.policy>
"""

import sys

from bikestunts.policies import base
from bikestunts.policies import linear


def pad(old: linear.LinearPolicy) -> linear.LinearPolicy:
  """endo_x3's policy with endo_x4's two more states and one more action."""
  if (old.num_obs, old.num_actions) != (7, 2):
    raise ValueError(f'expected an endo_x3 policy (7 states, 2 actions), got '
                     f'{old.num_obs} states, {old.num_actions} actions')
  new = linear.LinearPolicy(9, 3)
  new.weight[:2, :7] = old.weight
  new.bias[:2] = old.bias
  return new


if __name__ == '__main__':
  pad(base.load(sys.argv[1])).save(sys.argv[2])
