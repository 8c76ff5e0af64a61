"""A feed-forward phase followed by a feedback policy."""

import numpy as np

from bikestunts.policies import base

_OPS = {'<': np.less, '>': np.greater}


def _indices(idx):
  return None if idx is None else [int(i) for i in idx]


@base.register('composite')
class CompositePolicy(base.Policy):
  """Runs `first` until a switch condition, then `second` until reset().

  The switch is a dict, one of:
    {'time': T}: switch when t >= T (a bare number is accepted too);
    {'index': i, 'op': '<' or '>', 'threshold': x}: switch when
      obs[i] op x (on the full observation).
  The condition is checked at every act() before choosing the sub-policy,
  so the step that meets it is already served by `second`. Both sub-policies
  see the absolute time t. `first_obs` / `second_obs` optionally select the
  observation entries (index lists) each sub-policy receives.
  """

  def __init__(self, first, second, switch, first_obs=None, second_obs=None,
               num_obs=None):
    if first.num_actions != second.num_actions:
      raise ValueError(f'sub-policies have {first.num_actions} and '
                       f'{second.num_actions} actions')
    if not isinstance(switch, dict):
      switch = {'time': float(switch)}
    if 'time' in switch:
      switch = {'time': float(switch['time'])}
    else:
      switch = {'index': int(switch['index']), 'op': str(switch['op']),
                'threshold': float(switch['threshold'])}
      if switch['op'] not in _OPS:
        raise ValueError(f"switch op must be '<' or '>', got {switch['op']!r}")
    self.first, self.second, self.switch = first, second, switch
    self.first_obs, self.second_obs = _indices(first_obs), _indices(second_obs)
    for sub, idx in ((first, self.first_obs), (second, self.second_obs)):
      if idx is not None and sub.num_obs not in (0, len(idx)):
        raise ValueError(f'{sub.family} policy takes {sub.num_obs} obs, '
                         f'given {len(idx)} indices')
    if num_obs is None:
      sizes = [0]
      for sub, idx in ((first, self.first_obs), (second, self.second_obs)):
        sizes.append(sub.num_obs if idx is None else max(idx, default=-1) + 1)
      if 'index' in switch:
        sizes.append(switch['index'] + 1)
      num_obs = max(sizes)
    self.num_obs = int(num_obs)
    self.num_actions = first.num_actions
    self.switched = False

  def reset(self):
    self.switched = False
    self.first.reset()
    self.second.reset()

  def _should_switch(self, t, obs):
    s = self.switch
    if 'time' in s:
      return t >= s['time']
    return bool(_OPS[s['op']](obs[s['index']], s['threshold']))

  def act(self, t, obs):
    obs = np.asarray(obs, dtype=float)
    if not self.switched and self._should_switch(t, obs):
      self.switched = True
    if self.switched:
      sub, idx = self.second, self.second_obs
    else:
      sub, idx = self.first, self.first_obs
    return sub.act(t, obs if idx is None else obs[idx])

  def get_state(self):
    return {'first': self.first.to_record(), 'second': self.second.to_record(),
            'switch': dict(self.switch), 'first_obs': self.first_obs,
            'second_obs': self.second_obs, 'num_obs': self.num_obs}

  @classmethod
  def from_state(cls, state):
    return cls(base.from_record(state['first']),
               base.from_record(state['second']), state['switch'],
               state['first_obs'], state['second_obs'], state['num_obs'])
