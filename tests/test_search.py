"""Search layer: NEAT/CMA ask-tell, evaluator back-ends, checkpoints."""

import logging
import math
import os
import random
import select
import signal
import subprocess
import sys

import hydra
import neat
import numpy as np
import omegaconf
import pytest

from bikestunts.framework import config as config_lib
from bikestunts.framework.search import checkpoint
from bikestunts.framework.search import evaluators
from bikestunts.framework.search import algorithms as search
from bikestunts.policies import neat as neat_policy

CONF = os.path.join(os.path.dirname(__file__), '..', 'bikestunts', 'conf')

def neat_config(structural_mutation=True, pop_size=20, bias=True):
  """The project's NEAT config for 2 inputs and 1 output (AND needs a
  bias: without one σ(0) = 0.5 at (0, 0))."""
  return neat_policy.make_neat_config(
      2, 1, pop_size=pop_size, structural_mutation=structural_mutation,
      bias=bias)


# Toy objectives (module level so worker processes can unpickle them).

_AND = [((0.0, 0.0), 0.0), ((0.0, 1.0), 0.0), ((1.0, 0.0), 0.0),
        ((1.0, 1.0), 1.0)]


def and_fitness(candidate, generation_seed):
  """4 - squared error of a NEAT network on AND (max 4)."""
  del generation_seed
  genome, config = candidate
  net = neat.nn.FeedForwardNetwork.create(genome, config)
  return 4.0 - sum((net.activate(x)[0] - y)**2 for x, y in _AND)


def noisy_and_fitness(candidate, generation_seed):
  """AND fitness plus noise drawn from the generation seed and genome key,
  and global-RNG use that must not disturb the search."""
  random.random()
  np.random.rand()
  rng = np.random.default_rng([generation_seed, candidate.genome.key])
  return and_fitness(candidate, generation_seed) + 0.1 * rng.normal()


def quadratic(x, generation_seed):
  """-|x - 1|^2 (max 0 at x = 1)."""
  del generation_seed
  return -float(np.sum((np.asarray(x) - 1.0)**2))


def noisy_quadratic(x, generation_seed):
  rng = np.random.default_rng(generation_seed)
  return quadratic(x, generation_seed) + 0.01 * rng.normal()


def flaky(candidate, generation_seed):
  """nan for c % 3 == 0, raises for c % 3 == 1, else c."""
  del generation_seed
  if candidate % 3 == 0:
    return float('nan')
  if candidate % 3 == 1:
    raise ZeroDivisionError('boom')
  return float(candidate)


def constant(candidate, generation_seed):
  del candidate, generation_seed
  return 1.0


def run(s, objective, evaluator, generations=None):
  """Runs until done (or `generations` more tells); returns the stats."""
  stats = []
  while not s.done and (generations is None or len(stats) < generations):
    values = evaluator.map(objective, s.ask(), s.generation_seed)
    stats.append(s.tell(values))
  return stats


def scalars(stats):
  return [st.scalars() for st in stats]


def test_generation_seed_deterministic_and_distinct():
  seeds = [search.generation_seed(7, g) for g in range(20)]
  assert seeds == [search.generation_seed(7, g) for g in range(20)]
  assert len(set(seeds)) == 20
  assert seeds != [search.generation_seed(8, g) for g in range(20)]


def test_cma_maximizes_quadratic():
  s = search.CmaSearch(np.zeros(4), 0.5, seed=0, pop_size=12, generations=60)
  stats = run(s, quadratic, evaluators.SerialEvaluator())
  candidate, value = s.best
  assert value > -1e-4 and np.allclose(candidate, 1.0, atol=1e-2)
  assert stats[-1].best_ever == value
  assert stats[0].species is None


