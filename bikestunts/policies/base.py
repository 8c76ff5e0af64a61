"""Policy interface, family registry and the single on-disk format.

Every policy maps (time, observation) to NORMALIZED actions in [-1, 1]; the
task maps them to physical ranges, so policies never know physical units.

File format (all families): a pickle of
  {'format': 'bikestunts-policy', 'version': 1, 'family': name, 'state': ...}
where `state` holds only builtins and numpy arrays (torch tensors are
converted), and is read back with an unpickler that refuses anything else.
"""

import abc
import io
import pickle

import numpy as np

FORMAT = 'bikestunts-policy'
VERSION = 1

# Family name -> Policy subclass; filled by `register`.
FAMILIES = {}


def register(name):
  """Class decorator: adds a Policy subclass to `FAMILIES` under `name`."""
  def wrap(cls):
    if name in FAMILIES and FAMILIES[name] is not cls:
      raise ValueError(f'policy family {name!r} registered twice')
    cls.family = name
    FAMILIES[name] = cls
    return cls
  return wrap


class Policy(abc.ABC):
  """Maps (t, obs) to normalized actions in [-1, 1].

  Attributes:
    family: registry name of the subclass.
    num_obs: length of the observation vector `act` expects.
    num_actions: length of the action vector `act` returns.
  """

  family = None
  num_obs: int
  num_actions: int

  @abc.abstractmethod
  def act(self, t: float, obs: np.ndarray) -> np.ndarray:
    """Returns actions in [-1, 1], shape (num_actions,), for time t, obs."""

  def reset(self):
    """Called at the start of every episode (default: nothing to reset)."""

  @abc.abstractmethod
  def get_state(self) -> dict:
    """Returns everything needed to rebuild the policy (builtins, numpy)."""

  @classmethod
  @abc.abstractmethod
  def from_state(cls, state: dict) -> 'Policy':
    """Rebuilds a policy from `get_state()` output."""

  def to_record(self) -> dict:
    """The policy as a self-describing dict (what `save` pickles)."""
    return {'format': FORMAT, 'version': VERSION, 'family': self.family,
            'state': self.get_state()}

  def save(self, path):
    """Writes the policy to `path`; read it back with `load(path)`."""
    with open(path, 'wb') as f:
      pickle.dump(self.to_record(), f, protocol=pickle.HIGHEST_PROTOCOL)


class FixedSizePolicy(Policy):
  """A policy fully described by a flat parameter vector (for CMA-ES)."""

  @property
  @abc.abstractmethod
  def num_params(self) -> int:
    """Length of the parameter vector."""

  @abc.abstractmethod
  def get_params(self) -> np.ndarray:
    """Returns a copy of the parameters as a float64 vector."""

  @abc.abstractmethod
  def set_params(self, theta: np.ndarray):
    """Sets the parameters from a vector of length num_params."""

  def with_params(self, theta: np.ndarray) -> 'FixedSizePolicy':
    """A copy of this policy (same hyperparameters) with parameters theta."""
    policy = type(self).from_state(self.get_state())
    policy.set_params(theta)
    return policy


class _SafeUnpickler(pickle.Unpickler):
  """Unpickles builtins and numpy arrays only (policy files are data)."""

  _ALLOWED = {
      ('builtins', 'complex'), ('builtins', 'set'), ('builtins', 'frozenset'),
      ('builtins', 'slice'), ('builtins', 'range'),
      ('collections', 'OrderedDict'),
  }

  def find_class(self, module, name):
    if (module, name) in self._ALLOWED or module.split('.')[0] == 'numpy':
      return super().find_class(module, name)
    raise pickle.UnpicklingError(
        f'policy file refers to {module}.{name}; only builtins and numpy '
        'arrays are allowed')


def from_record(record) -> Policy:
  """Rebuilds a policy from a `Policy.to_record()` dict."""
  if not isinstance(record, dict) or record.get('format') != FORMAT:
    raise ValueError(f'not a {FORMAT} record')
  if record.get('version') != VERSION:
    raise ValueError(f'unsupported {FORMAT} version {record.get("version")!r} '
                     f'(this code reads version {VERSION})')
  family = record.get('family')
  if family not in FAMILIES:
    raise ValueError(f'unknown policy family {family!r}; '
                     f'known: {sorted(FAMILIES)}')
  return FAMILIES[family].from_state(record['state'])


def load(path) -> Policy:
  """Reads a policy written by `Policy.save`, whatever its family.

  Raises:
    ValueError: the file is not a (readable) bikestunts policy file.
  """
  with open(path, 'rb') as f:
    data = f.read()
  try:
    record = _SafeUnpickler(io.BytesIO(data)).load()
  except Exception as e:
    raise ValueError(f'{path}: not a {FORMAT} file ({e})') from e
  try:
    return from_record(record)
  except ValueError as e:
    raise ValueError(f'{path}: {e}') from e
