"""`bikestunts-export` writes standalone MJCF that loads from anywhere."""

import glob
import os
import subprocess
import sys

import mujoco
import pytest
import numpy as np
from omegaconf import OmegaConf
from dm_control import mjcf

from bikestunts.framework.sim import scene as scene_lib

CONF = os.path.join(os.path.dirname(__file__), '..', 'bikestunts', 'conf')
EXPORT = os.path.join(os.path.dirname(sys.executable), 'bikestunts-export')
BIKES = sorted(os.path.splitext(os.path.basename(p))[0]
               for p in glob.glob(os.path.join(CONF, 'bike', '*.yaml')))
# The default bike when it exists, else any.
BIKE = 'road' if 'road' in BIKES else BIKES[0]


def _run(args, cwd):
  return subprocess.run([EXPORT] + args, cwd=cwd, capture_output=True,
                        text=True, timeout=120)


def _load(group, name):
  path = os.path.join(CONF, group, f'{name}.yaml')
  return OmegaConf.to_container(OmegaConf.load(path), resolve=True)


@pytest.mark.parametrize('bike,terrain', [
    (BIKE, 'bumpy'), (BIKES[-1], 'stairs'), (BIKES[0], 'slope')])
def test_export_loads_standalone(tmp_path, bike, terrain):
  work = tmp_path / 'work'
  elsewhere = tmp_path / 'elsewhere'
  work.mkdir()
  elsewhere.mkdir()
  result = _run([f'bike={bike}', f'terrain={terrain}', 'rider=none',
                 'out=scenes/scene.xml'], cwd=work)
  assert result.returncode == 0, result.stderr
  out = work / 'scenes' / 'scene.xml'  # relative to the caller's cwd
  assert out.exists()
  assert sorted(p.name for p in work.iterdir()) == ['scenes']  # no outputs/
  cwd = os.getcwd()
  try:
    os.chdir(elsewhere)
    model = mujoco.MjModel.from_xml_path(str(out))
  finally:
    os.chdir(cwd)
  scene = scene_lib.build(_load('bike', bike), _load('terrain', terrain))
  reference = mjcf.Physics.from_mjcf_model(scene.model).model
  assert (model.nbody, model.njnt, model.ngeom, model.nhfield) == (
      reference.nbody, reference.njnt, reference.ngeom, reference.nhfield)
  assert model.opt.timestep == pytest.approx(0.002)
  np.testing.assert_allclose(model.hfield_data, reference.hfield_data,
                             atol=1e-6)  # height fields travel inline


def test_unknown_bike_lists_choices(tmp_path):
  result = _run(['bike=no_such_bike', 'out=x.xml'], cwd=tmp_path)
  assert result.returncode != 0
  assert "Could not find 'bike/no_such_bike'" in result.stderr
  for name in BIKES:
    assert name in result.stderr
  assert not (tmp_path / 'x.xml').exists()


def test_missing_out_fails_clearly(tmp_path):
  result = _run([f'bike={BIKE}'], cwd=tmp_path)
  assert result.returncode != 0
  assert 'out=' in result.stderr
  assert list(tmp_path.iterdir()) == []