def test_cma_bounds_respected():
  s = search.CmaSearch(np.zeros(3), 0.5, seed=1, pop_size=10, generations=20,
                       bounds=[-0.5, 0.5])
  run(s, quadratic, evaluators.SerialEvaluator())
  assert np.all(np.abs(s.best[0]) <= 0.5 + 1e-12)
  assert np.allclose(s.best[0], 0.5, atol=0.05)


def test_neat_learns_and():
  s = search.NeatSearch(neat_config(pop_size=30), seed=0, generations=40)
  stats = run(s, and_fitness, evaluators.SerialEvaluator())
  genome, value = s.best
  assert value > 3.7, [st.best for st in stats]
  # best is a snapshot: re-evaluating the stored genome gives its value.
  assert and_fitness(genome, 0) == pytest.approx(value)
  assert all(st.species >= 1 for st in stats)
  assert stats[-1].best_enabled_connections >= 2  # AND needs both inputs


def test_neat_bias_off_by_default_stays_zero():
  s = search.NeatSearch(neat_policy.make_neat_config(2, 1, pop_size=10),
                        seed=0, generations=3)
  run(s, and_fitness, evaluators.SerialEvaluator())
  biases = [n.bias for c in s.ask() for n in c.genome.nodes.values()]
  assert biases and all(b == 0.0 for b in biases)


def test_neat_initial_weight_spread_follows_the_config():
  def spread(stdev):
    config = neat_policy.make_neat_config(4, 1, pop_size=60,
                                          weight_init_stdev=stdev)
    s = search.NeatSearch(config, seed=0, generations=1)
    return np.std([c.weight for cand in s.ask()
                   for c in cand.genome.connections.values()])
  assert 0.8 < spread(1.0) < 1.2
  assert 2.4 < spread(3.0) < 3.6


def test_neat_ask_is_the_told_population():
  s = search.NeatSearch(neat_config(), seed=0, generations=3)
  for _ in range(3):
    candidates = s.ask()
    assert s.ask() is candidates
    assert sorted(c.genome.key for c in candidates) == sorted(
        s.population.population)
    values = [float(i) for i in range(len(candidates))]
    s.tell(values)
    for c, v in zip(candidates, values):
      assert c.genome.fitness == v


def test_neat_fixed_topology_never_changes():
  s = search.NeatSearch(neat_config(structural_mutation=False), seed=0,
                        generations=8)
  initial = s.ask()[0].genome
  nodes, connections = set(initial.nodes), set(initial.connections)
  evaluator = evaluators.SerialEvaluator()
  while not s.done:
    candidates = s.ask()
    for c in candidates:
      assert set(c.genome.nodes) == nodes
      assert set(c.genome.connections) == connections
    stats = s.tell(evaluator.map(and_fitness, candidates, s.generation_seed))
    assert stats.best_hidden_nodes == 0


def test_neat_structural_mutation_grows():
  s = search.NeatSearch(neat_config(structural_mutation=True), seed=0,
                        generations=15)
  run(s, and_fitness, evaluators.SerialEvaluator())
  sizes = [len(c.genome.nodes) + len(c.genome.connections) for c in s.ask()]
  assert max(sizes) > 3


def test_saving_state_every_generation_does_not_change_the_run():
  # neat-python pickles its node-key counter by drawing from it; a run that
  # checkpoints every generation must add the same hidden nodes as one
  # that never does (and as one resumed from any of those checkpoints).
  runs = []
  for save in (False, True):
    s = search.NeatSearch(neat_config(structural_mutation=True), seed=0,
                          generations=15)
    while not s.done:
      candidates = s.ask()
      s.tell([and_fitness(c, s.generation_seed) for c in candidates])
      if save:
        s.state_dict()
    runs.append([neat_policy.genome_to_state(c.genome) for c in s.ask()])
  assert max(len(g['nodes']) for g in runs[0]) > 1   # hidden nodes grew
  assert runs[0] == runs[1]


