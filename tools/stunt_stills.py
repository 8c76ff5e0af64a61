"""Regenerates the stills of docs/stunts.md from the zoo policies.

    MUJOCO_GL=egl .venv/bin/python tools/stunt_stills.py [task ...] [--seed N]
        [--times T1,T2,...] [--speed] [--out DIR]

For each zoo task (default: every one with phases), runs one fresh episode
(seed `--seed`, drawn as bikestunts-eval draws its first episode) through
`rollout.run_episode`, keeps the state of every control step, renders the
follow camera at the chosen ones and writes `docs/stunts/<task>.png`: a
strip of six frames: 0.2 s before the searched phase, four across it, 1 s
after it, each labelled with its time and phase. A task without phases
(`stairs`, `balance_steer_bumpy`; name it) gets six frames evenly over its
episode, or, on a terrain with a feature (a curb, an obstacle, stairs),
over the 1.7 s from 0.2 s before the front hub reaches it (5 stairs take
about 1.1 s). `--times` picks the frames' times instead (s); `--speed`
adds the forward speed to each label; `--out` writes the strips to another
folder than docs/stunts. Prints each episode's outcomes.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np
from omegaconf import OmegaConf

from bikestunts.framework.apps import evaluate
from bikestunts.framework.apps import runs
from bikestunts.framework.sim import render
from bikestunts.tasks import rollout

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FRAMES, WIDTH, HEIGHT = 6, 320, 240
STILLS = os.path.join(ROOT, 'docs', 'stunts')   # where docs/stunts.md looks


def _label(image: np.ndarray, text: str) -> np.ndarray:
  """Draws `text` in the image's top-left corner (PIL, from imageio)."""
  from PIL import Image, ImageDraw  # pylint: disable=import-outside-toplevel
  img = Image.fromarray(image)
  draw = ImageDraw.Draw(img)
  draw.rectangle([0, 0, 8 + 7 * len(text), 16], fill=(0, 0, 0))
  draw.text((4, 3), text, fill=(255, 255, 255))
  return np.asarray(img)


def strip(task_name: str, seed: int, at=None, speed=False,
          out_dir: str = STILLS) -> dict:
  """Writes <out_dir>/<task>.png; returns the episode's outcomes."""
  import imageio  # pylint: disable=import-outside-toplevel
  path, policy = runs.load_policy(f'zoo:{task_name}')
  cfg = OmegaConf.to_container(runs.run_config(path), resolve=True)
  task, physics = rollout.build(cfg, decorate=True)
  episode_seed = rollout.episode_seeds(seed ^ evaluate.EVAL_SALT, 1)[0]
  frames = []   # (time, phase name, physics state): rendered once chosen
  names = [p.name for p in task.spec.phases] or [task_name]
  ahead = []    # (time, feature_distance_m) of a phase-less task

  def grab(t, p):
    frames.append((t.context.time, names[t.step_phase],
                   p.get_state().copy()))
    if 'feature_distance_m' in t.outcomes.values:
      ahead.append((t.context.time, t.outcomes.values['feature_distance_m']))
  episode = rollout.run_episode(task, physics, policy, episode_seed,
                                recorder=grab)
  if at:
    times = list(at)
  elif task.spec.phases:
    searched = [k for k, p in enumerate(task.spec.phases) if p.search]
    in_search = [t for t, n, _ in frames if names.index(n) in searched]
    times = ([in_search[0] - 0.2]
             + list(np.linspace(in_search[0], in_search[-1], FRAMES - 2))
             + [min(in_search[-1] + 1.0, frames[-1][0])])
  else:
    reached = [t for t, d in ahead if d <= 0.0]
    start = max(reached[0] - 0.2, 0.0) if reached else 0.0
    end = min(start + 1.7, frames[-1][0]) if reached else frames[-1][0]
    times = list(np.linspace(start, end, FRAMES))
  chosen = [min(frames, key=lambda f, t=t: abs(f[0] - t)) for t in times]
  images = []
  for t, n, state in chosen:   # a frame a step was 0.7 s on the bumpy field
    physics.set_state(state)
    physics.forward()
    label = f't={t:.2f}s {n}'
    if speed:
      label += f' {physics.forward_speed():+.2f} m/s'
    images.append(_label(render.frame(physics, WIDTH, HEIGHT), label))
  out = os.path.join(out_dir, f'{task_name}.png')
  imageio.imwrite(out, np.concatenate(images, axis=1))
  return dict(task=task_name, png=out,
              success=episode.success, **episode.outcomes)


def main(argv=None) -> int:
  parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
  parser.add_argument('tasks', nargs='*')
  parser.add_argument('--seed', type=int, default=0)
  parser.add_argument('--times', type=lambda v: [float(t) for t in
                                                 v.split(',')])
  parser.add_argument('--speed', action='store_true')
  parser.add_argument('--out', default=STILLS)
  args = parser.parse_args(argv)
  tasks = args.tasks or [
      n for n in runs.zoo_names()
      if OmegaConf.load(os.path.join(os.path.dirname(runs.zoo_path(n)),
                                     'run.yaml')).task.get('phases')]
  for name in tasks:
    print(json.dumps(strip(name, args.seed, args.times, args.speed, args.out),
                     default=float))
  return 0


if __name__ == '__main__':
  sys.exit(main())
