"""tools/stunt_stills.py: the strips of docs/stunts.md from zoo policies."""

import json
import os
import subprocess
import sys

import imageio.v2 as imageio
import numpy as np

TOOL = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(
    __file__))), 'tools', 'stunt_stills.py')


def test_strip_of_the_endo_lift(tmp_path):
  # Two frames of zoo:endo_lift's first eval episode: seated at 0.3 s, the
  # rear tire up at 1.3 s (0.8 s into the lift phase).
  out = subprocess.run(
      [sys.executable, TOOL, 'endo_lift', '--times', '0.3,1.3', '--speed',
       '--out', str(tmp_path)],
      capture_output=True, text=True, check=True, cwd=tmp_path)
  summary = json.loads(out.stdout.strip().splitlines()[-1])
  assert summary['task'] == 'endo_lift'
  assert summary['png'] == str(tmp_path / 'endo_lift.png')
  # The episode the strip shows performs the stunt (the zoo's rule).
  assert summary['success']
  assert summary['max_rear_height_m'] >= 0.2
  image = imageio.imread(tmp_path / 'endo_lift.png')
  assert image.shape[:2] == (240, 2 * 320)    # two 320 x 240 frames
  left, right = image[:, :320].astype(float), image[:, 320:].astype(float)
  assert left.std() > 10 and right.std() > 10   # pictures, not blank
  assert np.abs(left - right).mean() > 5         # two different moments