def test_backends_and_worker_counts_identical():
  """Serial, 2 and 1 worker processes (4 and 8 chunks) give the same runs.

  NEAT runs until it has added hidden nodes: neat's genome config draws a
  node key whenever it is pickled or deep-copied, so sending candidates to
  workers, or logging the stats (the serial run logs each generation three
  times), must not change the keys the search's mutations get.
  """
  results = []
  backends = [(evaluators.SerialEvaluator(), 3),
              (evaluators.ProcessEvaluator(workers=2), 0),
              (evaluators.ProcessEvaluator(workers=1), 0)]
  try:
    for evaluator, logs in backends:
      neat_search = search.NeatSearch(neat_config(), seed=5, generations=25)
      neat_run = []
      while not neat_search.done:
        values = evaluator.map(noisy_and_fitness, neat_search.ask(),
                               neat_search.generation_seed)
        neat_run.append(neat_search.tell(values))
        for _ in range(logs):
          neat_run[-1].scalars()
      population = [neat_policy.genome_to_state(c.genome)
                    for c in neat_search.ask()]
      cma_run = run(search.CmaSearch(np.zeros(3), 0.3, seed=5, pop_size=8,
                                     generations=3),
                    noisy_quadratic, evaluator)
      results.append((scalars(neat_run), population, scalars(cma_run)))
  finally:
    for evaluator, _ in backends:
      evaluator.close()
  assert max(len(g['nodes']) for g in results[0][1]) > 1  # hidden nodes
  assert results[0] == results[1] == results[2]
  assert results[0][0][0]['best'] != results[0][0][1]['best']


@pytest.mark.parametrize('algorithm', ['neat', 'cma'])
def test_resume_matches_uninterrupted(tmp_path, algorithm):
  if algorithm == 'neat':
    make = lambda: search.NeatSearch(neat_config(), seed=11, generations=4)
    objective = noisy_and_fitness
  else:
    make = lambda: search.CmaSearch(np.zeros(3), 0.3, seed=11, pop_size=8,
                                    generations=4)
    objective = noisy_quadratic
  full = make()
  full_stats = run(full, objective, evaluators.SerialEvaluator())

  first = make()
  evaluator = evaluators.SerialEvaluator()
  run(first, objective, evaluator, generations=2)
  path = tmp_path / 'ckpt.pkl'
  checkpoint.save(path, checkpoint.make_state(first, evaluator, note='app'))
  # Disturb the global generators between the two halves.
  random.seed(123)
  np.random.seed(123)

  resumed = make()
  resumed_evaluator = evaluators.SerialEvaluator()
  state = checkpoint.restore(checkpoint.load(path), resumed, resumed_evaluator)
  assert state['note'] == 'app' and state['generation'] == 2
  assert resumed.generation == 2
  assert resumed_evaluator.evaluations == evaluator.evaluations
  rest = run(resumed, objective, resumed_evaluator)
  assert len(rest) == 2 and resumed.done
  assert resumed.history == full.history
  assert scalars(rest) == scalars(full_stats[2:])
  assert resumed.best[1] == full.best[1]
  if algorithm == 'neat':
    a, b = resumed.best[0].genome, full.best[0].genome
    assert a.key == b.key
    assert {k: c.weight for k, c in a.connections.items()} == {
        k: c.weight for k, c in b.connections.items()}
    assert [c.genome.key for c in resumed.ask()] == [
        c.genome.key for c in full.ask()]
  else:
    np.testing.assert_array_equal(resumed.best[0], full.best[0])
    np.testing.assert_array_equal(resumed.ask(), full.ask())


def test_resume_with_pending_ask():
  """A state saved between ask() and tell() hands out the same candidates."""
  s = search.NeatSearch(neat_config(), seed=2, generations=3)
  run(s, and_fitness, evaluators.SerialEvaluator(), generations=1)
  asked = [c.genome.key for c in s.ask()]
  other = search.NeatSearch(neat_config(), seed=2, generations=3)
  other.load_state_dict(s.state_dict())
  assert [c.genome.key for c in other.ask()] == asked
  assert other.ask()[0].genome is other.population.population[asked[0]]


