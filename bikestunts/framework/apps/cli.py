"""The apps' command lines: Hydra's override grammar and one-line errors.

Every app takes `key=value` arguments in Hydra's override grammar:

* `parse` turns them into Hydra `Override`s (`a,b` sweeps only for
  bikestunts-train -m);
* `split` routes them between an app's own options and the config it runs;
* `options` reads an app's options from its YAML in `bikestunts/conf/`,
  rejecting unknown keys and values of another kind than the default;
* `compose` composes a config with Hydra's compose API, and
  `check_hydra_run` composes and checks what a `hydra.main` app would run;
* `check` runs a config-time check, turning its ValueError into a
  `ConfigError`.

Inside `errors(app)` a `ConfigError` is printed as ONE line,
`<app>: <message>`, and the app exits with status 2 (HYDRA_FULL_ERROR=1
shows the traceback instead); Ctrl-C exits with status 130.
"""

from __future__ import annotations

import contextlib
import itertools
import os
import re
import sys
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override, OverrideType
from hydra.errors import HydraException
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf import errors as omegaconf_errors

from bikestunts.framework import config as config_lib

ConfigError = config_lib.ConfigError
BAD_INPUT = 2
INTERRUPTED = 130
CONFIG_MODULE = 'bikestunts.conf'
_HYDRA_FLAGS = ('-m', '--multirun')


def full_error() -> bool:
  """Whether to show tracebacks (Hydra's HYDRA_FULL_ERROR=1)."""
  return os.environ.get('HYDRA_FULL_ERROR') == '1'


def one_line(text: str) -> str:
  """`text` with its lines joined by spaces."""
  return ' '.join(line.strip() for line in str(text).splitlines()
                  if line.strip())


@contextlib.contextmanager
def errors(app: str):
  """Turns ConfigError into one line on stderr and exit status 2."""
  try:
    yield
  except ConfigError as e:
    if full_error():
      raise
    print(f'{app}: {one_line(e)}', file=sys.stderr, flush=True)
    sys.exit(BAD_INPUT)
  except KeyboardInterrupt:
    if full_error():
      raise
    print(f'{app}: interrupted', file=sys.stderr, flush=True)
    sys.exit(INTERRUPTED)


def check(fn: Callable[..., Any], *args, **kwargs) -> Any:
  """Calls config-time check `fn`; a ValueError or TypeError it raises
  (bad config values met while building) becomes a ConfigError."""
  try:
    return fn(*args, **kwargs)
  except ConfigError:
    raise
  except (ValueError, TypeError) as e:
    raise ConfigError(one_line(e)) from e


# ---- parsing and routing ----------------------------------------------------


def usage(doc: str, name: Optional[str] = None) -> str:
  """An app's help: its docstring, then its options YAML if it has one."""
  text = doc.strip()
  if name:
    with open(_options_path(name)) as f:
      text += f'\n\nOptions (bikestunts/conf/{name}.yaml):\n\n' + f.read()
  return text


def parse(argv: Sequence[str], sweeps: bool = False,
          help_text: Optional[str] = None) -> List[Override]:
  """Parses `key=value` arguments with Hydra's override parser.

  Args:
    argv: The arguments (without the program name).
    sweeps: Accept `a,b,...` sweeps (bikestunts-train -m).
    help_text: Printed for -h/--help, which then exits 0.

  Raises:
    ConfigError: for an argument Hydra cannot parse, a --flag, or a sweep.
  """
  if help_text is not None and any(a in ('-h', '--help') for a in argv):
    print(help_text)
    sys.exit(0)
  parser = OverridesParser.create()
  out = []
  for arg in argv:
    if arg.startswith('-'):
      raise ConfigError(f'{arg}: options are key=value (e.g. seed=1), not '
                        '--flags; --help lists them')
    try:
      override, = parser.parse_overrides([arg])
    except HydraException as e:
      raise ConfigError(f'cannot parse {arg!r}: {hydra_text(e)}') from e
    if override.is_sweep_override() and not sweeps:
      raise ConfigError(f'{arg}: sweeps (a,b,...) run with bikestunts-train '
                        '-m; here give one value')
    out.append(override)
  return out


