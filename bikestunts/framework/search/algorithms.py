"""Ask/tell search algorithms: NEAT (neat-python) and CMA-ES (pycma).

Both MAXIMIZE. One generation is

  candidates = search.ask()
  values = evaluator.map(objective, candidates, search.generation_seed)
  stats = search.tell(values)

`generation_seed` is derived from the run seed and the generation index
only, so every candidate of a generation sees the same initial states and a
resumed run sees the same seeds as an uninterrupted one.

Each algorithm owns its random state: neat-python draws from Python's global
`random`, so NeatSearch swaps its own state in around every call into neat
and the caller's state back afterwards; pycma is given a private numpy
RandomState. Objectives run in this process (SerialEvaluator) may therefore
use the global generators without changing the search, and `state_dict()`
captures everything needed to continue exactly.
"""

import copy
import dataclasses
import itertools
import pickle
import random
import typing

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.search import frozen_part

STATE_VERSION = 1


def generation_seed(seed, generation):
  """Seed shared by all candidates of `generation` of a run seeded `seed`."""
  sequence = np.random.SeedSequence(entropy=int(seed),
                                    spawn_key=(int(generation),))
  return int(sequence.generate_state(1, dtype=np.uint32)[0])


@dataclasses.dataclass
class GenerationStats:
  """Summary of one told generation (values are fitnesses, higher is better).

  `species`, `best_hidden_nodes` and `best_enabled_connections` describe the
  generation's best NEAT genome and are None for CMA.
  """
  generation: int
  best: float
  mean: float
  median: float
  std: float
  min: float
  max: float
  best_ever: float
  best_ever_candidate: typing.Any = dataclasses.field(repr=False,
                                                      default=None)
  improved: bool = False
  validation: typing.Optional[float] = None
  species: typing.Optional[int] = None
  best_hidden_nodes: typing.Optional[int] = None
  best_enabled_connections: typing.Optional[int] = None

  def scalars(self):
    """Numeric fields only (for TensorBoard / JSON logs)."""
    # Not dataclasses.asdict: it would deep-copy the candidate.
    return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
            if f.name != 'best_ever_candidate'
            and getattr(self, f.name) is not None}


