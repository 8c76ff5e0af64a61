"""Reward terms composed in task configs: R = Σ terms (paper eq. 5).

Each config entry names a `term` and its parameters:

* ``{term: upright}``: 1 per step while the cycle has not fallen (eq. 3);
* ``{term: state, state: pitch, scale: -1}``: scale · X (e.g. R_t = −β);
* ``{term: product, states: [front_tire_height, rear_tire_height]}``:
  scale · Π X (the bunny hop's h_f h_r);
* ``{term: gated, state: yaw_rate, gate: rear_tire_height, above: 0.01}``:
  scale · X · Δt while the gate state exceeds `above` (the pivot's γ̇Δt);
* ``{term: inverse, state: handlebar_error, weight: 0.1, eps: 0.1}``:
  the paper's regularizer w / (|X| + ε).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, List, Mapping, Sequence

from bikestunts.tasks import states as states_lib

TERMS = ('upright', 'state', 'product', 'gated', 'inverse')


@dataclasses.dataclass
class Term:
  """One configured reward term (see the module docstring)."""
  term: str
  state: str = ''
  states: Sequence[str] = ()
  scale: float = 1.0
  gate: str = ''
  above: float = 0.0
  weight: float = 1.0
  eps: float = 0.1

  def state_names(self) -> List[str]:
    names = list(self.states) + [n for n in (self.state, self.gate) if n]
    return names


def parse(config: Sequence[Mapping[str, Any]], task: str) -> List[Term]:
  """Reward terms from a task config, checked at config time.

  Raises:
    ValueError: naming an unknown term, parameter or state and the valid ones.
  """
  fields = {f.name for f in dataclasses.fields(Term)}
  terms = []
  for k, entry in enumerate(config):
    entry = dict(entry)
    where = f'task {task!r} reward[{k}]'
    if entry.get('term') not in TERMS:
      raise ValueError(f'{where}: unknown term {entry.get("term")!r}; valid '
                       f'terms: {list(TERMS)}')
    unknown = sorted(set(entry) - fields)
    if unknown:
      raise ValueError(f'{where}: unknown key(s) {unknown}; valid keys: '
                       f'{sorted(fields)}')
    term = Term(**entry)
    states_lib.lookup(term.state_names(), where)
    needed = {'state': ['state'], 'gated': ['state', 'gate'],
              'inverse': ['state'], 'product': ['states']}.get(term.term, [])
    for key in needed:
      if not getattr(term, key):
        raise ValueError(f'{where}: term {term.term!r} needs {key!r}')
    terms.append(term)
  return terms


def evaluate(terms: Sequence[Term], values: Mapping[str, float],
             dt: float) -> float:
  """The reward of one step from precomputed state values.

  Args:
    terms: Parsed terms.
    values: State name -> value for every state the terms use.
    dt: Control period, s.
  """
  total = 0.0
  for t in terms:
    if t.term == 'upright':
      total += 1.0
    elif t.term == 'state':
      total += t.scale * values[t.state]
    elif t.term == 'product':
      total += t.scale * math.prod(values[n] for n in t.states)
    elif t.term == 'gated':
      if values[t.gate] > t.above:
        total += t.scale * values[t.state] * dt
    else:  # inverse
      total += t.weight / (abs(values[t.state]) + t.eps)
  return total