def test_load_rejects_other_seed_or_algorithm():
  s = search.CmaSearch(np.zeros(2), 0.3, seed=1, pop_size=4)
  with pytest.raises(ValueError, match='seed'):
    search.CmaSearch(np.zeros(2), 0.3, seed=2, pop_size=4).load_state_dict(
        s.state_dict())
  with pytest.raises(ValueError, match='CmaSearch'):
    search.NeatSearch(neat_config(), seed=1).load_state_dict(s.state_dict())


@pytest.mark.parametrize('algorithm', ['neat', 'cma'])
def test_patience_stops_early(algorithm):
  if algorithm == 'neat':
    s = search.NeatSearch(neat_config(), seed=0, generations=50, patience=3)
  else:
    s = search.CmaSearch(np.zeros(2), 0.3, seed=0, pop_size=6,
                         generations=50, patience=3)
  stats = run(s, constant, evaluators.SerialEvaluator())
  assert s.done_reason == 'patience'
  assert len(stats) == 4  # Gen 0 improves on -inf, then 3 without.
  assert [st.improved for st in stats] == [True, False, False, False]


def test_validated_values_decide_best_ever_and_patience():
  # A generation's own best (here rising every generation, as an easier draw
  # would) must not count: the validation values decide.
  s = search.CmaSearch(np.zeros(2), 0.3, seed=0, pop_size=4, generations=50,
                       patience=2)
  told, offered = [], []
  for generation, validation in enumerate([5.0, 7.0, 6.0, 7.0]):
    offered.append(np.array(s.ask()[1]))
    stats = s.tell(np.arange(4.0) + 10 * generation, (1, validation))
    told.append((stats.improved, stats.best_ever, stats.validation))
  assert told == [(True, 5.0, 5.0), (True, 7.0, 7.0), (False, 7.0, 6.0),
                  (False, 7.0, 7.0)]
  assert s.done_reason == 'patience'
  np.testing.assert_array_equal(s.best[0], offered[1])  # not the argmax
  assert s.best[1] == 7.0


def test_generation_limit():
  s = search.CmaSearch(np.zeros(2), 0.3, seed=0, pop_size=6, generations=5)
  assert len(run(s, quadratic, evaluators.SerialEvaluator())) == 5
  assert s.done_reason == 'generations'


@pytest.mark.parametrize('backend', ['serial', 'process'])
def test_failures_counted_not_fatal(backend, caplog):
  if backend == 'serial':
    evaluator = evaluators.SerialEvaluator(failed_value=-5.0)
  else:
    evaluator = evaluators.ProcessEvaluator(workers=2, failed_value=-5.0)
  with evaluator, caplog.at_level(logging.WARNING):
    values = evaluator.map(flaky, list(range(7)), 0)
    assert values == [-5.0, -5.0, 2.0, -5.0, -5.0, 5.0, -5.0]
    assert evaluator.failures == evaluator.last_failures == 5
    evaluator.map(flaky, [2, 3], 1)
    assert evaluator.last_failures == 1 and evaluator.failures == 6
  tracebacks = [r for r in caplog.records if 'ZeroDivisionError' in r.message]
  assert len(tracebacks) == 1  # Same traceback logged once.
  restored = evaluators.SerialEvaluator()
  restored.load_state_dict(evaluator.state_dict())
  assert restored.failures == 6


def test_search_survives_failing_objective():
  s = search.CmaSearch(np.zeros(2), 0.3, seed=0, pop_size=6, generations=3)
  evaluator = evaluators.SerialEvaluator(failed_value=-1e9)
  stats = run(s, nan_half, evaluator)
  assert len(stats) == 3 and evaluator.failures > 0
  assert all(math.isfinite(st.min) for st in stats)
  with pytest.raises(ValueError, match='non-finite'):
    s2 = search.CmaSearch(np.zeros(2), 0.3, seed=0, pop_size=6)
    s2.ask()
    s2.tell([float('nan')] * 6)


