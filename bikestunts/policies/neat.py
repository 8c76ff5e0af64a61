"""NEAT feedback policy: a neat-python feed-forward network with σ units.

The paper's units are σ(x) = 1/(1+e^-x) (§5.2.1). neat-python's built-in
'sigmoid' is σ(5x) with clamping, so configs from `make_neat_config` use a
custom activation 'paper_sigmoid' (registered on every config this module
builds or loads). A node computes σ(bias + response * Σ w_ij v_j) with the
response fixed to 1. The paper's unit has no bias: by default the bias is
held at 0 (`bias=False`); `bias=True` lets it evolve like a weight. Outputs
o in (0, 1) map to actions 2o - 1.
"""

import math
import os
import tempfile

import neat as neatlib
import numpy as np

from bikestunts.policies import base

ACTIVATION = 'paper_sigmoid'


def paper_sigmoid(x):
  """σ(x) = 1 / (1 + e^-x), overflow-free."""
  if x >= 0.0:
    return 1.0 / (1.0 + math.exp(-x))
  e = math.exp(x)
  return e / (1.0 + e)


_CONFIG_TEMPLATE = """\
[NEAT]
fitness_criterion     = max
fitness_threshold     = 1e30
no_fitness_termination = True
pop_size              = {pop_size}
reset_on_extinction   = True

[DefaultGenome]
num_inputs            = {num_inputs}
num_outputs           = {num_outputs}
num_hidden            = 0
feed_forward          = True
initial_connection    = full_direct
compatibility_disjoint_coefficient = 1.0
compatibility_weight_coefficient   = 0.5
conn_add_prob         = {conn_add_prob}
conn_delete_prob      = {conn_delete_prob}
node_add_prob         = {node_add_prob}
node_delete_prob      = {node_delete_prob}
single_structural_mutation = False
structural_mutation_surer  = default
activation_default    = {activation}
activation_options    = {activation}
activation_mutate_rate = 0.0
aggregation_default   = sum
aggregation_options   = sum
aggregation_mutate_rate = 0.0
bias_init_type        = gaussian
bias_init_mean        = 0.0
bias_init_stdev       = {bias_init_stdev}
bias_max_value        = {weight_max}
bias_min_value        = -{weight_max}
bias_mutate_power     = {weight_mutate_power}
bias_mutate_rate      = {bias_mutate_rate}
bias_replace_rate     = {bias_replace_rate}
response_init_type    = gaussian
response_init_mean    = 1.0
response_init_stdev   = 0.0
response_max_value    = 1.0
response_min_value    = 1.0
response_mutate_power = 0.0
response_mutate_rate  = 0.0
response_replace_rate = 0.0
weight_init_type      = gaussian
weight_init_mean      = 0.0
weight_init_stdev     = {weight_init_stdev}
weight_max_value      = {weight_max}
weight_min_value      = -{weight_max}
weight_mutate_power   = {weight_mutate_power}
weight_mutate_rate    = {weight_mutate_rate}
weight_replace_rate   = {weight_replace_rate}
enabled_default       = True
enabled_mutate_rate   = {enabled_mutate_rate}

[DefaultSpeciesSet]
compatibility_threshold = {compatibility_threshold}

[DefaultStagnation]
species_fitness_func  = max
max_stagnation        = {max_stagnation}
species_elitism       = {species_elitism}

[DefaultReproduction]
elitism               = {elitism}
survival_threshold    = {survival_threshold}
min_species_size      = 2
"""


def config_from_text(text):
  """Builds a neat.Config from config-file text (with 'paper_sigmoid')."""
  fd, path = tempfile.mkstemp(suffix='.ini', prefix='bikestunts-neat-')
  try:
    with os.fdopen(fd, 'w') as f:
      f.write(text)
    config = neatlib.Config(neatlib.DefaultGenome, neatlib.DefaultReproduction,
                            neatlib.DefaultSpeciesSet,
                            neatlib.DefaultStagnation, path)
  finally:
    os.remove(path)
  config.genome_config.add_activation(ACTIVATION, paper_sigmoid)
  return config


def config_to_text(config):
  """The config-file text of a neat.Config (round-trips config_from_text)."""
  fd, path = tempfile.mkstemp(suffix='.ini', prefix='bikestunts-neat-')
  os.close(fd)
  try:
    config.save(path)
    with open(path) as f:
      return f.read()
  finally:
    os.remove(path)


