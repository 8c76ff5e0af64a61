"""Tests for bikestunts.policies: shapes, ranges, exact values, save/load."""

import math
import pickle

import numpy as np
import pytest
import yaml

from bikestunts import policies as P
from bikestunts.policies import neat as pneat

NUM_OBS, NUM_ACTIONS = 5, 3


def _neat_genome(config, conns, biases):
  """A hand-built genome: conns [(in, out, w)], biases {output: b}."""
  state = {'key': 0, 'fitness': None,
           'nodes': [(k, biases.get(k, 0.0), 1.0, pneat.ACTIVATION, 'sum', 1.0)
                     for k in config.genome_config.output_keys],
           'connections': [(i, o, w, True, n) for n, (i, o, w) in
                           enumerate(conns)]}
  return pneat.genome_from_state(state, config)


def _random_neat(seed=0):
  config = P.make_neat_config(NUM_OBS, NUM_ACTIONS)
  rng = np.random.default_rng(seed)
  conns = [(-i - 1, o, float(rng.normal(0, 2)))
           for i in range(NUM_OBS) for o in range(NUM_ACTIONS)]
  biases = {o: float(rng.normal()) for o in range(NUM_ACTIONS)}
  return P.NeatPolicy(_neat_genome(config, conns, biases), config)


def _random_fixed(policy, seed=0):
  rng = np.random.default_rng(seed)
  return policy.with_params(rng.normal(0, 2, policy.num_params))


def _make(family):
  if family == 'linear':
    return _random_fixed(P.LinearPolicy(NUM_OBS, NUM_ACTIONS))
  if family == 'mlp':
    return _random_fixed(P.MLPPolicy(NUM_OBS, NUM_ACTIONS, (4, 3)))
  if family == 'spline':
    return _random_fixed(P.SplinePolicy(NUM_ACTIONS, 4, 1.0, num_obs=NUM_OBS))
  if family == 'neat':
    return _random_neat()
  if family == 'composite':
    return P.CompositePolicy(_make('spline'), _make('neat'),
                             {'index': 0, 'op': '>', 'threshold': 0.5})
  raise KeyError(family)


FAMILY_NAMES = ['linear', 'mlp', 'spline', 'neat', 'composite']


def test_registry_has_all_families():
  assert set(P.FAMILIES) == set(FAMILY_NAMES)


@pytest.mark.parametrize('family', FAMILY_NAMES)
def test_shape_and_range(family):
  policy = _make(family)
  rng = np.random.default_rng(1)
  for t in np.linspace(-0.5, 2.0, 11):
    obs = rng.normal(0, 5, NUM_OBS)
    a = policy.act(float(t), obs)
    assert a.shape == (NUM_ACTIONS,)
    assert np.all(a >= -1.0) and np.all(a <= 1.0)


@pytest.mark.parametrize('family', FAMILY_NAMES)
def test_save_load_identical(family, tmp_path):
  policy = _make(family)
  path = tmp_path / f'{family}.pkl'
  policy.save(path)
  loaded = P.load(path)
  assert type(loaded) is type(policy)
  rng = np.random.default_rng(2)
  for t in np.linspace(0.0, 1.5, 7):
    obs = rng.normal(0, 1, NUM_OBS)
    np.testing.assert_array_equal(loaded.act(t, obs), policy.act(t, obs))


@pytest.mark.parametrize('family', ['linear', 'mlp', 'spline'])
def test_params_round_trip(family):
  policy = _make(family)
  theta = np.random.default_rng(3).normal(size=policy.num_params)
  policy.set_params(theta)
  np.testing.assert_array_equal(policy.get_params(), theta)
  with pytest.raises(ValueError):
    policy.set_params(theta[:-1])


def test_linear_hand_computed():
  w = np.array([[0.5, -1.0], [2.0, 0.0]])
  b = np.array([0.1, -0.2])
  policy = P.LinearPolicy.from_params(np.concatenate([w.ravel(), b]), 2, 2)
  obs = np.array([0.3, 0.7])
  expected = [math.tanh(0.5 * 0.3 - 0.7 + 0.1), math.tanh(0.6 - 0.2)]
  np.testing.assert_allclose(policy.act(0.0, obs), expected, rtol=1e-15)


def test_mlp_hand_computed():
  # 2 obs -> 1 hidden -> 1 action; order: W1 (1x2), b1, W2 (1x1), b2.
  theta = np.array([0.5, -0.25, 0.1, 2.0, -0.3])
  policy = P.MLPPolicy.from_params(theta, 2, 1, hidden=(1,))
  assert policy.num_params == 5
  x = np.array([1.0, 2.0])
  h = math.tanh(0.5 * 1.0 - 0.25 * 2.0 + 0.1)
  np.testing.assert_allclose(policy.act(0.0, x), [math.tanh(2.0 * h - 0.3)],
                             rtol=1e-14)