class Search:
  """Base class: generation bookkeeping, best-ever tracking and patience.

  The best ever is the candidate with the highest value so far: its own
  value, or, when `tell` gets one, its value on common validation episodes
  (the same for every generation, so that generations compare fairly).

  Args:
    seed: run seed.
    generations: generation limit.
    patience: stop after this many told generations without improvement of
      the best-ever value; None disables.
  """

  def __init__(self, seed, generations=50, patience=None):
    self.seed = int(seed)
    self.generations = int(generations)
    self.patience = None if patience is None else int(patience)
    self.generation = 0
    self.best_value = -np.inf
    self.best_candidate = None
    self.since_improvement = 0
    self.history = []
    self._asked = None

  @property
  def best(self):
    """(best candidate ever, its value); (None, -inf) before any tell."""
    return self.best_candidate, self.best_value

  @property
  def generation_seed(self):
    """Seed for evaluating the current (asked) generation."""
    return generation_seed(self.seed, self.generation)

  @property
  def done(self):
    return self.done_reason is not None

  @property
  def done_reason(self):
    """Why the search stopped ('generations', 'patience', ...) or None."""
    if self.generation >= self.generations:
      return 'generations'
    if self.patience is not None and self.since_improvement >= self.patience:
      return 'patience'
    return None

  def ask(self):
    """Candidates of the current generation (same list until `tell`)."""
    if self._asked is None:
      self._asked = self._ask()
    return self._asked

  def tell(self, values, validated=None):
    """Records the values of the asked candidates and advances a generation.

    Args:
      values: finite floats (to maximize), in the order of `ask()`.
      validated: optional (index, value): the candidate this generation
        offers as its best, chosen on common validation episodes, and its
        validation value. Best-ever and patience then use validation values
        (each generation's own episodes differ, and an easy draw would crown
        a mediocre candidate); None uses the generation's best own value.

    Returns:
      GenerationStats of the told generation.
    """
    candidates = self.ask()
    values = np.asarray(values, dtype=float)
    if values.shape != (len(candidates),):
      raise ValueError(f'expected {len(candidates)} values, got shape '
                       f'{values.shape}')
    if not np.all(np.isfinite(values)):
      raise ValueError('non-finite values; map failures to a finite '
                       'failed_value (the evaluators do)')
    index = int(np.argmax(values))  # First of equals: deterministic.
    offered, offered_value = (index, values[index]) if validated is None else (
        int(validated[0]), float(validated[1]))
    improved = bool(offered_value > self.best_value)
    snapshot = self._snapshot(candidates[offered]) if improved else None
    extra = self._tell(candidates, values, index)
    if improved:
      self.best_value = float(offered_value)
      self.best_candidate = snapshot
      self.since_improvement = 0
    else:
      self.since_improvement += 1
    stats = GenerationStats(
        generation=self.generation, best=float(values[index]),
        mean=float(values.mean()), median=float(np.median(values)),
        std=float(values.std()), min=float(values.min()),
        max=float(values.max()), best_ever=self.best_value,
        best_ever_candidate=self.best_candidate, improved=improved,
        validation=None if validated is None else float(offered_value),
        **extra)
    self.history.append(stats.scalars())
    self.generation += 1
    self._asked = None
    return stats

  def _ask(self):
    raise NotImplementedError

  def _snapshot(self, candidate):
    """A copy of `candidate` that later generations cannot change."""
    return copy.deepcopy(candidate)

  def _tell(self, candidates, values, best_index):
    """Advances the library; returns extra GenerationStats fields."""
    raise NotImplementedError

  def state_dict(self):
    """Everything needed to continue exactly (picklable)."""
    return {
        'version': STATE_VERSION, 'algorithm': type(self).__name__,
        'seed': self.seed, 'generation': self.generation,
        'best_value': self.best_value,
        'best_candidate': pickle.dumps(self.best_candidate),
        'since_improvement': self.since_improvement,
        'history': list(self.history), 'asked': pickle.dumps(self._asked),
        'algo': self._algo_state(),
    }

  def load_state_dict(self, state):
    """Restores `state_dict()`; generations/patience stay as constructed."""
    if state['algorithm'] != type(self).__name__:
      raise ValueError(f"state is for {state['algorithm']}, not "
                       f'{type(self).__name__}')
    if state['seed'] != self.seed:
      raise ValueError(f"state has seed {state['seed']}, search has "
                       f'{self.seed}')
    self.generation = state['generation']
    self.best_value = state['best_value']
    self.best_candidate = pickle.loads(state['best_candidate'])
    self.since_improvement = state['since_improvement']
    self.history = list(state['history'])
    self._load_algo_state(state['algo'])
    self._asked = pickle.loads(state['asked'])
    self._relink()

  def _algo_state(self):
    raise NotImplementedError

  def _load_algo_state(self, state):
    raise NotImplementedError

  def _relink(self):
    """Hook: after loading, point candidates at the restored objects."""


class NeatCandidate(typing.NamedTuple):
  """A NEAT candidate: the genome and the neat config to build its network."""
  genome: typing.Any
  config: typing.Any


def _reporter():
  import neat  # pylint: disable=import-outside-toplevel

  class EvaluationReporter(neat.reporting.BaseReporter):
    """Captures species count and the best genome after evaluation."""

    def __init__(self):
      self.species = None
      self.best_genome = None

    def post_evaluate(self, config, population, species, best_genome):
      del config, population
      self.species = len(species.species)
      self.best_genome = best_genome

  return EvaluationReporter()


def topology(genome, config):
  """(hidden node count, enabled connection count) of a neat genome."""
  outputs = set(config.genome_config.output_keys)
  hidden = sum(1 for k in genome.nodes if k not in outputs)
  enabled = sum(1 for c in genome.connections.values() if c.enabled)
  return hidden, enabled


def candidate_config(config):
  """A shallow copy of a neat config, for candidates and objectives (what
  goes to workers), without the node-key counter.

  neat's genome config pickles its counter by drawing the next key from it.
  Candidates sent to worker processes would each time take a key that the
  search's next add-node mutation then does not get, and the result would
  depend on the evaluator and its chunking. Networks need no counter.
  (`copy.copy` would draw too: it goes through `__getstate__`.)
  """
  genome_config = object.__new__(type(config.genome_config))
  genome_config.__dict__.update(config.genome_config.__dict__)
  genome_config.node_indexer = None
  candidate_config = object.__new__(type(config))
  candidate_config.__dict__.update(config.__dict__)
  candidate_config.genome_config = genome_config
  return candidate_config