def make_neat_config(num_inputs, num_outputs, *, pop_size=90,
                     survival_threshold=0.2, structural_mutation=True,
                     node_add_prob=0.03, conn_add_prob=0.05,
                     node_delete_prob=0.0, conn_delete_prob=0.0,
                     weight_init_stdev=1.0,
                     weight_mutate_rate=0.8, weight_mutate_power=0.5,
                     weight_replace_rate=0.1, weight_max=30.0,
                     enabled_mutate_rate=0.01, compatibility_threshold=3.0,
                     max_stagnation=15, species_elitism=1, elitism=1,
                     bias=False):
  """A neat.Config with the paper's settings (§5.2.3).

  90 candidates per generation, top 20% of each species survive, crossover,
  weight mutation, add-node and add-connection mutations (rates from Stanley
  and Miikkulainen 2002: 0.03 / 0.05; the paper names no deletions, so their
  rates default to 0); initial genomes connect every input directly to every
  output (Figure 5 Left), no hidden nodes.

  Args:
    num_inputs: observation size.
    num_outputs: action size.
    pop_size: candidates per generation.
    survival_threshold: fraction of each species allowed to reproduce.
    structural_mutation: False zeroes all add/delete node/connection
      probabilities and the enabled-bit mutation (the paper's
      "neuroevolution without augmenting topology" baseline).
    node_add_prob, conn_add_prob, node_delete_prob, conn_delete_prob:
      structural mutation probabilities per child.
    weight_init_stdev: stdev of the Gaussian initial (and replacement)
      weights (and biases, if they evolve).
    weight_mutate_rate, weight_mutate_power, weight_replace_rate, weight_max:
      weight (and bias) mutation: perturbation probability, Gaussian stdev,
      resampling probability, clamp |w| <= weight_max.
    enabled_mutate_rate: probability of re-rolling a connection's enabled bit.
    compatibility_threshold: speciation distance threshold.
    max_stagnation: generations without improvement before a species dies.
    species_elitism: species protected from stagnation removal.
    elitism: best genomes per species copied unchanged.
    bias: whether node biases evolve (with the weight mutation settings);
      False holds them at 0, as in the paper's σ(Σ w_ij v_j).

  Returns:
    The neat.Config, with the 'paper_sigmoid' activation registered.
  """
  if not structural_mutation:  # a truly fixed topology: nothing toggles either
    node_add_prob = conn_add_prob = node_delete_prob = conn_delete_prob = 0.0
    enabled_mutate_rate = 0.0
  text = _CONFIG_TEMPLATE.format(
      num_inputs=int(num_inputs), num_outputs=int(num_outputs),
      pop_size=int(pop_size), survival_threshold=float(survival_threshold),
      node_add_prob=float(node_add_prob), conn_add_prob=float(conn_add_prob),
      node_delete_prob=float(node_delete_prob),
      conn_delete_prob=float(conn_delete_prob), activation=ACTIVATION,
      weight_mutate_rate=float(weight_mutate_rate),
      weight_mutate_power=float(weight_mutate_power),
      weight_replace_rate=float(weight_replace_rate),
      weight_max=float(weight_max),
      weight_init_stdev=float(weight_init_stdev),
      bias_init_stdev=float(weight_init_stdev) if bias else 0.0,
      bias_mutate_rate=float(weight_mutate_rate) if bias else 0.0,
      bias_replace_rate=float(weight_replace_rate) if bias else 0.0,
      enabled_mutate_rate=float(enabled_mutate_rate),
      compatibility_threshold=float(compatibility_threshold),
      max_stagnation=int(max_stagnation),
      species_elitism=int(species_elitism), elitism=int(elitism))
  return config_from_text(text)


def genome_to_state(genome):
  """A genome as plain data: nodes and connections (key, fields...).

  Dict order is kept: it sets the summation order inside the network, so a
  rebuilt genome gives bit-identical outputs.
  """
  nodes = [(int(k), float(n.bias), float(n.response), str(n.activation),
            str(n.aggregation), float(getattr(n, 'time_constant', 1.0)))
           for k, n in genome.nodes.items()]
  conns = [(int(i), int(o), float(c.weight), bool(c.enabled),
            int(c.innovation))
           for (i, o), c in genome.connections.items()]
  return {'key': genome.key, 'nodes': nodes, 'connections': conns,
          'fitness': None if genome.fitness is None else float(genome.fitness)}


def genome_from_state(state, neat_config):
  """Rebuilds a DefaultGenome from `genome_to_state` output."""
  gc = neat_config.genome_config
  genome = neat_config.genome_type(state['key'])
  for key, bias, response, activation, aggregation, tau in state['nodes']:
    node = gc.node_gene_type(key)
    node.bias, node.response = bias, response
    node.activation, node.aggregation = activation, aggregation
    node.time_constant = tau
    genome.nodes[key] = node
  for i, o, weight, enabled, innovation in state['connections']:
    conn = gc.connection_gene_type((i, o), innovation=innovation)
    conn.weight, conn.enabled = weight, enabled
    genome.connections[(i, o)] = conn
  genome.fitness = state.get('fitness')
  return genome


@base.register('neat')
class NeatPolicy(base.Policy):
  """A NEAT genome's feed-forward network; action = 2 σ(...) - 1.

  ~20 µs per act() for a directly connected 10-input, 3-output net
  (neat-python's pure-Python evaluator).
  """

  def __init__(self, genome, neat_config):
    self.genome = genome
    self.neat_config = neat_config
    self.num_obs = neat_config.genome_config.num_inputs
    self.num_actions = neat_config.genome_config.num_outputs
    self.net = neatlib.nn.FeedForwardNetwork.create(genome, neat_config)

  def act(self, t, obs):
    out = self.net.activate(np.asarray(obs, dtype=float).tolist())
    # On Python floats, then np.fromiter: the same values as numpy's
    # 2 out - 1, at less cost per control step (docs/performance.md).
    return np.fromiter([2.0 * v - 1.0 for v in out], float, len(out))

  def network_summary(self):
    """{'hidden_nodes': genome nodes that are not outputs,
    'enabled_connections': enabled connection genes}."""
    outputs = set(self.neat_config.genome_config.output_keys)
    return {
        'hidden_nodes': sum(1 for k in self.genome.nodes if k not in outputs),
        'enabled_connections': sum(
            1 for c in self.genome.connections.values() if c.enabled),
    }

  def draw_network(self, path, input_names=None, output_names=None):
    """Writes a Figure-5-style PNG of the network (see `draw`)."""
    from bikestunts.policies import draw  # matplotlib only when drawing
    draw.draw_network(self.genome, self.neat_config, path,
                      input_names=input_names, output_names=output_names)

  def get_state(self):
    return {'genome': genome_to_state(self.genome),
            'neat_config': config_to_text(self.neat_config)}

  @classmethod
  def from_state(cls, state):
    config = config_from_text(state['neat_config'])
    return cls(genome_from_state(state['genome'], config), config)
