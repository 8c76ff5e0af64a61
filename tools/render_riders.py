"""Renders docs/riders.png, the README's stills: the rider on each cycle.

Each tile is `bikestunts-play controller=balance_pd bike=<name> still=...`
after 1.5 s of riding (the follow camera, 480 x 360; 0.5 s on the unicycle,
which the steering controller cannot balance for long, ridden by the clown
as in the paper's figure 11); the four tiles are laid out two by two. Run: MUJOCO_GL=egl python tools/render_riders.py
"""

import os
import sys
import tempfile

import imageio.v2 as imageio
import numpy as np
from hydra import compose, initialize_config_module

from bikestunts.framework.apps import play

# Bike: (seconds ridden before the still, rider config).
BIKES = {'road': (1.5, 'adult'), 'bmx': (1.5, 'adult'),
         'high_wheeler': (1.5, 'adult'), 'unicycle': (0.5, 'clown')}
OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(
    __file__))), 'docs', 'riders.png')


def tile(bike: str, path: str) -> np.ndarray:
  """One still of `bike` after BIKES[bike][0] s of balance_pd riding."""
  with initialize_config_module('bikestunts.conf', version_base=None):
    cfg = compose('play', overrides=[
        f'bike={bike}', f'rider={BIKES[bike][1]}', 'controller=balance_pd',
        f'duration={BIKES[bike][0]}',
        f'still={path}', 'video_width=480', 'video_height=360'])
  result = play.run(cfg)
  if result.fell:
    raise RuntimeError(f'{bike}: the rider fell before the still')
  return imageio.imread(path)[..., :3]


def main(out: str = OUT) -> None:
  with tempfile.TemporaryDirectory() as tmp:
    tiles = [tile(b, os.path.join(tmp, f'{b}.png')) for b in BIKES]
  image = np.concatenate([np.concatenate(tiles[:2], axis=1),
                          np.concatenate(tiles[2:], axis=1)], axis=0)
  imageio.imwrite(out, image)
  print(f'wrote {out} {image.shape[1]}x{image.shape[0]}')


if __name__ == '__main__':
  main(*sys.argv[1:])
