"""Two-step ("training wheels") learning: the first step's network stays
frozen in every genome of the second step's NEAT search, which adds to it."""

import os
import random
import subprocess
import sys

import numpy as np
import pytest
import yaml

from bikestunts.framework import config as config_lib
from bikestunts.framework.search import algorithms
from bikestunts.framework.search import frozen_part
from bikestunts.policies import neat as neat_policy

FIRST_STATES = ['pitch', 'pitch_rate', 'pitch_error', 'rear_wheel_speed']
FIRST_ACTIONS = ['rear_accel']
# The second step reads more states, in another order, and adds an action.
STATES = ['roll', 'pitch', 'roll_rate', 'pitch_rate', 'pitch_error',
          'rear_wheel_speed', 'torso_coronal']
ACTIONS = ['torso_coronal_rate', 'rear_accel']


def first_step_policy(tmp_path, hidden=3):
  """A first-step NEAT policy with hidden nodes, and its run.yaml."""
  config = neat_policy.make_neat_config(len(FIRST_STATES), 1, pop_size=4,
                                        bias=True)
  search = algorithms.NeatSearch(config, seed=3)
  genome = search.ask()[0].genome
  random.seed(0)
  gc = search.config.genome_config
  while sum(1 for k in genome.nodes if k != 0) < hidden:
    genome.mutate_add_node(gc)
  for i, c in enumerate(genome.connections.values()):
    c.weight = 0.3 * (i + 1) * (-1) ** i
  for i, n in enumerate(genome.nodes.values()):
    n.bias = 0.1 * (i + 1)
  policy = neat_policy.NeatPolicy(genome, search.config)
  path = tmp_path / 'best.policy'
  policy.save(str(path))
  with open(tmp_path / 'run.yaml', 'w') as f:
    yaml.safe_dump({'task': {'states': FIRST_STATES,
                             'actions': FIRST_ACTIONS}}, f)
  return str(path), policy


def test_frozen_part_maps_nodes_by_state_and_action_name(tmp_path):
  path, first = first_step_policy(tmp_path)
  part = frozen_part.FrozenPart.from_policy(path, STATES, ACTIONS)
  # Inputs by name: pitch is the first step's input -1, here input -2.
  keys = {k for conn in part.connections for k in conn}
  assert {-1 - STATES.index(n) for n in FIRST_STATES} <= keys
  assert -1 - STATES.index('roll') not in keys
  # The first step's output 0 (rear_accel) is output 1 here; its hidden
  # nodes follow the second step's two outputs.
  hidden = sorted(k for k in first.genome.nodes if k != 0)
  assert sorted(part.nodes) == [1] + [2 + i for i in range(len(hidden))]
  assert part.nodes[1]['bias'] == first.genome.nodes[0].bias != 0
  assert part.next_node_key == 2 + len(hidden)
  assert len(part.connections) == len(first.genome.connections)


@pytest.mark.parametrize('states, actions, message', [
    (['roll', 'pitch'], ACTIONS,
     "the first step has states ['pitch_rate', 'pitch_error', "
     "'rear_wheel_speed'] that this task lacks"),
    (STATES, ['torso_coronal_rate'],
     "the first step has actions ['rear_accel'] that this task lacks"),
])
def test_a_second_step_that_drops_a_state_or_action_is_refused(
    tmp_path, states, actions, message):
  path, _ = first_step_policy(tmp_path)
  with pytest.raises(config_lib.ConfigError, match='algo.freeze=') as e:
    frozen_part.FrozenPart.from_policy(path, states, actions)
  assert message in str(e.value)


def second_step_search(path, **kw):
  return algorithms.neat_search(
      len(STATES), len(ACTIONS), seed=5, pop_size=30, freeze=path,
      state_names=STATES, action_names=ACTIONS,
      genome_params=dict(node_add_prob=0.5, conn_add_prob=0.5,
                         node_delete_prob=0.3, conn_delete_prob=0.3,
                         bias=True), **kw)


def obs_pairs(rng, n=20):
  """Second-step observations and the first step's view of them."""
  for _ in range(n):
    obs = rng.uniform(-1, 1, len(STATES))
    yield obs, obs[[STATES.index(s) for s in FIRST_STATES]]


