"""Reward terms composed in task configs: R = Σ terms (paper eq. 5).

A term is a function registered with `@term`. Its keyword-only parameters
are what a config entry sets, and it returns the term itself: a function
of the step's state values (name -> value) and the control period Δt,
made once per task and called every control step (a closure over the
parameters: a plain call, where binding keyword arguments every step
costs ~2 µs, docs/performance.md). Parameters annotated `StateName` or
`StateNames` name states (checked against Table 1 at config time, and
measured every step). A config entry names the term and its parameters:

* ``{term: upright}``: 1 per step while the cycle has not fallen (eq. 3);
* ``{term: state, state: pitch, scale: -1}``: scale · X (e.g. R_t = −β);
* ``{term: product, states: [front_tire_height, rear_tire_height]}``:
  scale · Π X (the bunny hop's h_f h_r);
* ``{term: gated, state: yaw_rate, gate: rear_tire_height, above: 0.01}``:
  scale · X · Δt while the gate state exceeds `above` (the pivot's γ̇Δt);
* ``{term: inverse, state: handlebar_error, weight: 0.1, eps: 0.1}``:
  the paper's regularizer w / (|X| + ε).

An entry may also set `label`, its name in logs (`reward/<label>` in
TensorBoard); by default it is the term's name, numbered when a task uses a
term more than once. A new kind of term is one decorated function here.
"""

from __future__ import annotations

import collections
import dataclasses
import functools
import inspect
import math
import typing
from typing import Any, Callable, Dict, List, Mapping, Sequence

from bikestunts.tasks import states as states_lib

StateName = typing.NewType('StateName', str)
StateNames = typing.NewType('StateNames', tuple)

Values = Mapping[str, float]
StepFn = Callable[[Values, float], float]  # (values, Δt) -> the term's value
TermFn = Callable[..., StepFn]  # a registered term: parameters -> StepFn

REGISTRY: Dict[str, TermFn] = {}


def term(fn: TermFn) -> TermFn:
  """Registers a reward term function under its own name."""
  REGISTRY[fn.__name__] = fn
  return fn


# ---- the terms ----------------------------------------------------------------
@term
def upright() -> StepFn:
  """1 per step while the cycle is up (the task adds nothing once fallen)."""
  return lambda values, dt: 1.0


@term
def state(*, state: StateName, scale: float = 1.0) -> StepFn:  # pylint: disable=redefined-outer-name
  """scale · X."""
  return lambda values, dt: scale * values[state]


@term
def product(*, states: StateNames, scale: float = 1.0) -> StepFn:
  """scale · Π X over `states`."""
  return lambda values, dt: scale * math.prod(values[n] for n in states)


@term
def gated(*, state: StateName, gate: StateName, above: float = 0.0,  # pylint: disable=redefined-outer-name
          scale: float = 1.0) -> StepFn:
  """scale · X · Δt while the `gate` state exceeds `above`, else 0."""
  return lambda values, dt: (scale * values[state] * dt
                             if values[gate] > above else 0.0)


@term
def inverse(*, state: StateName, weight: float = 1.0,  # pylint: disable=redefined-outer-name
            eps: float = 0.1) -> StepFn:
  """w / (|X| + ε): largest when X is near zero."""
  return lambda values, dt: weight / (abs(values[state]) + eps)


# ---- configuration ------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Term:
  """One configured reward term.

  Attributes:
    name: The registered term's name.
    label: Its name in logs.
    params: The keyword arguments the config gave.
    states: Every state name the term reads.
  """
  name: str
  label: str
  params: Mapping[str, Any]
  states: Sequence[str]

  def __call__(self, values: Values, dt: float) -> float:
    return self.fn(values, dt)

  @functools.cached_property
  def fn(self) -> StepFn:
    """The step function of the registered term with these parameters,
    made once: the task's reward calls it every control step (without
    `__call__`'s extra call)."""
    return REGISTRY[self.name](**self.params)


def _signature(fn: TermFn):
  """{parameter: (type hint, default)} of a term's keyword-only parameters."""
  hints = typing.get_type_hints(fn)
  return {p.name: (hints.get(p.name), p.default)
          for p in inspect.signature(fn).parameters.values()
          if p.kind is inspect.Parameter.KEYWORD_ONLY}


def parse(config: Sequence[Mapping[str, Any]], task: str) -> List[Term]:
  """Reward terms from a task config, checked at config time.

  Raises:
    ValueError: naming an unknown term, parameter or state, or a missing
      parameter, and the valid ones.
  """
  terms = []
  for k, entry in enumerate(config):
    entry = dict(entry)
    where = f'task {task!r} reward[{k}]'
    name = entry.pop('term', None)
    if name not in REGISTRY:
      raise ValueError(f'{where}: unknown term {name!r}; valid terms: '
                       f'{sorted(REGISTRY)}')
    label = entry.pop('label', None)
    signature = _signature(REGISTRY[name])
    unknown = sorted(set(entry) - set(signature))
    if unknown:
      raise ValueError(f'{where}: unknown key(s) {unknown} for term {name!r}; '
                       f'valid keys: {sorted(signature) + ["label", "term"]}')
    missing = [p for p, (_, default) in signature.items()
               if default is inspect.Parameter.empty and p not in entry]
    if missing:
      raise ValueError(f'{where}: term {name!r} needs {missing}')
    names = []
    for p, value in entry.items():
      hint = signature[p][0]
      if hint is StateName:
        names.append(value)
      elif hint is StateNames:
        entry[p] = tuple(value)
        names.extend(value)
    states_lib.lookup(names, where)
    terms.append(Term(name=name, label=label, params=entry,
                      states=tuple(names)))
  return _labelled(terms, task)


def _labelled(terms: List[Term], task: str) -> List[Term]:
  """Default labels: the term's name, numbered where it repeats."""
  total = collections.Counter(t.name for t in terms)
  seen = collections.Counter()
  out = []
  for t in terms:
    seen[t.name] += 1
    label = t.label or (t.name if total[t.name] == 1
                        else f'{t.name}_{seen[t.name]}')
    out.append(dataclasses.replace(t, label=label))
  labels = [t.label for t in out]
  repeated = sorted({x for x in labels if labels.count(x) > 1})
  if repeated:
    raise ValueError(f'task {task!r} reward: labels must be unique; '
                     f'repeated: {repeated}')
  return out


def term_values(terms: Sequence[Term], values: Values, dt: float
                ) -> List[float]:
  """Each term's value for one step, in order."""
  return [t(values, dt) for t in terms]


def evaluate(terms: Sequence[Term], values: Values, dt: float) -> float:
  """The reward of one step: the sum of the terms, in order."""
  return sum(term_values(terms, values, dt))
