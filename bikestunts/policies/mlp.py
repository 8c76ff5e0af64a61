"""Fixed-topology MLP feedback policy (torch module, numpy fast path).

torch is imported when an MLP is first made (importing it costs ~1.4 s,
which every run and every worker process would otherwise pay).
"""

import numpy as np

from bikestunts.policies import base


def _torch():
  """(torch, torch.nn), imported on first use."""
  import torch  # pylint: disable=g-import-not-at-top
  from torch import nn  # pylint: disable=g-import-not-at-top
  return torch, nn


OUTPUTS = ('tanh', 'clip')


@base.register('mlp')
class MLPPolicy(base.FixedSizePolicy):
  """tanh hidden layers; a tanh output (`output='tanh'`) or a linear one
  clipped to [-1, 1] (`'clip'`: the mean action of Stable-Baselines3's PPO
  policy, as it acts deterministically); float64 so params round-trip
  exactly.

  `self.net` is the torch module (parameter order is that of
  `parameters_to_vector`: per layer weight (row-major) then bias). act() runs
  on numpy copies of the weights, ~7x faster than calling the module on one
  observation; `set_params` refreshes them, and code that changes `self.net`
  in place must call `sync()`. Measured: ~8 µs per act() for num_obs=10,
  hidden=(16, 16), num_actions=3 (torch module under no_grad with a
  preallocated input, 1 thread: ~60 µs).
  """

  def __init__(self, num_obs, num_actions, hidden=(16, 16), seed=0,
               output='tanh'):
    if output not in OUTPUTS:
      raise ValueError(f'output={output!r}: valid: {list(OUTPUTS)}')
    self.num_obs = int(num_obs)
    self.num_actions = int(num_actions)
    self.hidden = tuple(int(h) for h in hidden)
    self.output = output
    torch, nn = _torch()
    sizes = (self.num_obs,) + self.hidden + (self.num_actions,)
    layers = []
    gen_state = torch.random.get_rng_state()
    torch.manual_seed(seed)  # reproducible default init, global rng restored
    try:
      for n_in, n_out in zip(sizes[:-1], sizes[1:]):
        layers += [nn.Linear(n_in, n_out, dtype=torch.float64), nn.Tanh()]
    finally:
      torch.random.set_rng_state(gen_state)
    if output == 'clip':
      layers.pop()
    self.net = nn.Sequential(*layers)
    self.net.requires_grad_(False)
    self.sync()

  @classmethod
  def from_params(cls, theta, num_obs, num_actions, hidden=(16, 16),
                  output='tanh'):
    """Builds a policy from a parameter vector."""
    policy = cls(num_obs, num_actions, hidden, output=output)
    policy.set_params(theta)
    return policy

  def sync(self):
    """Refreshes the numpy weights used by act() from `self.net`."""
    _, nn = _torch()
    linears = [m for m in self.net if isinstance(m, nn.Linear)]
    self._layers = [(m.weight.detach().numpy().copy(),
                     m.bias.detach().numpy().copy()) for m in linears]

  @property
  def num_params(self):
    return sum(p.numel() for p in self.net.parameters())

  def get_params(self):
    _, nn = _torch()
    return nn.utils.parameters_to_vector(self.net.parameters()).numpy().copy()

  def set_params(self, theta):
    theta = np.asarray(theta, dtype=np.float64)
    if theta.shape != (self.num_params,):
      raise ValueError(f'expected {self.num_params} params, got {theta.shape}')
    torch, nn = _torch()
    nn.utils.vector_to_parameters(torch.from_numpy(theta.copy()),
                                  self.net.parameters())
    self.sync()

  def act(self, t, obs):
    x = np.asarray(obs, dtype=np.float64)
    for w, b in self._layers[:-1]:
      x = np.tanh(w @ x + b)
    w, b = self._layers[-1]
    x = w @ x + b
    return np.tanh(x) if self.output == 'tanh' else np.clip(x, -1.0, 1.0)

  def get_state(self):
    return {'num_obs': self.num_obs, 'num_actions': self.num_actions,
            'hidden': list(self.hidden), 'params': self.get_params(),
            'output': self.output}

  @classmethod
  def from_state(cls, state):
    return cls.from_params(state['params'], state['num_obs'],
                           state['num_actions'], state['hidden'],
                           state.get('output', 'tanh'))