class NeatSearch(Search):
  """NEAT through neat-python's own `Population`, one generation per tell.

  `ask()` hands out the genomes of `population.population` (sorted by key);
  `tell(values)` calls `population.run(assign, 1)` where `assign` only
  writes the told values into those genomes, so neat's own evaluation
  bookkeeping, reporters, reproduction and speciation run unchanged and the
  next ask() returns the offspring.

  Args:
    neat_config: neat.Config (e.g. from policies.neat.make_neat_config).
      The search works on a deep copy (neat stores its innovation tracker
      on the genome config) with fitness termination disabled: a reached
      threshold would make Population.run return before reproducing.
    seed: run seed (also seeds neat's draws, isolated from global random).
    generations: generation limit.
    patience: see Search.
    reporters: extra neat reporters (plug-ins) to add to the population.
    frozen: A `frozen_part.FrozenPart` (two-step learning): every genome
      holds it exactly, from the initial population on.
    initial: A `frozen_part.FrozenPart` to start from (a warm start): every
      genome of the initial population holds it, and all but the first are
      then mutated once; the search changes it freely afterwards.
  """

  def __init__(self, neat_config, seed, generations=50, patience=None,
               reporters=(), frozen=None, initial=None):
    super().__init__(seed, generations, patience)
    import neat  # pylint: disable=import-outside-toplevel
    config = copy.deepcopy(neat_config)
    config.no_fitness_termination = True
    self._rng_state = random.getstate()  # Replaced by Population(seed=).
    self._evaluation = _reporter()
    self._extra_reporters = list(reporters)
    # Population(seed=...) reseeds global random; _with_rng confines it.
    self.population = self._with_rng(
        lambda: neat.Population(config, seed=self.seed))
    if initial is not None:
      self._with_rng(self._start_from, initial)
    self.frozen = frozen
    if frozen is not None:
      frozen_part.reserve_node_keys(frozen, self.config.genome_config)
      # A warm start keeps its own weights into the frozen nodes.
      self._impose_frozen(initial=initial is None)
    self._add_reporters()

  def _start_from(self, initial):
    genome_config = self.config.genome_config
    frozen_part.reserve_node_keys(initial, genome_config)
    population = self.population.population
    for i, key in enumerate(sorted(population)):
      initial.impose(population[key], genome_config, initial=True)
      if i:
        population[key].mutate(genome_config)
    # Speciate the new genomes (neat speciated the random ones).
    self.population.species.speciate(self.config, population,
                                     self.population.generation)

  @property
  def config(self):
    return self.population.config

  def _add_reporters(self):
    self.population.add_reporter(self._evaluation)
    for reporter in self._extra_reporters:
      self.population.add_reporter(reporter)

  def _with_rng(self, fn, *args):
    """Calls fn with Python's global random set to this search's state."""
    outside = random.getstate()
    random.setstate(self._rng_state)
    try:
      return fn(*args)
    finally:
      self._rng_state = random.getstate()
      random.setstate(outside)

  def _impose_frozen(self, initial=False):
    for genome in self.population.population.values():
      self.frozen.impose(genome, self.config.genome_config, initial=initial)

  def _ask(self):
    population = self.population.population
    config = candidate_config(self.config)
    return [NeatCandidate(population[k], config) for k in sorted(population)]

  def _snapshot(self, candidate):
    # Elites are the same objects next generation (their fitness gets
    # overwritten); copy the genome, share the config.
    return NeatCandidate(copy.deepcopy(candidate.genome), candidate.config)

  def _tell(self, candidates, values, best_index):
    fitness = {c.genome.key: float(v) for c, v in zip(candidates, values)}

    def assign(genomes, config):
      del config
      if sorted(fitness) != sorted(k for k, _ in genomes):
        raise RuntimeError('population changed between ask() and tell()')
      for key, genome in genomes:
        genome.fitness = fitness[key]

    best_genome = candidates[best_index].genome
    hidden, enabled = topology(best_genome, self.config)
    self._with_rng(self.population.run, assign, 1)
    if self.frozen is not None:  # reproduction may have changed it
      self._impose_frozen()
    return {'species': self._evaluation.species, 'best_hidden_nodes': hidden,
            'best_enabled_connections': enabled}

  def state_dict(self):
    # neat's genome config pickles its node-key counter by drawing the next
    # key from it, once per pickle of the config: a run that saves its state
    # would skip keys that a run resumed from that state uses. The counter
    # is kept out of the pickles and saved as the next key instead.
    genome_config = self.config.genome_config
    indexer, genome_config.node_indexer = genome_config.node_indexer, None
    following = None if indexer is None else next(indexer)
    try:
      state = super().state_dict()
    finally:
      genome_config.node_indexer = (None if following is None
                                    else itertools.count(following))
    state['algo']['next_node_key'] = following
    return state

  def _algo_state(self):
    # The population is pickled without reporters (they may hold writers);
    # one ReporterSet is shared by population, species, reproduction and
    # stagnation, so emptying it detaches them all.
    reporter_set = self.population.reporters
    kept = reporter_set.reporters
    reporter_set.reporters = []
    try:
      population = pickle.dumps(self.population)
    finally:
      reporter_set.reporters = kept
    return {'population': population, 'random': self._rng_state,
            'frozen': self.frozen}

  def _load_algo_state(self, state):
    self.population = pickle.loads(state['population'])
    # neat keeps the innovation tracker on the genome config too.
    self.config.genome_config.innovation_tracker = (
        self.population.reproduction.innovation_tracker)
    self._rng_state = state['random']
    if state.get('next_node_key') is not None:
      self.config.genome_config.node_indexer = itertools.count(
          state['next_node_key'])
    self.frozen = state.get('frozen')
    self._add_reporters()

  def _relink(self):
    # Unpickled candidates carry their own config copies; share ours, and
    # hand out the restored population's genomes for a pending ask().
    if self.best_candidate is not None:
      self.best_candidate = NeatCandidate(self.best_candidate.genome,
                                          self.config)
    if self._asked is not None:
      self._asked = self._ask()


