"""bikestunts-plot on synthetic TensorBoard runs <root>/<algo>/seed_<n>/tb."""

import os
import subprocess
import sys

import numpy as np
import pytest
from torch.utils.tensorboard import SummaryWriter

from bikestunts.framework.apps import plot

BIN = os.path.dirname(sys.executable)


def _write_run(log_dir, best, best_ever=None):
  writer = SummaryWriter(str(log_dir))
  for g, v in enumerate(best):
    writer.add_scalar('value/best', v, g)
    writer.add_scalar('value/best_ever',
                      (best_ever or np.maximum.accumulate(best))[g], g)
  writer.close()


@pytest.fixture(name='study')
def _study(tmp_path):
  """cma: 2 seeds x 4 gens; neat: 3 seeds, one shorter (3 gens)."""
  root = tmp_path / 'balance_steer'
  _write_run(root / 'cma' / 'seed_0' / 'tb', [1.0, 2.0, 3.0, 4.0])
  _write_run(root / 'cma' / 'seed_1' / 'tb', [3.0, 4.0, 5.0, 6.0])
  _write_run(root / 'neat' / 'seed_0' / 'tb', [5.0, 4.0, 6.0, 7.0])
  _write_run(root / 'neat' / 'seed_1' / 'tb', [1.0, 1.0, 1.0, 1.0])
  _write_run(root / 'neat' / 'seed_2' / 'tb', [0.0, 2.0, 8.0])
  (root / 'neat_fixed' / 'seed_0').mkdir(parents=True)  # no events yet
  return root


def test_load_curves_groups_by_algo_and_aggregates(study):
  curves = plot.load_curves(str(study))
  assert list(curves) == ['cma', 'neat']  # Figure 12 order; empty run skipped
  cma, neat = curves['cma'], curves['neat']
  assert cma.seeds == [0, 1] and neat.seeds == [0, 1, 2]
  np.testing.assert_array_equal(cma.generations, [0, 1, 2, 3])
  np.testing.assert_allclose(cma.mean, [2.0, 3.0, 4.0, 5.0])
  np.testing.assert_allclose(cma.min, [1.0, 2.0, 3.0, 4.0])
  np.testing.assert_allclose(cma.max, [3.0, 4.0, 5.0, 6.0])
  np.testing.assert_allclose(cma.std, [1.0, 1.0, 1.0, 1.0])
  # neat is cut to the generations every seed has
  np.testing.assert_array_equal(neat.generations, [0, 1, 2])
  np.testing.assert_allclose(neat.mean, [2.0, 7.0 / 3.0, 5.0])
  np.testing.assert_allclose(neat.final, [6.0, 1.0, 8.0])


def test_best_ever_tag(study):
  curves = plot.load_curves(str(study), tag='value/best_ever')
  np.testing.assert_allclose(curves['neat'].values[0], [5.0, 5.0, 6.0])


def test_cli_writes_png(study, tmp_path):
  out = tmp_path / 'fig' / 'fig12.png'
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-plot'), f'root={study}', f'out={out}',
       'spread=std', 'title=synthetic'],
      capture_output=True, text=True, check=True)
  assert out.exists() and out.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
  assert 'cma' in proc.stdout and 'neat' in proc.stdout


def test_cli_fails_without_runs(tmp_path):
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-plot'), f'root={tmp_path}'],
      capture_output=True, text=True, check=False)
  assert proc.returncode != 0 and 'no runs' in proc.stderr


def test_cli_names_a_bad_x_axis(study):
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-plot'), f'root={study}', 'x=time'],
      capture_output=True, text=True, check=False)
  assert proc.returncode == 2
  assert "x='time': valid: ['generation', 'wall_time', 'sim_steps']" in (
      proc.stderr)