def test_spline_through_control_points_with_zero_slope():
  policy = P.SplinePolicy(2, 3, horizon=1.0)
  policy.set_knots([[0.1, 0.4, 0.8], [0.2, 0.3, 0.9]],
                   [[0.5, -1.0, 0.9], [-0.2, 1.0, 0.0]])
  h = 1e-6
  for a in range(2):
    for tk, vk in zip(policy.times[a], policy.values[a]):
      assert policy.act(tk, None)[a] == pytest.approx(vk, abs=1e-12)
      for side in (-h, h):  # one-sided slopes vanish (O(h) difference quot.)
        slope = (policy.act(tk + side, None)[a] - vk) / side
        assert abs(slope) < 1e-3
  # Random parameters hit their knots too.
  policy = _make('spline')
  for a in range(NUM_ACTIONS):
    for tk, vk in zip(policy.times[a], policy.values[a]):
      if np.sum(policy.times[a] == tk) == 1:
        assert policy.act(tk, None)[a] == pytest.approx(vk, abs=1e-12)


def test_spline_holds_end_values_and_is_monotone_between_knots():
  policy = P.SplinePolicy(1, 3, horizon=2.0)
  policy.set_knots([[0.5, 1.0, 1.5]], [[-0.5, 0.8, 0.2]])
  np.testing.assert_allclose(policy.times, [[0.5, 1.0, 1.5]])
  assert policy.act(0.0, None)[0] == pytest.approx(-0.5)
  assert policy.act(-3.0, None)[0] == pytest.approx(-0.5)
  assert policy.act(1.9, None)[0] == pytest.approx(0.2)
  ts = np.linspace(0.5, 1.0, 50)
  vs = [policy.act(t, None)[0] for t in ts]
  assert np.all(np.diff(vs) >= 0)  # zero tangents: no overshoot
  assert policy.act(0.75, None)[0] == pytest.approx(0.15)  # midpoint mean


@pytest.mark.parametrize('seed', range(5))
def test_spline_times_ordered_in_horizon_for_any_params(seed):
  policy = P.SplinePolicy(2, 5, horizon=1.5)
  theta = np.random.default_rng(seed).normal(0, 10, policy.num_params)
  policy.set_params(theta)
  assert np.all(np.diff(policy.times, axis=1) >= 0)
  assert np.all(policy.times >= 0) and np.all(policy.times < 1.5)
  assert np.all(np.abs(policy.values) <= 1.0)


def test_neat_single_connection_exact():
  config = P.make_neat_config(1, 1)
  w, b = 1.7, -0.4
  policy = P.NeatPolicy(_neat_genome(config, [(-1, 0, w)], {0: b}), config)
  for x in (-2.0, 0.0, 0.3, 5.0):
    expected = 2.0 / (1.0 + math.exp(-(w * x + b))) - 1.0
    assert policy.act(0.0, np.array([x]))[0] == pytest.approx(expected,
                                                              abs=1e-15)


def test_neat_config_paper_settings():
  config = P.make_neat_config(4, 2)
  gc = config.genome_config
  assert config.pop_size == 90
  assert config.reproduction_config.survival_threshold == 0.2
  assert gc.initial_connection == 'full_direct' and gc.num_hidden == 0
  assert gc.node_add_prob > 0 and gc.conn_add_prob > 0
  assert gc.activation_options == [pneat.ACTIVATION]
  fixed = P.make_neat_config(4, 2, structural_mutation=False).genome_config
  for name in ('node_add_prob', 'node_delete_prob', 'conn_add_prob',
               'conn_delete_prob'):
    assert getattr(fixed, name) == 0.0


def test_neat_evolves_one_generation():
  # Smoke test that neat-python runs with the custom activation.
  import neat
  config = P.make_neat_config(2, 1, pop_size=10)
  pop = neat.Population(config)

  def evaluate(genomes, cfg):
    for _, g in genomes:
      g.fitness = float(P.NeatPolicy(g, cfg).act(0.0, np.ones(2))[0])
  best = pop.run(evaluate, 2)
  policy = P.NeatPolicy(best, config)
  # The stored fitness is what the policy computes; the summary counts the
  # genome's non-output nodes and enabled connections.
  assert best.fitness == policy.act(0.0, np.ones(2))[0]
  assert policy.network_summary() == {
      'hidden_nodes': len(best.nodes) - 1,
      'enabled_connections': sum(c.enabled
                                 for c in best.connections.values())}
  assert policy.network_summary()['enabled_connections'] >= 1