def test_first_generation_acts_as_the_first_step_on_its_action(tmp_path):
  path, first = first_step_policy(tmp_path)
  search = second_step_search(path)
  rng = np.random.default_rng(0)
  for candidate in search.ask():
    policy = neat_policy.NeatPolicy(candidate.genome, candidate.config)
    for obs, first_obs in obs_pairs(rng, 5):
      assert policy.act(0, obs)[1] == pytest.approx(
          first.act(0, first_obs)[0], abs=1e-12)


def test_the_frozen_part_never_changes_while_the_network_grows(tmp_path):
  path, _ = first_step_policy(tmp_path)
  search = second_step_search(path)
  part = search.frozen
  rng = np.random.default_rng(1)
  grown = 0
  for _ in range(6):
    candidates = search.ask()
    for c in candidates:
      assert part.holds(c.genome)
      neat_policy.NeatPolicy(c.genome, c.config)   # a valid feed-forward net
      grown = max(grown, len(c.genome.nodes) - len(part.nodes) - 1)
      innovations = {k: g.innovation for k, g in c.genome.connections.items()
                     if k in part.connections}
      assert innovations == part.innovations
    search.tell(rng.uniform(0, 1, len(candidates)))
  assert grown >= 1   # the search added hidden nodes of its own


def test_new_nodes_go_above_the_second_steps_outputs(tmp_path):
  """A first step without hidden nodes has only output 0, but the second
  step has outputs 0 and 1: its new hidden nodes must not take key 1 (they
  did, and neat's add-node mutation failed its assertion, whenever nothing
  pickled the config in between: `evaluator=serial`)."""
  path, _ = first_step_policy(tmp_path, hidden=0)
  search = algorithms.neat_search(  # rear_accel first, as in the unicycle
      len(STATES), 2, seed=5, pop_size=30, freeze=path, state_names=STATES,
      action_names=['rear_accel', 'torso_coronal_rate'],
      genome_params=dict(node_add_prob=0.5, conn_add_prob=0.5, bias=True))
  assert set(search.frozen.nodes) == {0}
  rng = np.random.default_rng(2)
  outputs = set(search.config.genome_config.output_keys)
  hidden = set()
  for _ in range(4):
    candidates = search.ask()
    for c in candidates:
      hidden |= set(c.genome.nodes) - outputs
    search.tell(rng.uniform(0, 1, len(candidates)))
  assert outputs == {0, 1} and hidden and min(hidden) > max(outputs)


def test_resume_keeps_the_frozen_part(tmp_path):
  path, _ = first_step_policy(tmp_path)
  a = second_step_search(path)
  rng = np.random.default_rng(2)
  a.tell(rng.uniform(0, 1, 30))
  state = a.state_dict()
  b = second_step_search(path)
  b.load_state_dict(state)
  values = rng.uniform(0, 1, 30)
  a.tell(values)
  b.tell(values)
  ga = [neat_policy.genome_to_state(c.genome) for c in a.ask()]
  gb = [neat_policy.genome_to_state(c.genome) for c in b.ask()]
  assert ga == gb
  assert all(b.frozen.holds(c.genome) for c in b.ask())


def _train(tmp_path, name, *args):
  out = tmp_path / name
  cmd = [sys.executable, '-m', 'bikestunts.framework.apps.train',
         f'hydra.run.dir={out}', 'evaluator=serial', 'algo.pop_size=4',
         'algo.generations=1', 'task.horizon=30', 'task.episodes=1',
         'validation.episodes=1', *args]
  proc = subprocess.run(cmd, capture_output=True, text=True,
                        env=dict(os.environ, HYDRA_FULL_ERROR='0'))
  return proc, out


@pytest.mark.slow
def test_two_step_wheelie_trains_from_the_command_line(tmp_path):
  proc, first = _train(tmp_path, 'step1', 'task=wheelie_step1')
  assert proc.returncode == 0, proc.stderr
  first_yaml = yaml.safe_load(open(first / 'run.yaml'))
  assert first_yaml['bike']['rear_wheel']['tire_width'] == 0.2
  proc, second = _train(tmp_path, 'step2', 'task=wheelie',
                        f'algo.freeze={first}/best.policy')
  assert proc.returncode == 0, proc.stderr
  part = frozen_part.FrozenPart.from_policy(
      str(first / 'best.policy'),
      yaml.safe_load(open(second / 'run.yaml'))['task']['states'],
      yaml.safe_load(open(second / 'run.yaml'))['task']['actions'])
  from bikestunts import policies
  assert part.holds(policies.load(str(second / 'best.policy')).genome)
  # A first step trained for other states is refused before any simulation.
  proc, _ = _train(tmp_path, 'bad', 'task=balance_steer',
                   f'algo.freeze={first}/best.policy')
  assert proc.returncode == 2
  assert 'algo.freeze=' in proc.stderr and 'that this task lacks' in (
      proc.stderr), proc.stderr