def split(overrides: Sequence[Override], keys: Sequence[str]
          ) -> Tuple[List[Override], List[Override]]:
  """(overrides of the top-level `keys`, the others), in order."""
  mine = [o for o in overrides if o.key_or_group in keys]
  return mine, [o for o in overrides if o.key_or_group not in keys]


def lines(overrides: Sequence[Override]) -> List[str]:
  """The overrides as command-line strings."""
  return [o.input_line for o in overrides]


def _options_path(name: str) -> str:
  return os.path.join(config_lib.CONF_DIR, f'{name}.yaml')


def options(name: str, overrides: Sequence[Override]) -> DictConfig:
  """An app's options: conf/<name>.yaml updated by `key=value` overrides.

  A value must be of the default's kind (an integer for an integer, a
  number for a float, true/false, a string; a list accepts one item); keys
  whose default is null or ??? take any value, and ??? ones are required.

  Raises:
    ConfigError: for an unknown key, a value of the wrong kind, a missing
      required key.
  """
  path = _options_path(name)
  cfg = OmegaConf.load(path)
  defaults = OmegaConf.to_container(cfg)
  for o in overrides:
    key = o.key_or_group
    if o.type != OverrideType.CHANGE or o.package is not None:
      raise ConfigError(f'{o.input_line}: set options as {key}=<value>')
    if key not in defaults:
      raise ConfigError(f'unknown option {key!r} (in {o.input_line}); valid: '
                        f'{", ".join(defaults)}')
    cfg[key] = _of_kind(key, o.value(), defaults[key])
  missing = [k for k in defaults if OmegaConf.is_missing(cfg, k)]
  if missing:
    with open(path) as f:
      first = f.readline().lstrip('# ').strip()
    raise ConfigError(f'missing {missing[0]}=<value>; usage: {first}')
  return cfg


def _of_kind(key: str, value: Any, default: Any) -> Any:
  """`value`, checked (and converted) to the kind of `default`."""
  if default is None or default == '???':
    return value
  number = isinstance(value, (int, float)) and not isinstance(value, bool)
  if isinstance(default, bool):
    ok, kind = isinstance(value, bool), 'true or false'
  elif isinstance(default, int):
    ok, kind = number and isinstance(value, int), 'an integer'
  elif isinstance(default, float):
    ok, kind = number, 'a number'
    value = float(value) if ok else value
  elif isinstance(default, str):
    value = str(value) if number else value
    ok, kind = isinstance(value, str), 'a string'
  elif isinstance(default, list):
    value = value if isinstance(value, list) else [value]
    ok, kind = True, 'a list'
  else:
    ok, kind = True, ''
  if not ok:
    raise ConfigError(f'{key}={config_lib.show(value)}: must be {kind} '
                      f'(default {config_lib.show(default)})')
  return value


# ---- Hydra composition --------------------------------------------------------


def compose(config_name: str, overrides: Sequence[str],
            hydra_node: bool = False) -> DictConfig:
  """Composes conf/<config_name>.yaml with overrides (Hydra's compose API).

  Raises:
    ConfigError: for an unknown group option or key, or anything else Hydra
      or OmegaConf reject, in one line.
  """
  # pylint: disable=import-outside-toplevel
  from hydra import compose as hydra_compose
  from hydra import initialize_config_module
  from hydra.core.global_hydra import GlobalHydra
  try:
    if GlobalHydra.instance().is_initialized():  # inside a hydra.main job
      return hydra_compose(config_name, overrides=list(overrides),
                           return_hydra_config=hydra_node)
    with initialize_config_module(CONFIG_MODULE, version_base=None):
      return hydra_compose(config_name, overrides=list(overrides),
                           return_hydra_config=hydra_node)
  except (HydraException, omegaconf_errors.OmegaConfBaseException) as e:
    raise ConfigError(hydra_text(e)) from e


def plain(cfg: DictConfig) -> Dict[str, Any]:
  """The resolved config as plain data (interpolation errors: ConfigError)."""
  try:
    return OmegaConf.to_container(cfg, resolve=True)
  except omegaconf_errors.OmegaConfBaseException as e:
    raise ConfigError(hydra_text(e)) from e


