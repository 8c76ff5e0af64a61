"""Feed-forward spline policy: actions are functions of time only."""

import bisect

import numpy as np

from bikestunts.policies import base


def hermite_zero_tangent(t, times, values):
  """Cubic Hermite interpolation with zero tangents at every control point.

  Between knots t_k <= t <= t_{k+1}, with s = (t - t_k) / (t_{k+1} - t_k):
  v = v_k + (v_{k+1} - v_k) (3 s^2 - 2 s^3). Outside the knots the end values
  are held.

  Args:
    t: query time (scalar).
    times: (K,) nondecreasing knot times (a list is fastest).
    values: (K,) knot values.

  Returns:
    The interpolated value (float).
  """
  if t <= times[0]:
    return float(values[0])
  if t >= times[-1]:
    return float(values[-1])
  k = bisect.bisect_right(times, t) - 1
  dt = times[k + 1] - times[k]
  if dt <= 0.0:
    return float(values[k + 1])
  s = (t - times[k]) / dt
  return float(values[k] + (values[k + 1] - values[k]) * s * s * (3.0 - 2.0 * s))


@base.register('spline')
class SplinePolicy(base.FixedSizePolicy):
  """Per action, K control points (time, value); zero tangents (footnote 2).

  Parameters (length 2 K num_actions), for each action in turn:
    K time parameters u_1..u_K, then K value parameters.
  Times: t_k = horizon * c_k / c_{K+1}, c_k = sum_{j<=k} |u_j| (and
  c_{K+1} = c_K + |u_{K+1}| with the implicit u_{K+1} = 1); so any parameter
  vector gives ordered times in [0, horizon) and equal |u| spread the points
  evenly over [0, horizon]. Values: clipped to [-1, 1]. `set_params` does not
  rewrite theta; `get_params` returns it as set.
  `set_knots` places control points directly.

  ~6 µs per act() (3 actions, 4 points each).
  """

  def __init__(self, num_actions, points_per_action=4, horizon=1.0,
               num_obs=0):
    self.num_obs = int(num_obs)  # ignored by act(); kept for the interface
    self.num_actions = int(num_actions)
    self.points_per_action = int(points_per_action)
    self.horizon = float(horizon)
    if self.points_per_action < 1:
      raise ValueError('points_per_action must be >= 1')
    k = self.points_per_action
    # Default: evenly spread points, all values 0 (the neutral action).
    self._theta = np.concatenate(
        [np.concatenate([np.ones(k), np.zeros(k)])] * self.num_actions)
    self.set_params(self._theta)

  @classmethod
  def from_params(cls, theta, num_actions, points_per_action=4, horizon=1.0,
                  num_obs=0):
    """Builds a policy from a parameter vector."""
    policy = cls(num_actions, points_per_action, horizon, num_obs)
    policy.set_params(theta)
    return policy

  @property
  def num_params(self):
    return 2 * self.points_per_action * self.num_actions

  def get_params(self):
    return self._theta.copy()

  def set_params(self, theta):
    theta = np.asarray(theta, dtype=float)
    if theta.shape != (self.num_params,):
      raise ValueError(f'expected {self.num_params} params, got {theta.shape}')
    self._theta = theta.copy()
    k = self.points_per_action
    per = theta.reshape(self.num_actions, 2, k)
    inc = np.abs(per[:, 0, :])
    total = inc.sum(axis=1, keepdims=True) + 1.0  # implicit last increment
    self.times = self.horizon * np.cumsum(inc, axis=1) / total
    self.values = np.clip(per[:, 1, :], -1.0, 1.0)
    self._knots = list(zip(self.times.tolist(), self.values.tolist()))

  def set_knots(self, times, values):
    """Sets control points directly; times (A, K) are sorted per action.

    The parameter vector is updated to match (|u| increments with the
    implicit last increment 1).
    """
    times = np.sort(np.clip(np.asarray(times, float), 0.0, self.horizon),
                    axis=1)
    values = np.clip(np.asarray(values, float), -1.0, 1.0)
    shape = (self.num_actions, self.points_per_action)
    if times.shape != shape or values.shape != shape:
      raise ValueError(f'times and values must have shape {shape}')
    if self.horizon <= 0.0 or np.any(times[:, -1] >= self.horizon):
      raise ValueError('knot times must be < horizon')
    # c_k / c_{K+1} = t_k / horizon with c_{K+1} = c_K + 1.
    frac = times / self.horizon
    total = 1.0 / (1.0 - frac[:, -1:])
    cum = frac * total
    inc = np.diff(cum, axis=1, prepend=0.0)
    theta = np.stack([inc, values], axis=1).ravel()
    self.set_params(theta)

  def act(self, t, obs=None):
    t = float(t)
    return np.array([hermite_zero_tangent(t, ts, vs) for ts, vs in self._knots])

  def get_state(self):
    return {'num_obs': self.num_obs, 'num_actions': self.num_actions,
            'points_per_action': self.points_per_action,
            'horizon': self.horizon, 'params': self.get_params()}

  @classmethod
  def from_state(cls, state):
    return cls.from_params(state['params'], state['num_actions'],
                           state['points_per_action'], state['horizon'],
                           state['num_obs'])
