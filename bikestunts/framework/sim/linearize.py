"""Linearized straight-rolling dynamics of a cycle, for the Whipple check.

The bicycle is settled in steady straight rolling, its one-step transition
matrix is taken by finite differences (`mujoco.mjd_transitionFD`) and the
continuous eigenvalues are log(eig(A)) / dt.

MuJoCo's free joint has its linear velocity in world axes, so a yaw
perturbation would also change the velocity relative to the heading; we
change variables to the frame-aligned linear velocity, after which x, y, yaw
and both wheel angles are cyclic and drop out exactly, leaving the roll and
steer modes (plus the neutral forward-speed mode and the stiff contact modes).
"""

from __future__ import annotations

import dataclasses
from typing import Optional

import mujoco
import numpy as np

from bikestunts.framework.sim import physics as physics_lib

P = physics_lib.P


@dataclasses.dataclass
class Modes:
  """Eigenvalues (1/s) of the roll-steer modes at one speed.

  Attributes:
    speed: Forward speed in m/s.
    weave: The weave eigenvalue with positive imaginary part, or None where
      the weave pair is real (below about 0.7 m/s).
    capsize: The capsize eigenvalue.
    castering: The castering eigenvalue.
    slow: All the slow roll-steer eigenvalues found, sorted by real part.
  """
  speed: float
  weave: Optional[complex]
  capsize: float
  castering: float
  slow: np.ndarray


def settle_rolling(physics: physics_lib.BikePhysics, speed: float,
                   duration: float = 0.3) -> None:
  """Settles the contacts in upright straight rolling at `speed`.

  The lateral states are held at zero and the speed at `speed` while the
  tires settle into the ground (an unstable bicycle cannot be left alone).
  """
  physics.set_rolling(speed)
  m, d = physics.model.ptr, physics.data.ptr
  adr = physics.model.jnt_qposadr[physics.root_joint_id()]
  dof = physics.model.jnt_dofadr[physics.root_joint_id()]
  steer_q = physics.model.jnt_qposadr[physics.model.name2id(P + 'steer',
                                                            'joint')]
  steer_v = physics.model.jnt_dofadr[physics.model.name2id(P + 'steer',
                                                           'joint')]
  wheels = [(physics.model.jnt_dofadr[physics.model.name2id(P + w, 'joint')],
             physics.wheel_radius(w)) for w in ('rear_wheel', 'front_wheel')]
  for _ in range(int(round(duration / physics.model.opt.timestep))):
    mujoco.mj_step(m, d)
    w, x, y, z = d.qpos[adr + 3:adr + 7]
    pitch = np.arctan2(2 * (w * y - z * x), 1 - 2 * (x * x + y * y))
    d.qpos[adr + 1] = 0.0
    d.qpos[adr + 3:adr + 7] = [np.cos(pitch / 2), 0, np.sin(pitch / 2), 0]
    d.qvel[dof + 0] = speed * np.cos(pitch)
    d.qvel[dof + 1] = 0.0
    d.qvel[dof + 3] = 0.0
    d.qvel[dof + 5] = 0.0
    d.qpos[steer_q] = 0.0
    d.qvel[steer_v] = 0.0
    for wheel_dof, radius in wheels:
      d.qvel[wheel_dof] = speed / radius
  mujoco.mj_forward(m, d)


def transition_matrix(physics: physics_lib.BikePhysics,
                      eps: float = 1e-6) -> np.ndarray:
  """Centred finite-difference transition matrix in MuJoCo's tangent space."""
  m, d = physics.model.ptr, physics.data.ptr
  n = 2 * m.nv + m.na
  a = np.zeros((n, n))
  mujoco.mjd_transitionFD(m, d, eps, True, a, None, None, None)
  return a