def check_hydra_run(config_name: str, argv: Sequence[str],
                    check_fn: Callable[[DictConfig, Optional[str]], Any]
                    ) -> None:
  """Composes and checks the job(s) `hydra.main` would run from `argv`.

  A multirun (-m) is expanded into its jobs as the basic sweeper does
  (command-line sweeps and `hydra.sweeper.params`). Hydra's other flags
  (--cfg, --help, ...) run no job: nothing is checked.

  Args:
    config_name: The app's config.
    argv: The command line's arguments.
    check_fn: Called with each job's config (without its `hydra` node) and,
      for a single run, its absolute output folder (None in a multirun).
  """
  if any(a.startswith('-') and a not in _HYDRA_FLAGS for a in argv):
    return
  multirun = any(a in _HYDRA_FLAGS for a in argv)
  overrides = parse([a for a in argv if a not in _HYDRA_FLAGS],
                    sweeps=multirun)
  jobs = _jobs(config_name, overrides) if multirun else [lines(overrides)]
  for job in jobs:
    cfg = compose(config_name, job, hydra_node=True)
    try:
      run_dir = None if multirun else os.path.abspath(cfg.hydra.run.dir)
    except omegaconf_errors.OmegaConfBaseException as e:
      raise ConfigError(hydra_text(e)) from e
    with open_dict(cfg):
      del cfg['hydra']
    check_fn(cfg, run_dir)


def _jobs(config_name: str, overrides: Sequence[Override]) -> List[List[str]]:
  """The override lists of a multirun's jobs (the basic sweeper's product)."""
  fixed = [o.input_line for o in overrides if not o.is_sweep_override()]
  sweeper = compose(config_name, fixed, hydra_node=True).hydra.sweeper
  if not str(sweeper.get('_target_', '')).endswith('BasicSweeper'):
    return [fixed]  # another sweeper draws its own jobs
  params = [f'{k}={v}' for k, v in (sweeper.get('params') or {}).items()]
  choices = {}
  for o in parse(params, sweeps=True) + list(overrides):
    key = o.get_key_element()
    if not o.is_sweep_override():
      choices[key] = [o.input_line]
    elif o.is_discrete_sweep():
      choices[key] = [f'{key}={v}' for v in o.sweep_string_iterator()]
    else:
      return [fixed]
  return [list(job) for job in itertools.product(*choices.values())]


def hydra_text(e: Exception) -> str:
  """A Hydra or OmegaConf error message in one line, with the valid choices
  of an unknown group option and the keys beside an unknown key."""
  cause = e.__cause__ if e.__cause__ is not None else e
  if (isinstance(cause, (omegaconf_errors.ConfigAttributeError,
                         omegaconf_errors.ConfigKeyError))
      and cause.full_key and isinstance(cause.parent_node, DictConfig)
      and cause.key not in cause.parent_node):
    parent = cause.full_key.rpartition('.')[0] or 'the top level'
    keys = sorted(str(k) for k in cause.parent_node.keys()
                  if k != 'hydra' and not str(k).startswith('_'))
    hint = re.search(r'use (\+[^\n]+?)\s*$', str(e), re.MULTILINE)
    return (f'unknown key {cause.full_key}; keys under {parent}: '
            f'{", ".join(keys) or "none yet"}'
            + (f' (to add a new key: {hint.group(1)})' if hint else ''))
  text, options, group = [], [], None
  for line in (l.strip() for l in str(e).splitlines()):
    found = re.match(r"Available options in '(.*)':", line)
    if found:
      group = found.group(1)
    elif line.startswith('Config search path'):
      break
    elif line and group:
      options.append(line)
    elif line and not line.startswith(('object_type=', 'reference_type=')):
      text.append(line)
  message = re.sub(r"^In '[^']*': ", '', ' '.join(text))
  if group:
    message += f'; valid {group} options: {", ".join(options)}'
    if '/' not in group:   # a config file of one's own (docs/mdp.md)
      message += (f' (or a {group}/<name>.yaml of your own in a folder '
                  "named by 'hydra.searchpath=[file://<folder>]')")
  if cause is not e and isinstance(
      cause, omegaconf_errors.OmegaConfBaseException):
    message += f' ({one_line(cause)})'
  return message
