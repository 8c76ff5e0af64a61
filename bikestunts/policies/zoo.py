"""The policy zoo: trained policies shipped in the package.

`bikestunts/zoo/<task>/` holds `best.policy`, the `run.yaml` it was trained
with and `COMMAND`, the command that trained it. `zoo:<task>` names one
wherever a policy file is expected (`bikestunts-eval policy=zoo:curb`, a
task phase's `frozen: [zoo:balance_steer]`). `zoo:<folder>/<part>` names
a part that a stunt's phases run frozen or its search starts from (not a
task of its own),
`bikestunts/zoo/<folder>/<part>/` (its `best.policy` and a `run.yaml`
giving its states and actions; e.g. `zoo:pivot_parts/approach`).
"""

from __future__ import annotations

import os

from bikestunts.framework.config import ConfigError

ZOO_DIR = os.path.join(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))), 'zoo')
PREFIX = 'zoo:'


def names() -> list:
  """The tasks with a policy in the zoo (bikestunts/zoo/<task>/best.policy)."""
  if not os.path.isdir(ZOO_DIR):
    return []
  return sorted(n for n in os.listdir(ZOO_DIR)
                if os.path.isfile(os.path.join(ZOO_DIR, n, 'best.policy')))


def parts(folder: str) -> list:
  """The parts in bikestunts/zoo/<folder>/ (`zoo:<folder>/<part>`)."""
  root = os.path.join(ZOO_DIR, folder)
  if not os.path.isdir(root):
    return []
  return sorted(n for n in os.listdir(root)
                if os.path.isfile(os.path.join(root, n, 'best.policy')))


def path(name: str) -> str:
  """The zoo policy of task `name`, or of the part `<folder>/<part>`.

  Raises:
    ConfigError: naming the zoo's policies (or the folder's parts) if
      there is none of that name.
  """
  if '/' in name:
    folder, _, part = name.partition('/')
    if part not in parts(folder):
      raise ConfigError(f'policy=zoo:{name}: no such zoo part; valid: '
                        f'{[f"{PREFIX}{folder}/{n}" for n in parts(folder)]}')
    return os.path.join(ZOO_DIR, folder, part, 'best.policy')
  if name not in names():
    raise ConfigError(f'policy=zoo:{name}: no such zoo policy; valid: '
                      f'{[PREFIX + n for n in names()]}')
  return os.path.join(ZOO_DIR, name, 'best.policy')


def run_config(name: str) -> dict:
  """The composed config the zoo policy of task `name` was trained with."""
  import yaml  # pylint: disable=import-outside-toplevel
  with open(os.path.join(os.path.dirname(path(name)), 'run.yaml')) as f:
    return yaml.safe_load(f)


def resolve(value: str) -> str:
  """The file a policy reference names: `zoo:<task>` or a path."""
  if value.startswith(PREFIX):
    return path(value[len(PREFIX):])
  return os.path.abspath(os.path.expanduser(value))
