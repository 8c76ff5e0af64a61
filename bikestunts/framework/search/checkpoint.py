"""Atomic per-generation checkpoints (pickle files).

A checkpoint is a dict, by convention
  {'generation': int, 'search': Search.state_dict(),
   'evaluator': Evaluator.state_dict(), ...anything the app adds}.
`save` writes a temporary file in the same directory, fsyncs it and renames
it over `path`, so a crash never leaves a truncated checkpoint behind.
Checkpoints are pickles: load only files you wrote yourself.
"""

import os
import pickle
import tempfile


def save(path, state):
  """Writes `state` to `path` atomically (temp file + os.replace)."""
  path = os.fspath(path)
  directory = os.path.dirname(os.path.abspath(path))
  os.makedirs(directory, exist_ok=True)
  fd, tmp = tempfile.mkstemp(prefix='.' + os.path.basename(path) + '.',
                             suffix='.tmp', dir=directory)
  try:
    with os.fdopen(fd, 'wb') as f:
      pickle.dump(state, f, protocol=pickle.HIGHEST_PROTOCOL)
      f.flush()
      os.fsync(f.fileno())
    os.replace(tmp, path)
  except BaseException:
    if os.path.exists(tmp):
      os.remove(tmp)
    raise


def load(path):
  """Reads a checkpoint written by `save`."""
  with open(os.fspath(path), 'rb') as f:
    return pickle.load(f)


def make_state(search, evaluator=None, **extra):
  """The conventional checkpoint dict for `search` (and `evaluator`)."""
  state = {'generation': search.generation, 'search': search.state_dict()}
  if evaluator is not None:
    state['evaluator'] = evaluator.state_dict()
  state.update(extra)
  return state


def restore(state, search, evaluator=None):
  """Loads a `make_state` dict into a freshly built search (and evaluator)."""
  search.load_state_dict(state['search'])
  if evaluator is not None and 'evaluator' in state:
    evaluator.load_state_dict(state['evaluator'])
  return state