class CmaSearch(Search):
  """CMA-ES through pycma's ask/tell interface (values are maximized).

  pycma's `seed` option only seeds numpy's GLOBAL generator, and pickling an
  optimizer whose `randn` is the global `np.random.randn` silently snapshots
  a copy of that generator, so a resumed run would diverge. Instead pycma
  gets its own `np.random.RandomState` (seeded from the run seed) as its
  `randn` option; it is pickled with the optimizer, is untouched by other
  code, and pycma makes no other random draws in ask/tell.

  Args:
    x0: initial mean (1-D array).
    sigma0: initial step size.
    seed: run seed.
    pop_size: candidates per generation.
    generations: generation limit.
    patience: see Search.
    bounds: None or [lower, upper] (scalars or per-coordinate lists).
    options: extra pycma options.
    cma_stop: also stop on pycma's own termination criteria (tolfun,
      tolx, ...). Off by default: with noisy episode returns and clipped
      failures, a flat generation would end the run early.
  """

  def __init__(self, x0, sigma0, seed, pop_size=90, generations=50,
               patience=None, bounds=None, options=None, cma_stop=False):
    super().__init__(seed, generations, patience)
    self.cma_stop = bool(cma_stop)
    import cma  # pylint: disable=import-outside-toplevel
    self.random_state = np.random.RandomState(
        np.random.SeedSequence(self.seed).generate_state(4))
    opts = {'randn': self.random_state.randn,
            'seed': np.nan,  # Do not (re)seed the global generator.
            'popsize': int(pop_size), 'verbose': -9, 'verb_log': 0,
            'verb_disp': 0, 'maxiter': np.inf}
    if bounds is not None:
      opts['bounds'] = list(bounds)
    opts.update(options or {})
    self.es = cma.CMAEvolutionStrategy(np.asarray(x0, dtype=float),
                                       float(sigma0), opts)

  @property
  def done_reason(self):
    reason = super().done_reason
    if reason is None and self.cma_stop and self.es.stop():
      reason = 'cma:' + ','.join(sorted(self.es.stop()))
    return reason

  def _ask(self):
    return [np.array(x, dtype=float) for x in self.es.ask()]

  def _tell(self, candidates, values, best_index):
    self.es.tell(candidates, list(-values))
    return {}

  def _algo_state(self):
    # One pickle keeps es.opts['randn'] and the sampler bound to one
    # RandomState.
    return {'es': pickle.dumps(self.es)}

  def _load_algo_state(self, state):
    self.es = pickle.loads(state['es'])
    self.random_state = self.es.opts['randn'].__self__


