"""Two-step ("training wheels") learning: a first step's network, frozen.

The paper (§7) learns a one-wheel stunt in two steps: first the
longitudinal balance, on tires widened so that lateral balance does not
matter; then, on the normal tires, the lateral balance, with the first
step's part of the network frozen. Here the first step is an ordinary run
of a task with fewer states and actions (e.g. conf/task/wheelie_step1.yaml)
and the second step is a NEAT run with `algo.freeze=<its best.policy or
zoo:name>`: every genome of the second search holds the first network's
nodes and connections with their weights, and the search adds nodes and
connections to them.

`FrozenPart` maps the first network into the second's node keys (inputs
and outputs by state and action name; hidden nodes after the second
network's outputs) and `impose`s it on a genome after every operation
that may change it (the initial population, each generation's
reproduction), so that the frozen genes are exactly the first step's
whatever neat's mutation and crossover did to them.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Dict, Optional, Sequence, Tuple

from bikestunts.framework import config as config_lib

Gene = Dict[str, Any]   # a neat gene's attributes (bias, weight, enabled, ...)


def _attributes(gene) -> Gene:
  return {a.name: getattr(gene, a.name) for a in gene._gene_attributes}  # pylint: disable=protected-access


@dataclasses.dataclass
class FrozenPart:
  """A first step's genome in the second step's node keys.

  Attributes:
    source: Where it came from (the `algo.freeze` value).
    nodes: Node key -> gene (the first network's outputs and hidden nodes).
    connections: (input key, output key) -> gene.
    innovations: Connection key -> the innovation number every genome of
      the search uses for it (assigned on first use).
  """
  source: str
  nodes: Dict[int, Gene]
  connections: Dict[Tuple[int, int], Gene]
  innovations: Dict[Tuple[int, int], int] = dataclasses.field(
      default_factory=dict)

  @classmethod
  def from_genome(cls, source: str, genome, first_states: Sequence[str],
                  first_actions: Sequence[str], states: Sequence[str],
                  actions: Sequence[str],
                  key: str = 'algo.freeze') -> 'FrozenPart':
    """Maps a first-step genome onto the second step's states and actions.

    Raises:
      ConfigError: if the second step lacks a state or action of the first.
    """
    owner, hint = (('the first step', ' (the second step adds to the first)')
                   if key == 'algo.freeze' else ('the policy', ''))
    for kind, first, second in (('states', first_states, states),
                                ('actions', first_actions, actions)):
      missing = [n for n in first if n not in second]
      if missing:
        raise config_lib.ConfigError(
            f'{key}={source}: {owner} has {kind} {missing} that this task '
            f'lacks; the task\'s {kind}: {list(second)}{hint}')
    keys = {-1 - i: -1 - list(states).index(n)
            for i, n in enumerate(first_states)}
    keys.update({j: list(actions).index(n)
                 for j, n in enumerate(first_actions)})
    hidden = sorted(k for k in genome.nodes if k >= len(first_actions))
    keys.update({k: len(actions) + i for i, k in enumerate(hidden)})
    nodes = {keys[k]: _attributes(n) for k, n in genome.nodes.items()}
    conns = {(keys[i], keys[o]): _attributes(c)
             for (i, o), c in genome.connections.items()}
    return cls(source, nodes, conns)

  @classmethod
  def from_policy(cls, source: str, states: Sequence[str],
                  actions: Sequence[str],
                  key: str = 'algo.freeze') -> 'FrozenPart':
    """The frozen part of a NEAT policy file (or `zoo:<task>`) with its
    run.yaml, for a task with these states and actions (`key`: the config
    key that named it, for errors)."""
    from bikestunts.policies import neat as neat_policy  # pylint: disable=import-outside-toplevel
    from bikestunts.tasks import phases  # pylint: disable=import-outside-toplevel
    first = phases.load_frozen(source)
    if not isinstance(first.policy, neat_policy.NeatPolicy):
      raise config_lib.ConfigError(
          f'{key}={source}: a {type(first.policy).__name__}; it must be a '
          'NEAT network (trained with algo=neat or neat_fixed)')
    return cls.from_genome(source, first.policy.genome,
                           [s.name for s in first.states], first.actions,
                           states, actions, key=key)

  def within(self, other: 'FrozenPart') -> bool:
    """Whether `other` (in the same task's keys) holds these genes."""
    return (all(other.nodes.get(k) == g for k, g in self.nodes.items())
            and all(other.connections.get(k) == g
                    for k, g in self.connections.items()))

  @property
  def next_node_key(self) -> int:
    """The lowest node key above the frozen nodes."""
    return max(self.nodes) + 1

  def impose(self, genome, genome_config, initial: bool = False) -> None:
    """Makes the genome hold the frozen genes exactly.

    Frozen nodes and connections get the first step's values (re-added if
    a mutation deleted them); a connection of the genome's own that would
    now close a cycle is dropped. With `initial`, the genome's own
    connections into frozen nodes start at weight 0, so that the first
    generation acts on the first step's actions as the first step did.
    """
    from neat.graphs import creates_cycle  # pylint: disable=import-outside-toplevel
    for key, gene in self.nodes.items():
      node = genome.nodes.get(key)
      if node is None:
        node = genome.nodes[key] = genome_config.node_gene_type(key)
      for name, value in gene.items():
        setattr(node, name, value)
    own = [(k, c) for k, c in genome.connections.items()
           if k not in self.connections]
    kept = {}
    for key, gene in self.connections.items():
      conn = genome.connections.get(key)
      if key not in self.innovations:
        self.innovations[key] = (
            conn.innovation if conn is not None else
            genome_config.innovation_tracker.get_innovation_number(
                key[0], key[1], 'frozen'))
      if conn is None or conn.innovation != self.innovations[key]:
        conn = genome_config.connection_gene_type(
            key, innovation=self.innovations[key])
      for name, value in gene.items():
        setattr(conn, name, value)
      kept[key] = conn
    for key, conn in own:
      if key[0] not in genome.nodes and key[0] >= 0:
        continue   # its source node was deleted
      if genome_config.feed_forward and creates_cycle(list(kept), key):
        continue
      if initial and key[1] in self.nodes:
        conn.weight = 0.0
      kept[key] = conn
    genome.connections = kept

  def holds(self, genome) -> bool:
    """Whether the genome has every frozen gene with the frozen values."""
    return (all(k in genome.nodes and _attributes(genome.nodes[k]) == g
                for k, g in self.nodes.items())
            and all(k in genome.connections
                    and _attributes(genome.connections[k]) == g
                    for k, g in self.connections.items()))


def reserve_node_keys(frozen: Optional[FrozenPart], genome_config) -> None:
  """Makes neat's new hidden-node keys start above the frozen nodes and the
  second step's output nodes (a second step with more actions than the
  first has outputs above the frozen keys: the unicycle's torso twist)."""
  import itertools  # pylint: disable=import-outside-toplevel
  if frozen is not None and genome_config.node_indexer is None:
    genome_config.node_indexer = itertools.count(max(
        frozen.next_node_key, max(genome_config.output_keys) + 1))
