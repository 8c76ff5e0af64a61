"""Config-time checks of a run's search settings: algo, policy, evaluator.

Each raises `ConfigError` naming the key, the bad value and what is valid,
before any simulation. Unknown keys are those the `_target_` would not
accept (besides what the app supplies itself, e.g. the run seed).
"""

from __future__ import annotations

import importlib.util
import inspect
from typing import Any, Iterable, Mapping

import hydra
from omegaconf import OmegaConf

from bikestunts import policies
from bikestunts.framework import config as config_lib
from bikestunts.framework.search import evaluators
from bikestunts.framework.search import objective as objective_lib
from bikestunts.framework.search import ppo

ConfigError = config_lib.ConfigError

# Arguments the apps pass to the algo's and evaluator's targets themselves.
_SUPPLIED = ('num_inputs', 'num_outputs', 'x0', 'seed', 'reporters',
             'genome_params', 'state_names', 'action_names', 'env_cfg',
             'hidden', 'family')
_META = ('_target_', '_partial_', 'name')


def _target(node: Mapping[str, Any], where: str):
  """The callable `node._target_` names."""
  name = node.get('_target_')
  if not isinstance(name, str):
    raise ConfigError(f'{where}._target_={config_lib.show(name)}: must name '
                      'a class or function')
  try:
    return hydra.utils.get_object(name)
  except Exception as e:  # pylint: disable=broad-except
    raise ConfigError(f'{where}._target_={name!r}: cannot import it') from e


def check_keys(node: Mapping[str, Any], where: str,
               supplied: Iterable[str] = _SUPPLIED) -> None:
  """Raises ConfigError for keys the node's `_target_` does not take."""
  params = inspect.signature(_target(node, where)).parameters
  if any(p.kind == p.VAR_KEYWORD for p in params.values()):
    return
  valid = sorted(set(params) - set(supplied))
  unknown = sorted(set(node) - set(valid) - set(_META))
  if unknown:
    raise ConfigError(f'{where}: unknown key(s) {unknown}; valid: {valid}')


def check_algo(algo: Mapping[str, Any]) -> None:
  """The `algo` node: known keys, generations >= 1, pop_size >= 2."""
  check_keys(algo, 'algo')
  if not isinstance(algo.get('name'), str):
    raise ConfigError(f"algo.name={config_lib.show(algo.get('name'))}: must "
                      'be a name (it labels the run folder)')
  config_lib.check_int('algo.generations', algo.get('generations', 50), 1)
  config_lib.check_int('algo.pop_size', algo.get('pop_size', 90), 2)
  if algo.get('patience') is not None:
    config_lib.check_int('algo.patience', algo['patience'], 1)
  if 'sigma0' in algo:
    config_lib.check_positive('algo.sigma0', algo['sigma0'])
  if algo['_target_'].rsplit('.', 1)[-1] in objective_lib.PPO_ALGOS:
    ppo.check(algo)
  threshold = algo.get('survival_threshold', 0.2)
  if not (isinstance(threshold, (int, float)) and 0 < threshold <= 1):
    raise ConfigError(f'algo.survival_threshold={config_lib.show(threshold)}'
                      ': must be a fraction in (0, 1]')


def check_evaluator(evaluator: Mapping[str, Any]) -> None:
  """The `evaluator` node: known keys and values, Ray installed if asked."""
  check_keys(evaluator, 'evaluator')
  target = evaluator['_target_'].rsplit('.', 1)[-1]
  for key, minimum in (('workers', 1), ('chunks', 1),
                       ('chunks_per_worker', 1)):
    if evaluator.get(key) is not None:
      config_lib.check_int(f'evaluator.{key}', evaluator[key], minimum)
  method = evaluator.get('start_method', 'spawn')
  if method not in ('spawn', 'forkserver'):
    raise ConfigError(f'evaluator.start_method={config_lib.show(method)}: '
                      "must be 'spawn' or 'forkserver'")
  value = evaluator.get('failed_value', 0.0)
  if isinstance(value, bool) or not isinstance(value, (int, float)):
    raise ConfigError(f'evaluator.failed_value={config_lib.show(value)}: '
                      'must be a number')
  if target == 'RayEvaluator' and importlib.util.find_spec('ray') is None:
    raise ConfigError(f'evaluator=ray: {evaluators.RAY_MISSING}')


def check_search(cfg) -> None:
  """A composed run's algo, policy and evaluator, and their combination."""
  plain = OmegaConf.to_container(cfg, resolve=True) if OmegaConf.is_config(
      cfg) else cfg
  for node in ('algo', 'policy', 'evaluator'):
    if not isinstance(plain.get(node), dict):
      raise ConfigError(f'{node}: missing (or not a mapping) in the config')
  check_algo(plain['algo'])
  policies.check_config(plain['policy'])
  objective_lib.check_combination(OmegaConf.create(plain))
  check_evaluator(plain['evaluator'])