def nan_half(x, generation_seed):
  del generation_seed
  if x[0] > 0:
    return float('nan')
  if x[1] > 0:
    raise RuntimeError('diverged')
  return quadratic(x, 0)


def test_ray_missing_gives_clear_error(monkeypatch):
  monkeypatch.setitem(sys.modules, 'ray', None)  # import ray -> ImportError
  with pytest.raises(ImportError, match=r'pip install bikestunts\[ray\]'):
    evaluators.RayEvaluator()


def test_chunking_is_contiguous_and_complete():
  items = list(range(23))
  for n in (1, 2, 5, 8, 40):
    chunks = evaluators.chunk(items, n)
    assert [i for c in chunks for i in c] == items
    assert len(chunks) == min(n, 23)
    assert max(map(len, chunks)) - min(map(len, chunks)) <= 1


def test_checkpoint_save_is_atomic(tmp_path):
  path = tmp_path / 'sub' / 'ckpt.pkl'
  checkpoint.save(path, {'a': 1})
  checkpoint.save(path, {'a': 2})
  assert checkpoint.load(path) == {'a': 2}
  assert os.listdir(path.parent) == ['ckpt.pkl']

  class Unpicklable:
    def __reduce__(self):
      raise TypeError('no')
  with pytest.raises(TypeError):
    checkpoint.save(path, {'a': Unpicklable()})
  assert checkpoint.load(path) == {'a': 2}
  assert os.listdir(path.parent) == ['ckpt.pkl']


def _compose(group, name, overrides=()):
  """Loads conf/<group>/<name>.yaml without its `name` label (the app pops
  it before instantiating too) and its defaults list (Hydra composition
  consumes it: algo/cma.yaml selects policy=linear there)."""
  cfg = omegaconf.OmegaConf.load(os.path.join(CONF, group, name + '.yaml'))
  cfg.pop('defaults', None)
  cfg = omegaconf.OmegaConf.merge(cfg, omegaconf.OmegaConf.from_dotlist(
      list(overrides)))
  if group == 'algo':
    assert cfg.pop('name', name) == name
  return cfg


def test_configs_instantiate():
  for name in ('neat', 'neat_fixed'):
    cfg = _compose('algo', name)
    assert cfg.pop_size == 90 and cfg.generations == 50
    assert cfg.survival_threshold == 0.2 and cfg.patience == 3
    assert cfg.structural_mutation == (name == 'neat')
  cma_cfg = _compose('algo', 'cma')
  assert cma_cfg.pop_size == 90 and cma_cfg.generations == 50
  s = hydra.utils.instantiate(_compose('algo', 'cma', ['pop_size=6']))(
      x0=np.zeros(2), seed=0)
  assert isinstance(s, search.CmaSearch) and len(s.ask()) == 6
  pytest.importorskip('bikestunts.policies.neat')
  s = hydra.utils.instantiate(_compose('algo', 'neat_fixed', ['pop_size=10']))(
      num_inputs=2, num_outputs=1, seed=0)
  assert isinstance(s, search.NeatSearch) and len(s.ask()) == 10
  assert s.config.genome_config.node_add_prob == 0.0
  assert isinstance(hydra.utils.instantiate(_compose('evaluator', 'serial')),
                    evaluators.SerialEvaluator)
  with hydra.utils.instantiate(_compose('evaluator', 'process')) as e:
    assert e.workers == evaluators.default_workers()
  assert _compose('evaluator', 'ray').address is None


def test_cma_own_stop_criteria_opt_in():
  s = search.CmaSearch(np.zeros(2), 0.3, seed=0, pop_size=6, generations=50,
                       cma_stop=True)
  stats = run(s, constant, evaluators.SerialEvaluator())
  assert s.done_reason.startswith('cma:') and len(stats) < 50


