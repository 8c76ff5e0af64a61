"""Policy families: NEAT networks, splines, MLPs, linear maps, composites.

All policies return normalized actions in [-1, 1]; see `base.Policy`.
"""

import dataclasses
import inspect
from typing import Any, Callable, Optional

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.policies.base import FAMILIES, FixedSizePolicy, Policy, load
from bikestunts.policies import mlp
from bikestunts.policies.composite import CompositePolicy
from bikestunts.policies.linear import LinearPolicy
from bikestunts.policies.mlp import MLPPolicy
from bikestunts.policies.neat import NeatPolicy, make_neat_config
from bikestunts.policies.spline import SplinePolicy


@dataclasses.dataclass
class PolicyFactory:
  """What a policy search needs for one family.

  Attributes:
    family: family name.
    build: theta -> Policy for fixed-size families; genome -> NeatPolicy for
      'neat'.
    num_params: parameter vector length (None for 'neat').
    initial_theta: starting parameters for CMA-ES (None for 'neat').
    neat_config: the neat.Config (None unless 'neat').
  """
  family: str
  build: Callable[[Any], Policy]
  num_params: Optional[int] = None
  initial_theta: Optional[np.ndarray] = None
  neat_config: Any = None


def _get(cfg, key, default=None):
  return cfg.get(key, default) if hasattr(cfg, 'get') else getattr(
      cfg, key, default)


def make_template(cfg, num_obs, num_actions) -> FixedSizePolicy:
  """A fixed-size policy with its default (initial) parameters."""
  family = _get(cfg, 'family')
  if family == 'linear':
    return LinearPolicy(num_obs, num_actions)
  if family == 'mlp':
    return MLPPolicy(num_obs, num_actions, tuple(_get(cfg, 'hidden', (16, 16))),
                     seed=int(_get(cfg, 'seed', 0)),
                     output=_get(cfg, 'output', 'tanh'))
  if family == 'spline':
    return SplinePolicy(num_actions, int(_get(cfg, 'points_per_action', 4)),
                        float(_get(cfg, 'horizon', 1.0)), num_obs=num_obs)
  raise ValueError(f'{family!r} is not a fixed-size family '
                   "(linear, mlp, spline)")


# Keys of each family's config besides `family` (conf/policy/*.yaml); NEAT's
# are make_neat_config's mutation settings (the rest are algo settings).
CONFIG_KEYS = {
    'linear': (),
    'mlp': ('hidden', 'seed', 'output'),
    'spline': ('points_per_action', 'horizon'),
    'composite': ('first', 'second', 'switch', 'first_obs', 'second_obs'),
    'neat': tuple(n for n, p in inspect.signature(
        make_neat_config).parameters.items()
                  if p.kind == p.KEYWORD_ONLY and n not in (
                      'pop_size', 'survival_threshold',
                      'structural_mutation')),
}


def check_config(cfg, where: str = 'policy') -> None:
  """Raises ConfigError for an unknown family or key in a policy config."""
  family = _get(cfg, 'family')
  if family not in CONFIG_KEYS:
    raise config_lib.ConfigError(
        f'{where}.family={config_lib.show(family)}: unknown policy family; '
        f'valid: {sorted(CONFIG_KEYS)}')
  unknown = sorted(set(cfg) - {'family', *CONFIG_KEYS[family]})
  if unknown:
    raise config_lib.ConfigError(
        f'{where}: unknown key(s) {unknown} for family {family}; valid: '
        f'{sorted(CONFIG_KEYS[family])}')
  output = _get(cfg, 'output', 'tanh')
  if family == 'mlp' and output not in mlp.OUTPUTS:
    raise config_lib.ConfigError(
        f'{where}.output={config_lib.show(output)}: valid: '
        f'{list(mlp.OUTPUTS)}')
  for part in ('first', 'second') if family == 'composite' else ():
    sub = _get(cfg, part)
    if not hasattr(sub, 'keys') or _get(sub, 'family') not in (
        'linear', 'mlp', 'spline'):
      raise config_lib.ConfigError(
          f'{where}.{part}: must be a linear, mlp or spline policy config '
          f'(got {config_lib.show(sub)})')
    check_config(sub, f'{where}.{part}')


def make_policy_factory(cfg, num_obs, num_actions) -> PolicyFactory:
  """Builds the search-side view of a policy config (conf/policy/*.yaml).

  Args:
    cfg: mapping with `family` and the family's hyperparameters.
    num_obs: observation size.
    num_actions: action size.

  Returns:
    A PolicyFactory. Composite configs are supported when both phases are
    fixed-size: theta is [first params, second params].
  """
  family = _get(cfg, 'family')
  if family == 'neat':
    keys = ('pop_size', 'survival_threshold', 'structural_mutation',
            'node_add_prob', 'conn_add_prob', 'node_delete_prob',
            'conn_delete_prob', 'weight_mutate_rate', 'weight_mutate_power',
            'weight_replace_rate', 'weight_max', 'enabled_mutate_rate',
            'compatibility_threshold', 'max_stagnation', 'species_elitism',
            'elitism')
    kwargs = {k: _get(cfg, k) for k in keys if _get(cfg, k) is not None}
    config = make_neat_config(num_obs, num_actions, **kwargs)
    return PolicyFactory('neat', lambda genome: NeatPolicy(genome, config),
                         neat_config=config)
  if family == 'composite':
    first_obs, second_obs = _get(cfg, 'first_obs'), _get(cfg, 'second_obs')
    sizes = [num_obs if idx is None else len(idx)
             for idx in (first_obs, second_obs)]
    first = make_template(_get(cfg, 'first'), sizes[0], num_actions)
    second = make_template(_get(cfg, 'second'), sizes[1], num_actions)
    switch = _get(cfg, 'switch')
    switch = dict(switch) if hasattr(switch, 'keys') else switch
    n = first.num_params

    def build(theta):
      theta = np.asarray(theta, dtype=float)
      return CompositePolicy(first.with_params(theta[:n]),
                             second.with_params(theta[n:]), switch,
                             first_obs, second_obs, num_obs)
    return PolicyFactory('composite', build, n + second.num_params,
                         np.concatenate([first.get_params(),
                                         second.get_params()]))
  template = make_template(cfg, num_obs, num_actions)
  return PolicyFactory(family, template.with_params, template.num_params,
                       template.get_params())


__all__ = ['FAMILIES', 'Policy', 'FixedSizePolicy', 'load', 'CompositePolicy',
           'LinearPolicy', 'MLPPolicy', 'NeatPolicy', 'SplinePolicy',
           'make_neat_config', 'make_policy_factory', 'make_template',
           'PolicyFactory', 'CONFIG_KEYS', 'check_config']
