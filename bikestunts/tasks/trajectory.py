"""Recorded trajectories: what `record=<file.npz>` saves.

One row per control step, after the step (docs/recording.md):

| key | shape, type | meaning |
|---|---|---|
| episode | (N,) int | episode index within the file |
| time | (N,) float | episode time at the end of the step, s |
| cycle_qpos | (N, 7) float | the frame's free joint: x, y, z, qw, qx, qy, qz |
| front_tire_height, rear_tire_height | (N,) float | above the terrain below the tire, m (front: NaN on a unicycle) |
| front_contact, rear_contact | (N,) bool | the tire touches the terrain |
| actions | (N, A) float | normalized actions applied this step (NaN: not driven) |
| phase | (N,) int | the task phase the step ran in (0 without phases) |
| action_names | (A,) str | the columns of `actions` |
"""

from __future__ import annotations

from typing import Dict, Sequence

import numpy as np

KEYS = ('episode', 'time', 'cycle_qpos', 'front_tire_height',
        'rear_tire_height', 'front_contact', 'rear_contact', 'actions',
        'phase')


class Recorder:
  """Collects one episode's rows; `run_episode(..., recorder=)` calls it."""

  def __init__(self, episode: int = 0):
    self.episode = episode
    self.rows = {k: [] for k in KEYS}

  def __call__(self, task, physics) -> None:
    out = task.outcomes.last
    r = self.rows
    r['episode'].append(self.episode)
    r['time'].append(task.context.time)
    r['cycle_qpos'].append(np.array(physics.root_qpos(), float))
    r['front_tire_height'].append(out.height.get('front_wheel', np.nan))
    r['rear_tire_height'].append(out.height['rear_wheel'])
    r['front_contact'].append(out.contact.get('front_wheel', False))
    r['rear_contact'].append(out.contact['rear_wheel'])
    r['actions'].append(np.array(task.applied, float))
    r['phase'].append(task.step_phase)

  def arrays(self) -> Dict[str, np.ndarray]:
    """The rows as arrays (KEYS)."""
    types = dict(episode=int, front_contact=bool, rear_contact=bool,
                 phase=int)
    return {k: np.asarray(v, dtype=types.get(k, float)) for k, v in
            self.rows.items()}


def concatenate(parts: Sequence[Dict[str, np.ndarray]]) -> Dict[str, np.ndarray]:
  """Episodes' arrays joined row-wise, in order."""
  return {k: np.concatenate([p[k] for p in parts]) for k in KEYS}


def save(path: str, parts: Sequence[Dict[str, np.ndarray]],
         action_names: Sequence[str]) -> None:
  """Writes episodes' arrays to `path` (.npz)."""
  np.savez_compressed(path, action_names=np.array(list(action_names)),
                      **concatenate(parts))