def crash_on_two(candidate, generation_seed):
  """Kills its worker process for candidate 2."""
  del generation_seed
  if candidate == 2:
    os._exit(1)  # pylint: disable=protected-access
  return float(candidate)


def test_process_worker_death_is_a_failure():
  with evaluators.ProcessEvaluator(workers=2, failed_value=-1.0) as e:
    assert e.map(crash_on_two, [0, 1, 2, 3, 4], 0) == [0.0, 1.0, -1.0, 3.0,
                                                        4.0]
    assert e.failures == 1
    assert e.map(crash_on_two, [5, 6], 1) == [5.0, 6.0]  # Pool restarted.


def with_info(candidate, generation_seed):
  if candidate == 1:
    return float('inf'), {'diverged': 1}
  return float(candidate), {'steps': candidate + generation_seed}


@pytest.mark.parametrize('backend', ['serial', 'process'])
def test_objective_may_return_info(backend):
  if backend == 'serial':
    evaluator = evaluators.SerialEvaluator()
  else:
    evaluator = evaluators.ProcessEvaluator(workers=2)
  with evaluator:
    assert evaluator.map(with_info, [0, 1, 2], 10) == [0.0, 0.0, 2.0]
    assert evaluator.last_infos == [{'steps': 10}, {'diverged': 1},
                                    {'steps': 12}]
    assert evaluator.last_failures == 1
    evaluator.map(flaky, [1, 2], 0)
    assert evaluator.last_infos == [None, None]


def test_workers_leave_with_their_killed_parent():
  """kill -9 of the main process: its pool workers exit, rather than wait
  for work forever (they hold the parent's stdout, hence the EOF)."""
  script = ('import time\n'
            'from bikestunts.framework.search import evaluators\n'
            'e = evaluators.ProcessEvaluator(workers=2)\n'
            'print(e.map(max, [-1, 1], 0), flush=True)\n'
            'time.sleep(120)\n')
  proc = subprocess.Popen([sys.executable, '-c', script],
                          stdout=subprocess.PIPE, text=True)
  assert proc.stdout.readline().strip() == '[0.0, 1.0]'
  proc.send_signal(signal.SIGKILL)
  proc.wait()
  readable, _, _ = select.select([proc.stdout], [], [], 10)
  assert readable and proc.stdout.read() == ''  # EOF: no worker holds it


def _linear_policy_file(tmp_path, states, actions, seed=0):
  """A linear policy with random weights and its run.yaml."""
  import yaml  # pylint: disable=import-outside-toplevel
  from bikestunts import policies  # pylint: disable=import-outside-toplevel
  rng = np.random.default_rng(seed)
  policy = policies.LinearPolicy(len(states), len(actions),
                                 rng.normal(size=(len(actions), len(states))),
                                 rng.normal(size=len(actions)))
  policy.save(str(tmp_path / 'best.policy'))
  with open(tmp_path / 'run.yaml', 'w') as f:
    yaml.safe_dump({'task': {'states': states, 'actions': actions}}, f)
  return str(tmp_path / 'best.policy'), policy


def test_a_cma_warm_start_centres_the_search_on_the_policy(tmp_path):
  states, actions = ['roll', 'roll_rate', 'pitch'], ['rear_accel']
  path, policy = _linear_policy_file(tmp_path, states, actions)
  s = search.cma_search(np.zeros(4), 0.01, seed=0, pop_size=200,
                        initial=path, family='linear', state_names=states,
                        action_names=actions)
  np.testing.assert_array_equal(s.es.mean, policy.get_params())
  spread = np.array(s.ask()) - policy.get_params()
  assert np.abs(spread.mean(axis=0)).max() < 0.003
  assert 0.005 < spread.std() < 0.02
  cold = search.cma_search(np.zeros(4), 0.01, seed=0, pop_size=6)
  np.testing.assert_array_equal(cold.es.mean, np.zeros(4))


