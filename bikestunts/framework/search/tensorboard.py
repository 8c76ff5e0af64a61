"""TensorBoard logging of a search, one event file per run.

Tags are grouped by prefix: `value/*` (best, mean, median, std, min, max of
the generation's policy values, best-ever), `network/*` (hidden nodes and
enabled connections of the best network, species), `reward/<term>` (each
reward term's sum over an episode, averaged over the generation's episodes:
the terms' shares of `value/mean`), `perf/*` (evaluation time, simulation
steps per second), `failures/*`; the best network is drawn
in the paper's Figure 5 style under `network/best`; hyperparameters go to
the hparams plugin.
"""

from __future__ import annotations

import os
import tempfile
from typing import Any, Dict, Mapping, Optional, Sequence

import numpy as np
from omegaconf import OmegaConf
from torch.utils.tensorboard import SummaryWriter

DRAW_EVERY = 5  # generations between network images


def _hparams(cfg) -> Dict[str, Any]:
  flat = {}

  def walk(node, prefix):
    for k, v in node.items():
      key = f'{prefix}{k}'
      if isinstance(v, dict):
        walk(v, key + '.')
      elif isinstance(v, (int, float, str, bool)):
        flat[key] = v
  plain = OmegaConf.to_container(cfg, resolve=True)
  for group in ('task', 'algo', 'policy', 'evaluator'):
    walk({group: {k: v for k, v in plain[group].items()
                  if not isinstance(v, list)}}, '')
  flat['bike'] = plain['bike']['name']
  flat['terrain'] = plain['terrain']['name']
  flat['seed'] = plain['seed']
  return flat


def mean_terms(rewards: Sequence[Optional[Mapping[str, float]]]
               ) -> Dict[str, float]:
  """Each term's mean over the candidates that have it."""
  rewards = [r for r in rewards if r]
  labels = dict.fromkeys(k for r in rewards for k in r)
  return {k: float(np.mean([r[k] for r in rewards if k in r])) for k in labels}


class RunWriter:
  """Writes one run's per-generation figures.

  Args:
    log_dir: Event-file folder.
    cfg: The composed config (for hparams).
    start_generation: First generation to write; on resume, events from
      this generation on are purged so that the curves continue cleanly.
    input_names: Names of the network's inputs (task states).
    output_names: Names of its outputs (task actions).
  """

  def __init__(self, log_dir: str, cfg, start_generation: int = 0,
               input_names: Sequence[str] = (),
               output_names: Sequence[str] = ()):
    self.writer = SummaryWriter(log_dir, purge_step=start_generation or None)
    self.cfg = cfg
    self.input_names, self.output_names = list(input_names), list(
        output_names)
    self.writer.add_text('config', '```\n' + OmegaConf.to_yaml(cfg) + '\n```',
                         0)

  def generation(self, stats, values, *, eval_time: float, steps: int,
                 diverged: int, failures: int, policy=None,
                 rewards: Sequence[Optional[Mapping[str, float]]] = (),
                 wall_time: Optional[float] = None,
                 sim_steps: Optional[int] = None) -> None:
    """Writes the figures of one told generation.

    Args:
      stats: The generation's `GenerationStats`.
      values: Every candidate's value.
      eval_time: Wall time of the evaluation, s.
      steps: Control steps simulated.
      diverged: Diverged episodes.
      failures: Failed candidates.
      policy: The best policy so far (its network is drawn).
      rewards: Per candidate, each reward term's mean episode sum (None for
        a failed candidate).
      wall_time: The run's wall time so far, s (`perf/wall_time_s`:
        bikestunts-plot x=wall_time).
      sim_steps: Control steps simulated by the run so far, evaluation
        and the search's own (`perf/sim_steps`: x=sim_steps).
    """
    g, w = stats.generation, self.writer
    for key in ('best', 'mean', 'median', 'std', 'min', 'max', 'best_ever'):
      w.add_scalar(f'value/{key}', getattr(stats, key), g)
    if stats.validation is not None:
      w.add_scalar('value/validation', stats.validation, g)
    w.add_histogram('value/distribution', np.asarray(values), g)
    for key, tag in (('species', 'network/species'),
                     ('best_hidden_nodes', 'network/hidden_nodes'),
                     ('best_enabled_connections',
                      'network/enabled_connections')):
      if getattr(stats, key) is not None:
        w.add_scalar(tag, getattr(stats, key), g)
    for label, value in mean_terms(rewards).items():
      w.add_scalar(f'reward/{label}', value, g)
    w.add_scalar('perf/eval_time_s', eval_time, g)
    w.add_scalar('perf/sim_steps_per_s', steps / max(eval_time, 1e-9), g)
    if wall_time is not None:
      w.add_scalar('perf/wall_time_s', wall_time, g)
    if sim_steps is not None:
      w.add_scalar('perf/sim_steps', sim_steps, g)
    w.add_scalar('failures/diverged_episodes', diverged, g)
    w.add_scalar('failures/failed_candidates', failures, g)
    if policy is not None and policy.family == 'neat' and (
        g % DRAW_EVERY == 0):
      self.network_image(policy, g)
    w.flush()

  def network_image(self, policy, step: int) -> None:
    """The policy's network as an image (Figure 5 style)."""
    import imageio.v2 as imageio  # pylint: disable=import-outside-toplevel
    with tempfile.TemporaryDirectory() as tmp:
      path = os.path.join(tmp, 'net.png')
      policy.draw_network(path, input_names=self.input_names,
                          output_names=self.output_names)
      image = imageio.imread(path)[..., :3]
    self.writer.add_image('network/best', image, step, dataformats='HWC')

  def final(self, result: Dict[str, Any]) -> None:
    """Hyperparameters with the final metrics (TensorBoard's HPARAMS tab)."""
    self.writer.add_hparams(
        _hparams(self.cfg),
        {'hparam/best_value': result['best_value'],
         'hparam/generations': result['generations']}, run_name='.')
    self.writer.flush()

  def close(self) -> None:
    self.writer.close()
