"""Draws a NEAT network in the style of the paper's Figure 5."""

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # pylint: disable=g-import-not-at-top


def node_depths(genome, neat_config):
  """Column of every node: inputs 0, hidden by longest path, outputs last.

  Returns:
    Dict node key -> integer column.
  """
  gc = neat_config.genome_config
  inputs, outputs = list(gc.input_keys), list(gc.output_keys)
  conns = [k for k, c in genome.connections.items() if c.enabled]
  hidden = [k for k in genome.nodes if k not in outputs]
  depth = {k: 0 for k in inputs}
  depth.update({k: 1 for k in hidden})
  for _ in range(len(hidden) + 1):  # longest-path relaxation on the DAG
    changed = False
    for i, o in conns:
      if o in depth and o not in outputs and i in depth and depth[o] < depth[i] + 1:
        depth[o] = depth[i] + 1
        changed = True
    if not changed:
      break
  last = max([depth[k] for k in hidden], default=0) + 1
  depth.update({k: last for k in outputs})
  return depth


def draw_network(genome, neat_config, path, input_names=None,
                 output_names=None, title=None):
  """Writes a PNG: inputs left, outputs right, hidden nodes by depth.

  Blue lines are negative weights, red positive; line width grows with
  |weight|. Disabled connections are not drawn.

  Args:
    genome: neat-python DefaultGenome.
    neat_config: its neat.Config.
    path: output PNG path.
    input_names: optional labels for the inputs (observation order).
    output_names: optional labels for the outputs (action order).
    title: optional figure title.
  """
  gc = neat_config.genome_config
  depth = node_depths(genome, neat_config)
  columns = {}
  for key in sorted(depth, key=lambda k: (k not in gc.input_keys, abs(k))):
    columns.setdefault(depth[key], []).append(key)
  ncols = max(columns) + 1
  nrows = max(len(v) for v in columns.values())
  pos = {}
  for col, keys in columns.items():
    for row, key in enumerate(keys):
      pos[key] = (col, (len(keys) - 1) / 2.0 - row)  # centred column
  fig, ax = plt.subplots(figsize=(2.0 + 1.6 * ncols, 1.0 + 0.45 * nrows))
  enabled = [c for c in genome.connections.values() if c.enabled]
  wmax = max([abs(c.weight) for c in enabled], default=1.0) or 1.0
  for c in enabled:
    i, o = c.key
    if i not in pos or o not in pos:
      continue
    (x0, y0), (x1, y1) = pos[i], pos[o]
    ax.annotate('', xy=(x1, y1), xytext=(x0, y0), zorder=1,
                arrowprops=dict(arrowstyle='-|>', shrinkA=7, shrinkB=7,
                                color='tab:red' if c.weight > 0 else 'tab:blue',
                                lw=0.3 + 3.0 * abs(c.weight) / wmax))
  for key, (x, y) in pos.items():
    ax.scatter([x], [y], s=120, c='white', edgecolors='black', zorder=2)
  for names, keys, ha, dx in ((input_names, gc.input_keys, 'right', -0.12),
                              (output_names, gc.output_keys, 'left', 0.12)):
    for n, key in enumerate(keys):
      label = names[n] if names is not None and n < len(names) else str(key)
      x, y = pos[key]
      ax.text(x + dx, y, label, ha=ha, va='center', fontsize=9)
  ax.set_xlim(-1.0, ncols)
  ax.set_ylim(-nrows / 2.0 - 0.5, nrows / 2.0 + 0.5)
  ax.axis('off')
  if title:
    ax.set_title(title)
  fig.tight_layout()
  fig.savefig(path, dpi=100)
  plt.close(fig)
