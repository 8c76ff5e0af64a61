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

from bikestunts.framework.apps import export as export_lib
from bikestunts.framework.rider import model as rider_model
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
  assert model.opt.timestep == pytest.approx(1 / 300)  # conf/sim/default
  np.testing.assert_allclose(model.hfield_data, reference.hfield_data,
                             atol=1e-6)  # height fields travel inline
  assert model.nkey == 0  # no rider, no riding keyframe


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


def _gaps(model, data):
  """Hand-grip and foot-pedal distances (m) by site name (the unicycle has
  no grips)."""
  gaps = {}
  for name in ('grip_left', 'grip_right', 'pedal_left', 'pedal_right'):
    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, 'bike/' + name) >= 0:
      gaps[name] = float(np.linalg.norm(data.site('rider/' + name).xpos
                                        - data.site('bike/' + name).xpos))
  return gaps


@pytest.mark.parametrize('bike,terrain', [
    ('road', 'flat'), ('bmx', 'slope'), ('high_wheeler', 'flat'),
    ('unicycle', 'flat')])
def test_export_opens_ready_to_ride(tmp_path, bike, terrain):
  scene = scene_lib.build(_load('bike', bike), _load('terrain', terrain),
                          _load('rider', 'adult'))
  built = scene.model.to_xml_string()
  path = export_lib.export(scene, str(tmp_path / 'scene.xml'))
  assert scene.model.to_xml_string() == built  # training's model unchanged
  model = mujoco.MjModel.from_xml_path(path)
  data = mujoco.MjData(model)
  mujoco.mj_forward(model, data)
  assert min(_gaps(model, data).values()) > 0.1  # qpos0: off the cycle
  assert model.nkey == 1 and model.key(0).name == 'riding'

  mujoco.mj_resetDataKeyframe(model, data, 0)
  mujoco.mj_forward(model, data)
  gaps = _gaps(model, data)
  pedals = ['pedal_left', 'pedal_right']
  assert sorted(gaps) == (pedals if bike == 'unicycle'
                          else ['grip_left', 'grip_right'] + pedals)
  assert max(gaps.values()) < 1e-6
  # Every active equality holds: grips, pedals, the seat weld and the chain.
  rows = data.efc_type[:data.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY
  assert rows.sum() >= 3 * len(gaps) + 6
  assert np.abs(data.efc_pos[:data.nefc][rows]).max() < 1e-9
  # ctrl holds the pose: every servo's target is its joint's angle.
  joints = model.actuator_trnid[:, 0]
  assert model.nu == len(rider_model.JOINTS)  # one servo per rider hinge
  np.testing.assert_array_equal(data.ctrl,
                                data.qpos[model.jnt_qposadr[joints]])

  # 1 s on a stand (the frame welded to the world): hands and feet stay on.
  spec = mujoco.MjSpec.from_file(path)
  stand = spec.add_equality()
  stand.name, stand.type = 'stand', mujoco.mjtEq.mjEQ_WELD
  stand.objtype, stand.name1 = mujoco.mjtObj.mjOBJ_BODY, 'bike/frame'
  model = spec.compile()
  data = mujoco.MjData(model)
  mujoco.mj_resetDataKeyframe(model, data, 0)
  worst = 0.0
  for _ in range(int(round(1.0 / model.opt.timestep))):
    mujoco.mj_step(model, data)
    worst = max(worst, *_gaps(model, data).values())
  assert np.all(np.isfinite(data.qpos))
  assert worst < 0.005, worst


def test_export_cli_writes_the_riding_keyframe(tmp_path):
  result = _run(['bike=road', 'terrain=flat', 'rider=adult',
                 'out=scene.xml'], cwd=tmp_path)
  assert result.returncode == 0, result.stderr
  model = mujoco.MjModel.from_xml_path(str(tmp_path / 'scene.xml'))
  assert model.key(0).name == 'riding'
  scene = scene_lib.build(_load('bike', 'road'), _load('terrain', 'flat'),
                          _load('rider', 'adult'))
  key = scene_lib.riding_keyframe(scene)
  np.testing.assert_array_equal(model.key_qpos[0], key['qpos'])
  np.testing.assert_array_equal(model.key_ctrl[0], key['ctrl'])