def _heading_frame_transform(physics) -> np.ndarray:
  """T with x_new = T x_old: world linear velocity -> frame-aligned velocity.

  For a small rotation dθ of the frame, R^T v = v - dθ × v0 to first order,
  so the new velocity rows pick up -[v0]× (as a function of dθ) ... written
  as +[v0]× dθ since -dθ × v0 = v0 × dθ.
  """
  nv = physics.model.nv
  dof = physics.model.jnt_dofadr[physics.root_joint_id()]
  t = np.eye(2 * nv)
  rot = physics.named.data.xmat[P].reshape(3, 3)
  v0 = rot.T @ physics.data.qvel[dof:dof + 3]
  vx, vy, vz = v0
  skew = np.array([[0, -vz, vy], [vz, 0, -vx], [-vy, vx, 0]])
  lin = slice(nv + dof, nv + dof + 3)
  t[lin, lin] = rot.T
  # Angular tangent components (local axes) are positions dof+3 .. dof+5.
  t[lin, dof + 3:dof + 6] = skew
  return t


def reduced_eigenvalues(physics: physics_lib.BikePhysics,
                        eps: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
  """Continuous eigenvalues with the cyclic coordinates removed.

  Returns:
    (eigenvalues, eigenvectors) of the reduced system; eigenvectors are in
    the reduced coordinates [z, roll, pitch, steer, all velocities].
  """
  nv = physics.model.nv
  dt = physics.model.opt.timestep
  a = transition_matrix(physics, eps)
  t = _heading_frame_transform(physics)
  a = t @ a @ np.linalg.inv(t)
  dof = physics.model.jnt_dofadr[physics.root_joint_id()]
  cyclic = {dof + 0, dof + 1, dof + 5}
  for wheel in ('rear_wheel', 'front_wheel'):
    cyclic.add(physics.model.jnt_dofadr[physics.model.name2id(P + wheel,
                                                              'joint')])
  keep = [i for i in range(2 * nv) if i not in cyclic]
  vals, vecs = np.linalg.eig(a[np.ix_(keep, keep)])
  lam = np.log(vals.astype(complex)) / dt
  return lam, vecs


def rolling_modes(physics: physics_lib.BikePhysics, speed: float,
                  settle_time: float = 0.3, max_rate: float = 60.0) -> Modes:
  """Weave, capsize and castering eigenvalues in straight rolling.

  Args:
    physics: A scene with the cycle on flat ground.
    speed: Forward speed, m/s.
    settle_time: Time to settle the contacts before linearizing, s.
    max_rate: Modes faster than this (1/s) are contact modes and ignored.

  Returns:
    The `Modes` at this speed.
  """
  settle_rolling(physics, speed, settle_time)
  lam, vecs = reduced_eigenvalues(physics)
  dof = physics.model.jnt_dofadr[physics.root_joint_id()]
  # Reduced coordinates: positions z, roll, pitch, steer; then velocities.
  roll_pos, steer_pos = 1, 3
  roll_vel = 4 + dof + 3
  forward_vel = 4 + dof + 0
  slow = []
  for k in np.flatnonzero(np.abs(lam) < max_rate):
    vec = vecs[:, k]
    lateral = np.abs(vec[[roll_pos, steer_pos, roll_vel]]).sum()
    if lateral < 10 * np.abs(vec[forward_vel]) * 1e-3:
      continue  # the neutral forward-speed mode
    slow.append(lam[k])
  slow = np.array(sorted(slow, key=lambda z: (z.real, z.imag)))
  complex_pair = [z for z in slow if z.imag > 1e-6]
  reals = np.array([z.real for z in slow if abs(z.imag) <= 1e-6])
  castering = float(reals.min())
  rest = np.sort(reals[reals != castering])
  if complex_pair:
    weave = complex(complex_pair[0])
    capsize = float(rest[-1]) if len(rest) else float('nan')
  else:
    weave = None
    # Below the weave's bifurcation the two weave roots are real and the
    # capsize root is the slow stable one nearest -3.
    capsize = float(rest[np.argmin(np.abs(rest + 3.1))]) if len(rest) else (
        float('nan'))
  return Modes(speed=speed, weave=weave, capsize=capsize,
               castering=castering, slow=slow)