def test_a_warm_start_begins_at_the_policy_and_leaves_it_free(tmp_path):
  """algo.initial: the first genome is the policy's network exactly (the
  same actions), the others are mutated copies, and the search then
  changes the genes (nothing is frozen)."""
  path, first = first_step_policy(tmp_path)
  search = algorithms.neat_search(
      len(STATES), len(ACTIONS), seed=5, pop_size=20, initial=path,
      state_names=STATES, action_names=ACTIONS,
      genome_params=dict(bias=True, weight_mutate_rate=0.8))
  part = frozen_part.FrozenPart.from_policy(path, STATES, ACTIONS)
  candidates = search.ask()
  assert part.holds(candidates[0].genome)
  assert not all(part.holds(c.genome) for c in candidates[1:])
  policy = neat_policy.NeatPolicy(candidates[0].genome, search.config)
  for obs, first_obs in obs_pairs(np.random.default_rng(0)):
    assert policy.act(0.0, obs)[1] == pytest.approx(
        first.act(0.0, first_obs)[0], abs=1e-12)
  for _ in range(3):
    candidates = search.ask()
    search.tell([float(i) for i in range(len(candidates))])
  assert not any(part.holds(c.genome) for c in search.ask())


def test_a_warm_start_of_a_second_step_keeps_its_weights(tmp_path):
  """algo.initial with algo.freeze: the initial network (a second step's,
  holding the frozen part) starts as it was, its own connections into the
  frozen outputs included, and the frozen part stays frozen."""
  path, _ = first_step_policy(tmp_path)
  search = second_step_search(path)
  for _ in range(2):
    candidates = search.ask()
    search.tell([float(i) for i in range(len(candidates))])
  genome = search.best[0].genome
  # The second step's own connection from roll into rear_accel (output 1).
  genome.connections.pop((-1, 1), None)
  genome.add_connection(search.config.genome_config, -1, 1, 0.7, True)
  second = neat_policy.NeatPolicy(genome, search.config)
  folder = tmp_path / 'second'
  folder.mkdir()
  second.save(str(folder / 'best.policy'))
  with open(folder / 'run.yaml', 'w') as f:
    yaml.safe_dump({'task': {'states': STATES, 'actions': ACTIONS}}, f)
  warm = second_step_search(path, initial=str(folder / 'best.policy'))
  genome = warm.ask()[0].genome
  assert warm.frozen.holds(genome)
  policy = neat_policy.NeatPolicy(genome, warm.config)
  for obs, _ in obs_pairs(np.random.default_rng(1)):
    assert policy.act(0.0, obs) == pytest.approx(second.act(0.0, obs),
                                                 abs=1e-12)


def test_a_warm_start_from_a_policy_the_task_cannot_feed_is_refused(tmp_path):
  path, _ = first_step_policy(tmp_path)
  with pytest.raises(config_lib.ConfigError) as e:
    algorithms.neat_search(len(STATES) - 1, len(ACTIONS), seed=0,
                           initial=path, state_names=STATES[:-2] + ['yaw'],
                           action_names=ACTIONS)
  assert str(e.value).startswith(
      f"algo.initial={path}: the policy has states ['rear_wheel_speed'] "
      'that this task lacks')
  assert 'second step' not in str(e.value)


def test_a_warm_start_must_hold_the_frozen_part(tmp_path):
  """algo.initial with algo.freeze: a network without the frozen genes
  (hidden nodes of its own where the frozen ones go) is refused."""
  path, _ = first_step_policy(tmp_path)
  other_dir = tmp_path / 'other'
  other_dir.mkdir()
  other, _ = first_step_policy(other_dir, hidden=2)
  with pytest.raises(config_lib.ConfigError,
                     match=r'algo.initial=.* does not hold algo.freeze='):
    second_step_search(path, initial=other)
