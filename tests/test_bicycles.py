"""Table-driven checks of every bike config in bikestunts/conf/bike/."""

import copy
import pathlib

import mujoco
import numpy as np
import pytest
import yaml

from bikestunts.framework.sim import bicycle
from bikestunts.framework.sim import physics as physics_lib
from bikestunts.framework.sim import scene

P = scene.BIKE_PREFIX
_CONF = pathlib.Path(bicycle.__file__).parents[2] / 'conf' / 'bike'
BIKES = {p.stem: yaml.safe_load(p.read_text())
         for p in sorted(_CONF.glob('*.yaml'))}

# Plausible total masses (kg) of the bare cycles (whipple: with rigid rider).
MASS_RANGE = {
    'road': (7.0, 12.0),
    'bmx': (9.0, 14.0),
    'high_wheeler': (15.0, 30.0),
    'unicycle': (3.0, 8.0),
    'whipple': (93.0, 95.0),
}
DRIVEN = [n for n, c in BIKES.items()
          if c.get('drive', {}).get('kind', 'chain') != 'none']
BRAKES = [(n, w) for n, c in BIKES.items()
          for w, t in c.get('brake_torque', {}).items() if t > 0]


def _physics(cfg):
  return physics_lib.BikePhysics.from_scene(scene.build(cfg, {'kind': 'flat'}))


def _hold_in_air(physics):
  """Holds the frame still in the air: no gravity, huge root damping.

  Implicit integration keeps the damping stable; what the drivetrain or a
  brake does to the frame moves it by a negligible amount.
  """
  physics.model.opt.gravity[:] = 0.0
  adr = physics.model.jnt_dofadr[physics.root_joint_id()]
  physics.model.dof_damping[adr:adr + 6] = 1e7
  physics.root_qpos()[2] += 1.0
  physics.forward()


def test_all_bikes_present():
  assert set(MASS_RANGE) <= set(BIKES)


@pytest.mark.parametrize('name', sorted(BIKES))
def test_rest_contacts_and_mass(name):
  cfg = BIKES[name]
  spec = bicycle.BicycleSpec.from_config(cfg)
  physics = _physics(cfg)
  mass = bicycle.total_mass(spec)
  lo, hi = MASS_RANGE[name]
  assert lo <= mass <= hi
  np.testing.assert_allclose(
      physics.named.model.body_subtreemass[P + 'frame'], mass, rtol=1e-9)

  # Standing upright on flat ground is an unstable equilibrium: started with
  # a 0.05 rad lean (more than the flat cylinder treads right by themselves),
  # every free cycle here is past 0.4 rad after 1 s. A hand on the saddle is
  # modelled as heavy damping of the root's three rotations (tipping then
  # takes minutes) while the translations stay free, so the tires alone must
  # carry the cycle's weight; that is what we check at 1 s.
  adr = physics.model.jnt_dofadr[physics.root_joint_id()]
  physics.model.dof_damping[adr + 3:adr + 6] = 1e5
  physics.set_rolling(0.0, roll=0.05)
  while physics.data.time < 1.0:
    physics.step()
  tires = {physics.model.name2id(P + f'{w}_tire', 'geom'): w
           for w in ('rear_wheel', 'front_wheel')
           if physics.has_joint(w)}
  touching, normal = set(), 0.0
  force = np.zeros(6)
  for i, con in enumerate(physics.data.contact):
    for geom in (con.geom1, con.geom2):
      if geom in tires:
        touching.add(tires[geom])
        mujoco.mj_contactForce(physics.model.ptr, physics.data.ptr, i, force)
        normal += force[0]
  assert touching == set(tires.values())
  weight = mass * -physics.model.opt.gravity[2]
  assert normal == pytest.approx(weight, rel=1e-5)  # at rest: 1e-7 measured
  assert abs(physics.roll() - 0.05) < 0.01
  assert abs(physics.pitch()) < 0.02


def _turn_crank(physics, torque, duration=0.3):
  """Drives the crank with a torque; returns (Δcrank, Δdriven wheel)."""
  wheel = physics.driven_wheel()
  q0 = physics.named.data.qpos[[P + 'crank', P + wheel]].copy()
  physics.named.data.qfrc_applied[P + 'crank'] = torque
  t_end = physics.data.time + duration
  while physics.data.time < t_end:
    physics.step()
  return physics.named.data.qpos[[P + 'crank', P + wheel]] - q0


@pytest.mark.parametrize('name', DRIVEN)
def test_drivetrain_ratio(name):
  cfg = BIKES[name]
  physics = _physics(cfg)
  _hold_in_air(physics)
  expected = (cfg['drive']['gear_ratio'] if cfg['drive']['kind'] == 'chain'
              else 1.0)
  assert physics.gear_ratio() == pytest.approx(expected, rel=1e-9)
  d_crank, d_wheel = _turn_crank(physics, 50.0)  # a hard pedal stroke
  assert d_crank > 0.5  # rad
  assert d_wheel / d_crank == pytest.approx(expected, rel=0.01)

  # dm_control's step() reuses the previous forward pass, so recompute it
  # after changing the chain state and velocities.
  physics.set_chain(False)
  physics.data.qvel[:] = 0.0
  physics.forward()
  d_crank, d_wheel = _turn_crank(physics, 1.0)  # crank alone: light
  assert d_crank > 0.5
  assert abs(d_wheel) < 1e-3 * d_crank

  physics.set_chain(True)  # re-engages at the current angles, no snap
  physics.data.qvel[:] = 0.0
  physics.forward()
  d_crank, d_wheel = _turn_crank(physics, 50.0)
  assert d_wheel / d_crank == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize('name,wheel', BRAKES)
def test_brake_deceleration(name, wheel):
  cfg = BIKES[name]
  physics = _physics(cfg)
  _hold_in_air(physics)
  if physics.has_joint('crank'):
    physics.set_chain(False)  # decelerate the wheel alone
  limit = cfg['brake_torque'][wheel]
  assert physics.brake_limit(wheel) == limit
  assert physics.set_brake(wheel, 10 * limit) == limit  # clipped
  torque = physics.set_brake(wheel, 0.1 * limit)
  inertia = cfg[f'{wheel}_wheel']['inertia'][1]
  decel = torque / inertia
  joint = P + f'{wheel}_wheel'
  omega0 = 30.0
  duration = 0.5 * omega0 / decel  # stop well before the wheel stops
  physics.named.data.qvel[joint] = omega0
  physics.forward()
  t0 = physics.data.time
  while physics.data.time - t0 < duration:
    physics.step()
  measured = (omega0 - physics.named.data.qvel[joint][0]) / (
      physics.data.time - t0)
  assert measured == pytest.approx(decel, rel=0.03)


def _bad(name, edit):
  cfg = copy.deepcopy(BIKES[name])
  edit(cfg)
  return cfg


@pytest.mark.parametrize('cfg,key', [
    (_bad('road', lambda c: c.update(spokes=32)), 'spokes'),
    (_bad('bmx', lambda c: c['rear_wheel'].update(rim='alloy')), 'rim'),
    (_bad('unicycle', lambda c: c['drive'].update(wheel='front')),
     'drive.wheel'),
    (_bad('road', lambda c: c['front_wheel'].update(tire_shape='torus')),
     'front_wheel.tire_shape'),
])
def test_bad_config_raises(cfg, key):
  with pytest.raises(ValueError, match=key):
    scene.build(cfg, {'kind': 'flat'})
