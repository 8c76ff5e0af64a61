"""A trained run as bikestunts-eval and -play read it: the policy file and
the `run.yaml` beside it, changed by command-line overrides.

Overrides in Hydra's grammar change the run's config: `group=name` replaces
a node by that group's config (`terrain=bumpy` loads conf/terrain/bumpy.yaml;
only the groups in `GROUPS`), `a.b=value` changes an existing value,
`+a.b=value` adds one and `~a.b` deletes one. The task, its policy and its
search stay those the policy was trained with.
"""

from __future__ import annotations

import os
from typing import Any, Sequence, Tuple

import yaml
from hydra.core.override_parser.types import Override, OverrideType
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf import errors as omegaconf_errors

from bikestunts import policies
from bikestunts.policies import zoo
from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli

ConfigError = config_lib.ConfigError
GROUPS = ('bike', 'terrain', 'rider', 'sim', 'evaluator')
NODES = ('task', 'bike', 'terrain', 'rider')  # what a run.yaml must hold


ZOO_PREFIX = zoo.PREFIX
zoo_names = zoo.names
zoo_path = zoo.path


def load_policy(value: Any) -> Tuple[str, policies.Policy]:
  """(absolute path, policy) of `policy=<file>` or `policy=zoo:<task>`.

  Raises:
    ConfigError: if the file is missing or not a bikestunts policy file.
  """
  if not isinstance(value, str) or not value:
    raise ConfigError(f'policy={config_lib.show(value)}: must be a policy '
                      'file written by bikestunts-train (best.policy) or '
                      f'zoo:<task> (one of {zoo_names()})')
  if value.startswith(ZOO_PREFIX):
    value = zoo_path(value[len(ZOO_PREFIX):])
  path = os.path.abspath(os.path.expanduser(value))
  if not os.path.isfile(path):
    raise ConfigError(f'policy={value}: no such file')
  try:
    return path, policies.load(path)
  except (ValueError, OSError) as e:
    raise ConfigError(f'policy={value}: not a policy file bikestunts-train '
                      f'wrote ({cli.one_line(e)})') from e


def run_config(policy_path: str, config: Any = None) -> DictConfig:
  """The run's config: `config` or the run.yaml beside the policy.

  Raises:
    ConfigError: if it is missing, not YAML, or lacks a node the task needs.
  """
  if config is not None and not isinstance(config, str):
    raise ConfigError(f'config={config_lib.show(config)}: must be the path '
                      'of a run.yaml')
  path = os.path.abspath(os.path.expanduser(config)) if config else (
      os.path.join(os.path.dirname(policy_path), 'run.yaml'))
  if not os.path.isfile(path):
    raise ConfigError(f'no run.yaml at {path}: pass config=<run.yaml> written '
                      'by bikestunts-train beside the policy')
  try:
    cfg = OmegaConf.load(path)
  except (yaml.YAMLError, omegaconf_errors.OmegaConfBaseException) as e:
    raise ConfigError(f'{path} is not valid YAML: {cli.one_line(e)}') from e
  if not isinstance(cfg, DictConfig):
    raise ConfigError(f'{path}: expected a mapping with nodes {list(NODES)}')
  missing = [n for n in NODES if not isinstance(cfg.get(n), DictConfig)]
  if missing:
    raise ConfigError(f'{path} lacks node(s) {missing}: not a run.yaml '
                      'written by bikestunts-train')
  return cfg


def apply(cfg: DictConfig, overrides: Sequence[Override],
          app_options: Sequence[str] = ()) -> DictConfig:
  """Applies group, value, add and delete overrides to a run's config.

  Args:
    cfg: The run's config (set to struct mode: keys must exist).
    overrides: What the app did not take as its own options.
    app_options: Those options, named in the message of an unknown key.

  Raises:
    ConfigError: for an unknown group option or key (the message lists the
      valid ones), or a group this app cannot replace.
  """
  OmegaConf.set_struct(cfg, True)
  for o in overrides:
    key = o.key_or_group
    if key.split('.')[0] == 'hydra':
      raise ConfigError(
          f'{o.input_line}: this app runs no Hydra job, so hydra.* settings '
          'do not apply (it writes no run folder; record=<file.npz> saves '
          'the trajectories)')
    if o.package is not None or '/' in key:
      raise ConfigError(f'{o.input_line}: set a group as group=name, one of '
                        f'{list(GROUPS)}')
    if key in GROUPS and o.type == OverrideType.CHANGE:
      value = o.value()
      if not isinstance(value, str):
        raise ConfigError(f'{o.input_line}: {key}= takes the name of a '
                          f'{key} config: {config_lib.config_names(key)}')
      with open_dict(cfg):
        cfg[key] = config_lib.load_config(key, value)
      continue
    if '.' not in key and isinstance(cfg.get(key), DictConfig):
      raise ConfigError(
          f'{o.input_line}: this app runs a trained policy on its own {key}; '
          f'it can replace {", ".join(GROUPS)} (e.g. terrain=bumpy) and '
          f'change values (e.g. {key}.<key>=<value>)')
    try:
      if o.type == OverrideType.DEL:
        _delete(cfg, key)
      elif o.type == OverrideType.CHANGE:
        _select_existing(cfg, key, app_options)
        OmegaConf.update(cfg, key, o.value(), merge=False)
      else:
        with open_dict(cfg):
          OmegaConf.update(cfg, key, o.value(), merge=False,
                           force_add=True)
    except omegaconf_errors.OmegaConfBaseException as e:
      raise ConfigError(cli.hydra_text(e) + f' (in {o.input_line})') from e
  return cfg


def _select_existing(cfg: DictConfig, key: str,
                     app_options: Sequence[str] = ()) -> None:
  """Raises ConfigError unless dotted `key` is in the config."""
  parent, _, leaf = key.rpartition('.')
  node = OmegaConf.select(cfg, parent) if parent else cfg
  if not isinstance(node, DictConfig) or leaf not in node:
    keys = sorted(node.keys()) if isinstance(node, DictConfig) else []
    extra = (f'; the app\'s options: {", ".join(app_options)}'
             if app_options and not parent else '')
    raise ConfigError(
        f'unknown key {key}; keys under {parent or "the top level"}: '
        f'{", ".join(keys) or "(none)"}{extra} (to add a new key: '
        f'+{key}=...)')


def _delete(cfg: DictConfig, key: str) -> None:
  parent, _, leaf = key.rpartition('.')
  _select_existing(cfg, key)
  node = OmegaConf.select(cfg, parent) if parent else cfg
  with open_dict(cfg):
    del node[leaf]


def check_fits(policy: policies.Policy, path: str, task) -> None:
  """Raises ConfigError unless the policy sees the task's states and gives
  its actions (a policy trained for another task, or before a task change)."""
  spec = task.spec
  if (policy.num_obs, policy.num_actions) != (len(spec.states),
                                              len(spec.actions)):
    raise ConfigError(
        f'policy={path}: it takes {policy.num_obs} observation(s) and gives '
        f'{policy.num_actions} action(s), but task {spec.name!r} has '
        f'{len(spec.states)} state(s) {list(spec.states)} and '
        f'{len(spec.actions)} action(s) {list(spec.actions)}: it was trained '
        'for another task (config=<its run.yaml>)')