def cma_search(x0, sigma0, seed, initial=None, family=None, state_names=(),
               action_names=(), **kwargs):
  """Builds a CmaSearch from algo/cma.yaml fields (Hydra `_partial_`).

  `initial` names a policy file with its run.yaml (or `zoo:<task>`) of this
  run's policy `family`, size, states and actions: its parameters are the
  initial mean instead of `x0` (a warm start, e.g. to refine a policy on
  more episodes a candidate). A linear policy may also start from one
  trained on some of the task's states and actions (a first step): it is
  embedded with zero weights on the rest. The app supplies `family` and
  the task's `state_names` and `action_names` to check it against.
  """
  if initial is not None:
    x0 = _initial_params(initial, len(x0), family, state_names, action_names)
  return CmaSearch(x0, sigma0, seed, **kwargs)


def _initial_params(source, size, family, state_names, action_names):
  """The parameter vector of the policy `source` names (`cma_search`)."""
  from bikestunts.tasks import phases  # pylint: disable=import-outside-toplevel
  start = phases.load_frozen(source)
  states, actions = [s.name for s in start.states], list(start.actions)
  got = getattr(start.policy, 'family', type(start.policy).__name__)
  if states != list(state_names) or actions != list(action_names):
    if got == family == 'linear' and set(states) <= set(state_names) and (
        set(actions) <= set(action_names)):
      return _embedded(start.policy, states, actions, list(state_names),
                       list(action_names))
    raise config_lib.ConfigError(
        f'algo.initial={source}: trained on states {states} and actions '
        f'{actions}; this task has {list(state_names)} and '
        f'{list(action_names)} (a linear policy can start from one whose '
        'states and actions are all among the task\'s)')
  theta = (np.asarray(start.policy.get_params(), dtype=float)
           if hasattr(start.policy, 'get_params') else np.zeros(0))
  if got != family or theta.shape != (size,):
    raise config_lib.ConfigError(
        f'algo.initial={source}: a {got} policy with {theta.size} '
        f'parameters; this run searches a {family} policy with {size}: '
        'start from a policy of the same family and size')
  return theta


def _embedded(policy, states, actions, state_names, action_names):
  """A linear policy's parameters on a task with more states or actions:
  zero weights from the new states, zero rows for the new actions (each
  new action at the middle of its range), the rest as they were (a
  two-step second step for CMA)."""
  from bikestunts.policies import linear  # pylint: disable=import-outside-toplevel
  rows = [action_names.index(a) for a in actions]
  cols = [state_names.index(s) for s in states]
  out = linear.LinearPolicy(len(state_names), len(action_names))
  out.weight[np.ix_(rows, cols)] = policy.weight
  out.bias[rows] = policy.bias
  return out.get_params()


def neat_search(num_inputs, num_outputs, seed, pop_size=90, generations=50,
                survival_threshold=0.2, structural_mutation=True,
                patience=None, reporters=(), genome_params=None, freeze=None,
                initial=None, state_names=(), action_names=()):
  """Builds a NeatSearch from algo/neat*.yaml fields (Hydra `_partial_`).

  `genome_params` are the policy config's mutation settings
  (conf/policy/neat.yaml, passed to `make_neat_config`). `freeze` names a
  first step's NEAT policy (a file with its run.yaml, or `zoo:<task>`) to
  keep frozen in every genome (two-step learning, `frozen_part`); the app
  supplies the task's `state_names` and `action_names` it is mapped onto.
  `initial` names a NEAT policy the same way to start from (a warm start:
  the initial population holds it, mutated; nothing stays frozen).
  """
  def part(source, key):
    return None if source is None else frozen_part.FrozenPart.from_policy(
        source, state_names, action_names, key=key)

  frozen, start = part(freeze, 'algo.freeze'), part(initial, 'algo.initial')
  if frozen is not None and start is not None and not frozen.within(start):
    # Both number their hidden nodes from the outputs on: another network
    # would have its nodes overwritten by the frozen ones.
    raise config_lib.ConfigError(
        f'algo.initial={initial} does not hold algo.freeze={freeze}\'s '
        'network: warm-start a second step from a policy trained with that '
        'freeze')
  from bikestunts.policies import neat as neat_policy  # pylint: disable=import-outside-toplevel
  config = neat_policy.make_neat_config(
      num_inputs, num_outputs, pop_size=pop_size,
      survival_threshold=survival_threshold,
      structural_mutation=structural_mutation, **dict(genome_params or {}))
  return NeatSearch(config, seed, generations=generations, patience=patience,
                    reporters=reporters, frozen=frozen, initial=start)