def test_a_cma_warm_start_from_another_task_or_family_is_refused(tmp_path):
  states, actions = ['roll', 'roll_rate', 'pitch'], ['rear_accel']
  path, _ = _linear_policy_file(tmp_path, states, actions)
  with pytest.raises(config_lib.ConfigError) as e:
    search.cma_search(np.zeros(4), 0.1, seed=0, initial=path,
                      family='linear', state_names=['roll', 'pitch', 'yaw'],
                      action_names=actions)
  assert str(e.value) == (
      f"algo.initial={path}: trained on states ['roll', 'roll_rate', "
      "'pitch'] and actions ['rear_accel']; this task has ['roll', 'pitch', "
      "'yaw'] and ['rear_accel'] (a linear policy can start from one whose "
      "states and actions are all among the task's)")
  with pytest.raises(config_lib.ConfigError,
                     match=r'a linear policy with 4 parameters; this run '
                     r'searches a spline policy with 8'):
    search.cma_search(np.zeros(8), 0.1, seed=0, initial=path,
                      family='spline', state_names=states,
                      action_names=actions)


def test_a_linear_first_step_is_embedded_in_a_larger_task(tmp_path):
  """A linear policy on 2 of the task's 4 states and 1 of its 2 actions
  starts the search as the same controller: the first action's weights on
  the shared states as trained, zero on the new states, the new action's
  row zero; so it acts the same on any observation."""
  from bikestunts import policies  # pylint: disable=import-outside-toplevel
  path, old = _linear_policy_file(tmp_path, ['pitch', 'roll'], ['rear_accel'])
  states = ['roll', 'yaw', 'pitch', 'roll_rate']
  actions = ['steer_rate', 'rear_accel']
  s = search.cma_search(np.zeros(10), 0.1, seed=0, initial=path,
                        family='linear', state_names=states,
                        action_names=actions)
  new = policies.LinearPolicy.from_params(s.es.mean, 4, 2)
  np.testing.assert_array_equal(new.weight, [
      [0, 0, 0, 0],
      [old.weight[0, 1], 0, old.weight[0, 0], 0]])
  np.testing.assert_array_equal(new.bias, [0, old.bias[0]])
  obs = np.random.default_rng(1).normal(size=4)
  np.testing.assert_allclose(new.act(0.0, obs)[1],
                             old.act(0.0, obs[[2, 0]])[0], rtol=1e-12)
  with pytest.raises(config_lib.ConfigError, match=r'trained on states '
                     r"\['pitch', 'roll'\]"):  # a state the task lacks
    search.cma_search(np.zeros(6), 0.1, seed=0, initial=path,
                      family='linear', state_names=['yaw', 'pitch'],
                      action_names=actions)


def test_train_config_warm_starts_cma_from_a_zoo_policy():
  """`algo.initial` through the composed train config: make_search hands
  the task's family, states and actions to the check (no simulation)."""
  from hydra import compose, initialize_config_module  # pylint: disable=import-outside-toplevel
  from bikestunts import policies  # pylint: disable=import-outside-toplevel
  from bikestunts.framework.search import objective  # pylint: disable=import-outside-toplevel
  from bikestunts.policies import zoo  # pylint: disable=import-outside-toplevel
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', ['task=wheelie', 'algo=cma',
                            'algo.initial=zoo:wheelie'])
    other = compose('train', ['task=balance_steer', 'algo=cma',
                              'algo.initial=zoo:wheelie'])
  s, _ = objective.make_search(cfg, 8, 2)
  np.testing.assert_array_equal(
      s.es.mean, policies.load(zoo.path('wheelie')).get_params())
  with pytest.raises(config_lib.ConfigError,
                     match=r"algo.initial=zoo:wheelie: trained on states "
                     r"\['roll', .*; this task has \['handlebar'"):
    objective.make_search(other, 4, 1)
