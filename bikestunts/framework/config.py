"""Small helpers shared by the model builders: config parsing and MJCF roots."""

from __future__ import annotations

import dataclasses
import math
import os
import typing
from typing import Any, Mapping

import yaml
from dm_control import mjcf


class ConfigError(ValueError):
  """A config value that cannot run.

  The message names the key, the bad value and what is valid; the apps print
  it as one line (`bikestunts.framework.apps.cli`).
  """


def show(value: Any) -> str:
  """A config value as the command line spells it ('abc', 3, null, true)."""
  if value is None:
    return 'null'
  if isinstance(value, bool):
    return str(value).lower()
  if isinstance(value, str):
    return repr(value)
  return str(value)


def check_int(key: str, value: Any, minimum: typing.Optional[int] = None) -> int:
  """Returns `value` if it is an integer (not a bool) >= `minimum`.

  Raises:
    ConfigError: naming `key`, the value and the valid range.
  """
  if (isinstance(value, bool) or not isinstance(value, int)
      or (minimum is not None and value < minimum)):
    valid = 'an integer' if minimum is None else f'an integer >= {minimum}'
    raise ConfigError(f'{key}={show(value)}: must be {valid}')
  return value


def check_number(key: str, value: Any) -> float:
  """Returns `value` as a float if it is a finite number.

  Raises:
    ConfigError: naming `key` and the value.
  """
  if (isinstance(value, bool) or not isinstance(value, (int, float))
      or not math.isfinite(value)):
    raise ConfigError(f'{key}={show(value)}: must be a number')
  return float(value)


def check_positive(key: str, value: Any) -> float:
  """Returns `value` as a float if it is a finite number > 0.

  Raises:
    ConfigError: naming `key` and the value.
  """
  if (isinstance(value, bool) or not isinstance(value, (int, float))
      or not math.isfinite(value) or value <= 0):
    raise ConfigError(f'{key}={show(value)}: must be a number > 0')
  return float(value)


def new_model(name: str) -> mjcf.RootElement:
  """An empty MJCF model with the compiler settings every builder shares.

  dm_control refuses to attach models whose `<compiler>` differ, so every
  builder starts here.
  """
  model = mjcf.RootElement(model=name)
  model.compiler.angle = 'radian'
  model.compiler.inertiafromgeom = 'auto'
  return model


def to_plain(cfg: Any) -> Any:
  """Converts an OmegaConf node (or anything else) into plain Python data."""
  try:
    from omegaconf import DictConfig, ListConfig, OmegaConf
  except ImportError:  # pragma: no cover - omegaconf ships with hydra-core
    return cfg
  if isinstance(cfg, (DictConfig, ListConfig)):
    return OmegaConf.to_container(cfg, resolve=True)
  return cfg


def _is_dataclass_type(tp) -> bool:
  return isinstance(tp, type) and dataclasses.is_dataclass(tp)


def _unwrap_optional(tp):
  if typing.get_origin(tp) is typing.Union:
    args = [a for a in typing.get_args(tp) if a is not type(None)]
    if len(args) == 1:
      return args[0]
  return tp


def _is_unset(value) -> bool:
  return isinstance(value, str) and value == '???'


def _check_scalar(tp, value, where: str) -> None:
  """Raises ConfigError if a float, int or bool field got another kind of
  value (e.g. task.initial.speed=abc), before any simulation."""
  if tp is float:
    ok = isinstance(value, (int, float)) and not isinstance(value, bool)
  elif tp is int:
    ok = isinstance(value, int) and not isinstance(value, bool)
  elif tp is bool:
    ok = isinstance(value, bool)
  else:
    return
  if not ok:
    raise ConfigError(f'{where}={show(value)}: must be a {tp.__name__}')


def from_mapping(cls, data: Mapping[str, Any], context: str):
  """Builds dataclass `cls` from a mapping, recursing into nested dataclasses.

  Args:
    cls: A dataclass type.
    data: Field values; missing (or '???') fields take their defaults.
    context: Prefix for error messages, e.g. "bike 'road'".

  Returns:
    An instance of `cls`.

  Raises:
    ConfigError: on an unknown key (the message lists the valid ones) or a
      missing required field.
  """
  if not isinstance(data, Mapping):
    raise ConfigError(f'{context}: expected a mapping for {cls.__name__}, '
                     f'got {type(data).__name__}')
  # A mandatory value left unset (OmegaConf's ???, e.g. conf/task_base.yaml)
  # is the string '???' after to_container: not given.
  data = {k: v for k, v in data.items() if not _is_unset(v)}
  hints = typing.get_type_hints(cls)
  fields = {f.name: f for f in dataclasses.fields(cls)}
  unknown = sorted(set(data) - set(fields))
  if unknown:
    raise ConfigError(f'{context}: unknown key(s) {unknown} for '
                     f'{cls.__name__}; valid keys: {sorted(fields)}')
  kwargs = {}
  for name, value in data.items():
    tp = _unwrap_optional(hints[name])
    if value is not None and _is_dataclass_type(tp):
      value = from_mapping(tp, value, f'{context}.{name}')
    elif value is not None:
      _check_scalar(tp, value, f'{context}.{name}')
    kwargs[name] = value
  missing = [n for n, f in fields.items()
             if n not in kwargs and f.default is dataclasses.MISSING
             and f.default_factory is dataclasses.MISSING]
  if missing:
    raise ConfigError(f'{context}: missing required key(s) {missing} for '
                     f'{cls.__name__}')
  return cls(**kwargs)


CONF_DIR = os.path.join(os.path.dirname(os.path.dirname(__file__)), 'conf')


def config_names(group: str) -> list[str]:
  """Names of the configs in a config group (e.g. 'bike' -> ['bmx', ...])."""
  folder = os.path.join(CONF_DIR, group)
  return sorted(f[:-5] for f in os.listdir(folder) if f.endswith('.yaml'))


def load_config(group: str, name: str) -> dict:
  """Loads `conf/<group>/<name>.yaml` as plain data, without Hydra.

  Raises:
    ConfigError: if there is no such config; the message lists valid names.
  """
  names = config_names(group)
  if name not in names:
    raise ConfigError(f'unknown {group} {name!r}; valid: {names}')
  with open(os.path.join(CONF_DIR, group, f'{name}.yaml')) as f:
    return yaml.safe_load(f)
