"""Every bike config on every terrain config: composes and simulates stably."""

import glob
import os

import mujoco
import numpy as np
import pytest
from omegaconf import OmegaConf

from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.framework.sim import terrain as terrain_lib

CONF = os.path.join(os.path.dirname(__file__), '..', 'bikestunts', 'conf')


def _names(group):
  return sorted(os.path.splitext(os.path.basename(p))[0]
                for p in glob.glob(os.path.join(CONF, group, '*.yaml')))


def _load(group, name):
  path = os.path.join(CONF, group, f'{name}.yaml')
  return OmegaConf.to_container(OmegaConf.load(path), resolve=True)


BIKES = _names('bike')
TERRAINS = _names('terrain')


def _physics(bike, terrain):
  scene = scene_lib.build(_load('bike', bike), terrain,
                          sim=scene_lib.SimOptions(timestep=0.002))
  return physics_lib.BikePhysics.from_scene(scene)


def test_every_terrain_kind_has_a_config():
  kinds = {_load('terrain', t)['kind'] for t in TERRAINS}
  assert kinds == set(terrain_lib.BUILDERS)


@pytest.mark.parametrize('terrain', TERRAINS)
@pytest.mark.parametrize('bike', BIKES)
def test_rolls_five_seconds_without_instability(bike, terrain):
  physics = _physics(bike, _load('terrain', terrain))
  physics.set_rolling(3.5)
  m, d = physics.model.ptr, physics.data.ptr
  for _ in range(2500):  # 5 s; falling over is allowed, blowing up is not
    mujoco.mj_step(m, d)
  assert np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))
  warnings = {mujoco.mjtWarning(i).name: int(w.number)
              for i, w in enumerate(d.warning) if w.number}
  assert not warnings, warnings


def test_bumpy_heights_reproducible_and_bounded():
  a = terrain_lib.bumpy_heights(seed=3)
  b = terrain_lib.bumpy_heights(seed=3)
  c = terrain_lib.bumpy_heights(seed=4)
  np.testing.assert_array_equal(a, b)
  assert not np.array_equal(a, c)
  assert a.min() >= 0.0 and a.max() <= 0.05
  assert a.max() > 0.045  # really U(0, 0.05), not squashed
  assert terrain_lib.bumpy_heights(resolution=0.5).shape[1] < a.shape[1]


def test_bumpy_compiled_field_matches_heights():
  cfg = dict(kind='bumpy', seed=7, resolution=0.25, length=10.0, width=4.0,
             behind=2.0)
  arena = terrain_lib.build(cfg)
  model = mujoco.MjModel.from_xml_string(arena.model.to_xml_string())
  heights = terrain_lib.bumpy_heights(seed=7, resolution=0.25, length=10.0,
                                      width=4.0, behind=2.0)
  size = model.hfield_size[0]
  geom = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, 'bumps')
  world = (model.hfield_data.reshape(heights.shape) * size[2]
           + model.geom_pos[geom][2])
  np.testing.assert_allclose(world, heights, atol=1e-6)
  # The start area is level at the start height.
  assert arena.start_height == 0.0
  x = np.linspace(-2.0, 10.0, heights.shape[1])
  assert np.all(heights[:, x < 2.0] == 0.0)


@pytest.mark.parametrize('angle', [2.5, -5.0])
@pytest.mark.parametrize('bike', BIKES)
def test_slope_start_both_wheels_on_ground(bike, angle):
  physics = _physics(bike, {'kind': 'slope', 'angle': angle})
  m, d = physics.model.ptr, physics.data.ptr
  mujoco.mj_forward(m, d)
  assert physics.pitch() == pytest.approx(-np.radians(angle), abs=1e-9)
  ground = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, 'ground')
  tires = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f'bike/{w}_tire')
           for w in ('rear_wheel', 'front_wheel')]
  tires = [t for t in tires if t >= 0]  # a unicycle has one wheel
  for tire in tires:
    assert abs(mujoco.mj_geomDistance(m, d, ground, tire, 0.1, None)) < 1e-6
  for _ in range(25):  # let the contacts settle (0.05 s)
    mujoco.mj_step(m, d)
  touching = {g for c in d.contact[:d.ncon] for g in (c.geom1, c.geom2)}
  assert set(tires) <= touching
  assert physics.pitch() == pytest.approx(-np.radians(angle), abs=2e-3)


def test_stairs_go_down():
  physics = _physics(BIKES[0], {'kind': 'stairs', 'count': 3})
  model = physics.named.model
  names = [physics.model.id2name(i, 'geom') for i in range(physics.model.ngeom)]
  tops = [model.geom_pos[n][2] + model.geom_size[n][2]
          for n in names if n.startswith('step')]
  np.testing.assert_allclose(tops, [-0.15, -0.30])
  assert model.geom_pos['ground'][2] == pytest.approx(-0.45)


def _drops(cfg):
  return terrain_lib.build(cfg).features['steps']['edges']


def test_stairs_seed_draws_the_run_up_within_the_jitter():
  base = dict(kind='stairs', run_up=5.0, run_up_jitter=0.5)
  a, b = _drops({**base, 'seed': 3}), _drops({**base, 'seed': 3})
  c = _drops({**base, 'seed': 4})
  assert a == b and a != c          # same seed, same stairs; another moves them
  runs = [terrain_lib.stairs_run_up(s, 5.0, 0.5) for s in range(50)]
  assert 4.5 <= min(runs) < 4.6 and 5.4 < max(runs) <= 5.5
  for edges, seed in ((a, 3), (c, 4)):   # the flight moves as one, 0.8 m treads
    x0 = terrain_lib.stairs_run_up(seed, 5.0, 0.5)
    np.testing.assert_allclose(edges, x0 + 0.8 * np.arange(5))
  # No jitter: the nominal run-up whatever the seed; the built geometry
  # (first tread's box) follows the drawn run-up.
  assert _drops(dict(kind='stairs', seed=9)) == pytest.approx(
      5.0 + 0.8 * np.arange(5))
  physics = _physics(BIKES[0], {**base, 'seed': 4})
  box = physics.named.model
  assert (box.geom_pos['step1'][0] - box.geom_size['step1'][0]
          == pytest.approx(c[0]))
  assert (box.geom_pos['run_up'][0] + box.geom_size['run_up'][0]
          == pytest.approx(c[0]))