def test_neat_draw_writes_png(tmp_path):
  config = P.make_neat_config(2, 2)
  genome = _neat_genome(config, [(-1, 0, 1.0), (-2, 1, -2.0), (-1, 1, 0.5)],
                        {})
  # Split (-1, 0) with a hidden node 5 as add-node would.
  genome.connections[(-1, 0)].enabled = False
  node = config.genome_config.node_gene_type(5)
  node.bias, node.response, node.time_constant = 0.0, 1.0, 1.0
  node.activation, node.aggregation = pneat.ACTIVATION, 'sum'
  genome.nodes[5] = node
  for n, (i, o, wt) in enumerate([(-1, 5, 1.0), (5, 0, -1.5)]):
    c = config.genome_config.connection_gene_type((i, o), innovation=10 + n)
    c.weight, c.enabled = wt, True
    genome.connections[(i, o)] = c
  policy = P.NeatPolicy(genome, config)
  assert policy.network_summary() == {'hidden_nodes': 1,
                                      'enabled_connections': 4}
  path = tmp_path / 'net.png'
  policy.draw_network(path, input_names=['roll', 'roll rate'],
                      output_names=['steer', 'lean'])
  assert path.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


class _Const(P.Policy):
  """Constant policy (test helper, not registered)."""

  def __init__(self, value, num_obs):
    self.value, self.num_obs, self.num_actions = value, num_obs, 1
    self.resets = 0
    self.last_obs = None

  def act(self, t, obs):
    self.last_obs = np.array(obs)
    return np.array([self.value])

  def reset(self):
    self.resets += 1

  def get_state(self):
    return {}

  @classmethod
  def from_state(cls, state):
    raise NotImplementedError


def test_composite_switches_on_time_and_resets():
  first, second = _Const(-1.0, 3), _Const(1.0, 3)
  policy = P.CompositePolicy(first, second, {'time': 0.5})
  assert [policy.act(t, np.zeros(3))[0] for t in (0.0, 0.49, 0.5, 0.2)] == [
      -1.0, -1.0, 1.0, 1.0]  # stays switched even when t goes back
  policy.reset()
  assert policy.act(0.0, np.zeros(3))[0] == -1.0
  assert first.resets == second.resets == 1


@pytest.mark.parametrize('op,values,expected', [
    ('>', [0.0, 0.2, 0.6, 0.1], [-1, -1, 1, 1]),
    ('<', [0.0, -0.2, -0.6, 0.1], [-1, -1, 1, 1]),
])
def test_composite_switches_on_state(op, values, expected):
  threshold = 0.5 if op == '>' else -0.5
  first, second = _Const(-1.0, 2), _Const(1.0, 1)
  policy = P.CompositePolicy(first, second, {'index': 2, 'op': op,
                                             'threshold': threshold},
                             first_obs=[0, 1], second_obs=[2])
  assert policy.num_obs == 3
  out = []
  for v in values:
    out.append(policy.act(0.0, np.array([10.0, 20.0, v]))[0])
  assert out == expected
  np.testing.assert_array_equal(first.last_obs, [10.0, 20.0])
  np.testing.assert_array_equal(second.last_obs, [values[-1]])
  policy.reset()
  assert not policy.switched


def test_composite_rejects_bad_switch():
  with pytest.raises(ValueError):
    P.CompositePolicy(_Const(0, 1), _Const(0, 1),
                      {'index': 0, 'op': '>=', 'threshold': 0})


def test_load_bad_files_raise_clear_errors(tmp_path):
  garbage = tmp_path / 'garbage.pkl'
  garbage.write_bytes(b'not a pickle at all')
  with pytest.raises(ValueError, match='not a bikestunts-policy file'):
    P.load(garbage)
  wrong = tmp_path / 'wrong.pkl'
  wrong.write_bytes(pickle.dumps({'format': 'other'}))
  with pytest.raises(ValueError, match='not a bikestunts-policy record'):
    P.load(wrong)
  unknown = tmp_path / 'unknown.pkl'
  unknown.write_bytes(pickle.dumps({'format': 'bikestunts-policy',
                                    'version': 1, 'family': 'nope',
                                    'state': {}}))
  with pytest.raises(ValueError, match="unknown policy family 'nope'"):
    P.load(unknown)
  evil = tmp_path / 'evil.pkl'
  evil.write_bytes(pickle.dumps(_Const))  # a class reference, not data
  with pytest.raises(ValueError, match='only builtins and numpy'):
    P.load(evil)


@pytest.mark.parametrize('name', FAMILY_NAMES)
def test_conf_yaml_builds_a_factory(name):
  from importlib import resources
  text = (resources.files('bikestunts.conf') / 'policy' /
          f'{name}.yaml').read_text()
  cfg = yaml.safe_load(text)
  assert cfg['family'] == name
  factory = P.make_policy_factory(cfg, NUM_OBS, NUM_ACTIONS)
  if name == 'neat':
    assert factory.neat_config.pop_size == 90
    return
  policy = factory.build(factory.initial_theta)
  assert factory.initial_theta.shape == (factory.num_params,)
  assert policy.act(0.3, np.zeros(NUM_OBS)).shape == (NUM_ACTIONS,)
