"""Linear feedback policy a = tanh(W obs + b)."""

import numpy as np

from bikestunts.policies import base


@base.register('linear')
class LinearPolicy(base.FixedSizePolicy):
  """a = tanh(W obs + b); params = [W.ravel() (row-major), b].

  About 2 µs per act() (num_obs=10, num_actions=3).
  """

  def __init__(self, num_obs, num_actions, weight=None, bias=None):
    self.num_obs = int(num_obs)
    self.num_actions = int(num_actions)
    self.weight = np.zeros((self.num_actions, self.num_obs))
    self.bias = np.zeros(self.num_actions)
    if weight is not None:
      self.weight[...] = weight
    if bias is not None:
      self.bias[...] = bias

  @classmethod
  def from_params(cls, theta, num_obs, num_actions):
    """Builds a policy from a parameter vector."""
    policy = cls(num_obs, num_actions)
    policy.set_params(theta)
    return policy

  @property
  def num_params(self):
    return self.num_actions * (self.num_obs + 1)

  def get_params(self):
    return np.concatenate([self.weight.ravel(), self.bias])

  def set_params(self, theta):
    theta = np.asarray(theta, dtype=float)
    if theta.shape != (self.num_params,):
      raise ValueError(f'expected {self.num_params} params, got {theta.shape}')
    n = self.weight.size
    self.weight[...] = theta[:n].reshape(self.weight.shape)
    self.bias[...] = theta[n:]

  def act(self, t, obs):
    return np.tanh(self.weight @ obs + self.bias)

  def get_state(self):
    return {'num_obs': self.num_obs, 'num_actions': self.num_actions,
            'weight': self.weight.copy(), 'bias': self.bias.copy()}

  @classmethod
  def from_state(cls, state):
    return cls(state['num_obs'], state['num_actions'], state['weight'],
               state['bias'])
