"""The rollout section of `bikestunts-bench`: framework loop vs a bare loop.

On the default task (balance_steer: road bike, adult rider, flat ground) a
fixed hand-tuned PD steering policy rides whole episodes. Timed:

- framework: `rollout.run_episode` (the search's loop: `BikeTask` before_step
  / after_step / reward / termination, `RiderControl`, the states);
- bare: what a minimal hand-written script must do each control step for the
  same behaviour: the 4 observations straight from qpos/qvel, the same
  policy, the handlebar and crank targets, the same compiled IK
  (`pose.solve_into`, as `RiderControl.apply` calls it: the rider is part
  of the simulated system), the servo targets into `data.ctrl`
  and `mujoco.mj_step(m, d, substeps)`; no task, state, reward or
  termination code. Both start from the same `initialize_episode` state
  (the reset is timed in both);
- physics only: `mujoco.mj_step(m, d, substeps)` with the servo targets held.

The two loops are checked to follow the same trajectory (the observations
agree to rounding: roll is read from the quaternion in the bare loop and from
xmat in the framework).

A second measurement evaluates one generation of N candidates (the PD policy
with slightly different gains, one episode each) with `mujoco.batch` (all
candidates stepped in lockstep on a thread pool; the per-step Python work,
observations, policy and IK, stays serial in this process) against the
`ProcessEvaluator` (each worker process runs `rollout.run_episode`).
"""

from __future__ import annotations

import math
import time
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence

import mujoco
import numpy as np

from bikestunts.tasks import actions as actions_lib
from bikestunts.framework.search import evaluators
from bikestunts.framework.rider import controllers
from bikestunts.framework.rider import pose as pose_lib
from bikestunts.tasks import rollout

SECTION = 'bench:rollout'
# (roll, roll rate) of the balance law, then the handlebar tracking gain.
GAINS = (controllers.LeanSteer.roll_gain, controllers.LeanSteer.roll_rate_gain,
         8.0)


def default_config() -> dict:
  """The composed `train` config (default task) as a plain dict."""
  from hydra import compose, initialize_config_module  # pylint: disable=g-import-not-at-top
  from omegaconf import OmegaConf  # pylint: disable=g-import-not-at-top
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train')
  return OmegaConf.to_container(cfg, resolve=True)


def pd_action(gains: Sequence[float], handlebar: float, roll: float,
              roll_rate: float) -> float:
  """Normalized steer-rate action of the hand PD balance policy.

  Steers into the lean (`controllers.LeanSteer`, unbounded): handlebar
  target -(k_roll roll + k_rate roll_rate), tracked at rate k_bar x error,
  over the action's ±3 rad/s range.
  """
  k_roll, k_rate, k_bar = gains
  target = controllers.LeanSteer(k_roll, k_rate, None)(roll, roll_rate)
  u = k_bar * (target - handlebar) / 3.0
  return min(max(u, -1.0), 1.0)


class HandPD:
  """`pd_action` as a framework policy over [handlebar, handlebar_error,
  roll, roll_rate].

  Args:
    gains: (k_roll, k_rate, k_bar).
    scales: Per-observation scale the task divides by (`State.scale`);
      the policy multiplies it back to act on physical values.
    record: If a list, every (unscaled) observation is appended to it.
  """

  def __init__(self, gains: Sequence[float] = GAINS,
               scales: Sequence[float] = (1.0, 1.0, 1.0, 1.0),
               record: Optional[list] = None):
    self.gains = tuple(float(g) for g in gains)
    self.scales = tuple(float(s) for s in scales)
    self.record = record

  def act(self, t: float, obs: np.ndarray) -> np.ndarray:
    del t
    # On Python floats: the same products as an array's, without numpy's
    # per-call cost on 4 values (the task passes a float array).
    handlebar, _, roll, roll_rate = obs = [
        x * s for x, s in zip(obs.tolist(), self.scales)]
    if self.record is not None:
      self.record.append(np.array(obs))
    return np.fromiter([pd_action(self.gains, handlebar, roll, roll_rate)],
                       float, 1)


def obs_scales(task) -> List[float]:
  """What the task divides each observation by (1 where unscaled)."""
  return [float(getattr(s, 'scale', 1.0)) for s in task._states]  # pylint: disable=protected-access


class _Layout:
  """Addresses and constants the bare loop needs, read once (untimed)."""

  def __init__(self, task, physics):
    ctl = task.control
    m = physics.model.ptr
    ix = physics._ix  # pylint: disable=protected-access
    self.steer, self.crank = ix['qpos']['steer'], ix['qpos']['crank']
    root = physics.root_joint_id()
    self.qa, self.da = int(m.jnt_qposadr[root]), int(m.jnt_dofadr[root])
    self.driven = ctl._driven_dof  # pylint: disable=protected-access
    self.radius = ctl._driven_radius  # pylint: disable=protected-access
    self.scale = 1.0 / (self.radius * ctl._ratio)  # pylint: disable=protected-access
    self.gain, self.max_lead = ctl.speed_gain, ctl.max_lead
    self.dt, self.nsub = task.spec.control_dt, ctl.substeps
    self.names = ctl._joint_names  # pylint: disable=protected-access
    self.ids = ctl._ctrl_ids  # pylint: disable=protected-access
    self.lead = ctl._velocity_lead  # pylint: disable=protected-access
    # The IK as RiderControl.apply calls it: its constants and the default
    # pose as floats, made once.
    self.constants = ctl._ik_constants  # pylint: disable=protected-access
    self.base_floats = ctl._default  # pylint: disable=protected-access
    self.lead_now = ctl._lead_now  # pylint: disable=protected-access
    self.lead_prev = ctl._lead_prev  # pylint: disable=protected-access
    self.limit = actions_lib.HANDLEBAR_LIMIT
    lo, hi = task._actions[0].low, task._actions[0].high  # pylint: disable=protected-access
    self.rate_lo, self.rate_span = lo, hi - lo


def bare_episode(task, physics, gains: Sequence[float], seed: int, steps: int,
                 record: Optional[list] = None) -> int:
  """The hand-written loop: same initial state, policy, IK and physics.

  Returns the number of control steps run (`steps`: no termination check).
  """
  task._random = np.random.RandomState(seed)  # pylint: disable=protected-access
  task.initialize_episode(physics)  # the same reset as run_episode
  lay = _Layout(task, physics)
  schedule = task._schedules['handlebar']  # pylint: disable=protected-access
  wheel_speed = task.targets.wheel_speed
  m, d = physics.model.ptr, physics.data.ptr
  qpos, qvel, ctrl = d.qpos, d.qvel, d.ctrl
  qa, da, dt = lay.qa, lay.da, lay.dt
  solve, c, n = pose_lib.solve_into, lay.constants, len(lay.names)
  px, py, pz, phi, psi, chi, pitch, elbow, knee, foot = lay.base_floats
  points = np.empty((2, 7, 3))
  w = np.zeros(3)
  handlebar, crank_ref, previous, seg = 0.0, None, None, 0
  desired = schedule[0][1]
  for k in range(steps):
    t = k * dt
    while seg + 1 < len(schedule) and schedule[seg + 1][0] <= t:
      seg += 1
      desired = schedule[seg][1]
    steer = float(qpos[lay.steer])
    qw, qx, qy, qz = qpos[qa + 3:qa + 7]
    roll = math.atan2(2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy))
    yaw = math.atan2(2 * (qx * qy + qw * qz), 1 - 2 * (qy * qy + qz * qz))
    mujoco.mju_rotVecQuat(w, qvel[da + 3:da + 6], qpos[qa + 3:qa + 7])
    roll_rate = float(w[0] * math.cos(yaw) + w[1] * math.sin(yaw))
    if record is not None:
      record.append(np.array([steer, steer - desired, roll, roll_rate]))
    u = pd_action(gains, steer, roll, roll_rate)
    rate = lay.rate_lo + (u + 1.0) * 0.5 * lay.rate_span
    handlebar = min(max(handlebar + rate * dt, -lay.limit), lay.limit)
    crank = float(qpos[lay.crank])
    omega = (wheel_speed + lay.gain * (wheel_speed - qvel[lay.driven]
                                       * lay.radius)) * lay.scale
    ref = (crank if crank_ref is None else crank_ref) + omega * dt
    crank_ref = min(max(ref, crank - lay.max_lead), crank + lay.max_lead)
    q = np.empty(n)
    solve(c, px, py, pz, phi, psi, chi, pitch, handlebar, crank_ref, elbow,
          knee, foot, q, points)
    ctrl[lay.ids] = q if previous is None else (lay.lead_now * q
                                                - lay.lead_prev * previous)
    previous = q
    mujoco.mj_step(m, d, lay.nsub)
  return steps


def physics_only(task, physics, seed: int, steps: int,
                 segment: int = 100) -> float:
  """Seconds for `steps` mj_step(m, d, substeps) calls with held servo
  targets, restarting from the episode's initial state every `segment`."""
  m, d = physics.model.ptr, physics.data.ptr
  elapsed, done = 0.0, 0
  while done < steps:
    task._random = np.random.RandomState(seed)  # pylint: disable=protected-access
    task.initialize_episode(physics)
    task.control.apply(task.targets.command())
    nsub, count = task.control.substeps, min(segment, steps - done)
    t0 = time.perf_counter()
    for _ in range(count):
      mujoco.mj_step(m, d, nsub)
    elapsed += time.perf_counter() - t0
    done += count
  return elapsed


def check_same_trajectory(task, physics, seed: int, steps: int) -> float:
  """Largest |observation difference| between the loops over `steps`."""
  framework: list = []
  horizon = task.spec.horizon
  task.spec.horizon = steps
  try:
    rollout.run_episode(task, physics,
                        HandPD(GAINS, obs_scales(task), framework), seed)
  finally:
    task.spec.horizon = horizon
  bare: list = []
  bare_episode(task, physics, GAINS, seed, len(framework), bare)
  return float(np.max(np.abs(np.array(framework) - np.array(bare))))


def _timed(fn: Callable[[], int]):
  """(steps, wall seconds, CPU seconds of this process) of fn()."""
  w0, c0 = time.perf_counter(), time.process_time()
  steps = fn()
  return steps, time.perf_counter() - w0, time.process_time() - c0


def bench_loops(cfg: Mapping[str, Any], steps: int, seeds: Sequence[int],
                repeats: int, check_steps: int) -> dict:
  """Framework vs bare vs physics-only control steps per second.

  Every repeat runs one episode of each loop per seed, interleaved (so that
  load from other jobs hits both alike); rates are the medians over repeats
  and the ratio is the median of the per-repeat ratios.
  """
  task, physics = rollout.build(cfg)
  task.spec.horizon = steps
  diff = check_same_trajectory(task, physics, seeds[0],
                               min(check_steps, steps))
  fw, bare, fw_cpu, bare_cpu, phys, ratio, ratio_cpu = ([] for _ in range(7))
  lengths = []
  for _ in range(repeats):
    sums = np.zeros(5)
    for seed in seeds:
      episode = []

      def framework(seed=seed, episode=episode):
        policy = HandPD(GAINS, obs_scales(task))
        episode.append(rollout.run_episode(task, physics, policy, seed,
                                           report_outcomes=False))
        return episode[-1].steps
      n, wall, cpu = _timed(framework)
      lengths.append(n)
      _, bwall, bcpu = _timed(
          lambda seed=seed, n=n: bare_episode(task, physics, GAINS, seed, n))
      sums += (n, wall, cpu, bwall, bcpu)
    n, wall, cpu, bwall, bcpu = sums
    fw.append(n / wall)
    fw_cpu.append(n / cpu)
    bare.append(n / bwall)
    bare_cpu.append(n / bcpu)
    ratio.append(bwall / wall)
    ratio_cpu.append(bcpu / cpu)
    phys.append(n / physics_only(task, physics, seeds[0], int(n)))
  med = lambda x: float(np.median(x))
  return dict(steps=steps, seeds=list(seeds), repeats=repeats,
              episode_steps=lengths, check_steps=min(check_steps, steps),
              max_obs_diff=diff, framework=med(fw), bare=med(bare),
              framework_cpu=med(fw_cpu), bare_cpu=med(bare_cpu),
              ratio=med(ratio), ratio_cpu=med(ratio_cpu), physics=med(phys),
              substeps=task.control.substeps, control_dt=task.spec.control_dt)


# ---- one generation: mujoco.batch vs ProcessEvaluator ----------------------
_CACHE: Dict[str, Any] = {}


class EpisodeOfPD:
  """Picklable objective: one `run_episode` of `HandPD(candidate)`.

  Args:
    cfg: Plain composed config.
    steps: Episode length (overrides the task's horizon).
  """

  def __init__(self, cfg: Mapping[str, Any], steps: int):
    self.cfg, self.steps = cfg, int(steps)

  def __call__(self, candidate, generation_seed):
    if 'built' not in _CACHE:
      _CACHE['built'] = rollout.build(self.cfg)
    task, physics = _CACHE['built']
    task.spec.horizon = self.steps
    policy = HandPD(candidate, obs_scales(task))
    episode = rollout.run_episode(task, physics, policy,
                                  generation_seed)
    return episode.ret, {'steps': episode.steps}


def batch_generation(task, physics, gains: np.ndarray, seed: int, steps: int,
                     nthread: int, record: Optional[list] = None):
  """All candidates from one initial state in lockstep with `mujoco.batch`.

  Per control step: observations of every simulation from the batch's
  qpos/qvel (vectorized), the PD policy (vectorized), then `pose.solve_into` for
  each simulation in turn (serial Python), servo targets written into the
  batch's ctrl, and one `Batch.step(nstep=substeps)` on `nthread` threads.

  Returns:
    The number of candidate control steps run.
  """
  import mujoco.batch  # pylint: disable=g-import-not-at-top,redefined-outer-name
  task._random = np.random.RandomState(seed)  # pylint: disable=protected-access
  task.initialize_episode(physics)
  lay = _Layout(task, physics)
  m, d = physics.model.ptr, physics.data.ptr
  nsim = len(gains)
  batch = mujoco.batch.Batch(m, nsim, nthread)
  spec = mujoco.mjtState.mjSTATE_INTEGRATION
  row = np.empty(mujoco.mj_stateSize(m, spec))
  mujoco.mj_getState(m, d, row, spec)
  batch.state[:] = row
  qpos, qvel, ctrl = batch.bind('qpos'), batch.bind('qvel'), batch.bind('ctrl')
  schedule = task._schedules['handlebar']  # pylint: disable=protected-access
  wheel_speed = task.targets.wheel_speed
  k_roll, k_rate, k_bar = (np.asarray(gains, float)[:, i] for i in range(3))
  qa, da, dt, names = lay.qa, lay.da, lay.dt, lay.names
  handlebar = np.zeros(nsim)
  crank_ref, previous = None, None
  q = np.empty((nsim, len(names)))
  points = np.empty((2, 7, 3))  # the IK's limb points (unused)
  seg, desired = 0, schedule[0][1]
  for k in range(steps):
    t = k * dt
    while seg + 1 < len(schedule) and schedule[seg + 1][0] <= t:
      seg += 1
      desired = schedule[seg][1]
    steer = qpos[:, lay.steer]
    qw, qx, qy, qz = qpos[:, qa + 3:qa + 7].T
    roll = np.arctan2(2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy))
    yaw = np.arctan2(2 * (qx * qy + qw * qz), 1 - 2 * (qy * qy + qz * qz))
    # World angular velocity: the local one rotated by the quaternion.
    u_vec, v = qpos[:, qa + 4:qa + 7], qvel[:, da + 3:da + 6]
    c1 = np.cross(u_vec, v)
    world = v + 2 * (qw[:, None] * c1 + np.cross(u_vec, c1))
    roll_rate = world[:, 0] * np.cos(yaw) + world[:, 1] * np.sin(yaw)
    if record is not None:
      record.append(np.stack([steer, steer - desired, roll, roll_rate], 1))
    u = np.clip(k_bar * (-(k_roll * roll + k_rate * roll_rate) - steer) / 3.0,
                -1.0, 1.0)
    rate = lay.rate_lo + (u + 1.0) * 0.5 * lay.rate_span
    handlebar = np.clip(handlebar + rate * dt, -lay.limit, lay.limit)
    crank = qpos[:, lay.crank]
    omega = (wheel_speed + lay.gain * (wheel_speed - qvel[:, lay.driven]
                                       * lay.radius)) * lay.scale
    ref = (crank if crank_ref is None else crank_ref) + omega * dt
    crank_ref = np.clip(ref, crank - lay.max_lead, crank + lay.max_lead)
    for i in range(nsim):  # the serial part: IK per simulation
      pose_lib.solve_into(lay.constants, *lay.base_floats[:7],
                          float(handlebar[i]), float(crank_ref[i]),
                          *lay.base_floats[7:], q[i], points)
    ctrl[:, lay.ids] = q if previous is None else (lay.lead_now * q
                                                   - lay.lead_prev * previous)
    previous = q.copy()
    batch.step(nstep=lay.nsub)
  return nsim * steps


def candidate_gains(count: int, seed: int = 0) -> np.ndarray:
  """`count` PD gain triples within ±10% of `GAINS` (the first is GAINS)."""
  rng = np.random.RandomState(seed)
  gains = np.array(GAINS) * rng.uniform(0.9, 1.1, (count, 3))
  gains[0] = GAINS
  return gains


def bench_generation(cfg: Mapping[str, Any], candidates: int, steps: int,
                     repeats: int, workers: int = 2) -> dict:
  """Candidate control steps per second of one generation, per back-end.

  Back-ends: `mujoco.batch` on `workers` threads and on 1; the
  `ProcessEvaluator` with `workers` processes (pool started and each worker's
  scene built before timing); serial `run_episode` in this process. Each
  repeat times every back-end once, in turn; medians over repeats.
  """
  gains = candidate_gains(candidates)
  seed = rollout.episode_seeds(0, 1)[0]
  task, physics = rollout.build(cfg)
  task.spec.horizon = steps
  objective = EpisodeOfPD(cfg, steps)
  # Batch simulation 0 vs the framework on the same candidate.
  record: list = []
  batch_generation(task, physics, gains[:2], seed, min(steps, 300), workers,
                   record)
  framework: list = []
  task.spec.horizon = min(steps, 300)
  rollout.run_episode(task, physics,
                      HandPD(gains[0], obs_scales(task), framework), seed)
  task.spec.horizon = steps
  n = min(len(framework), len(record))
  diff = float(np.max(np.abs(np.array(framework[:n])
                             - np.array(record[:n])[:, 0])))
  total = candidates * steps
  rates: Dict[str, List[float]] = {'batch': [], 'batch_1thread': [],
                                   'process': [], 'serial': []}
  with evaluators.ProcessEvaluator(workers=workers) as pool:
    pool.map(objective, [gains[0]] * workers, seed)  # start and build
    for _ in range(repeats):
      t0 = time.perf_counter()
      batch_generation(task, physics, gains, seed, steps, workers)
      rates['batch'].append(total / (time.perf_counter() - t0))
      t0 = time.perf_counter()
      batch_generation(task, physics, gains, seed, steps, 1)
      rates['batch_1thread'].append(total / (time.perf_counter() - t0))
      t0 = time.perf_counter()
      values = pool.map(objective, list(gains), seed)
      rates['process'].append(total / (time.perf_counter() - t0))
      t0 = time.perf_counter()
      for g in gains:
        rollout.run_episode(task, physics, HandPD(g, obs_scales(task)), seed)
      rates['serial'].append(total / (time.perf_counter() - t0))
    steps_run = [info['steps'] if info else None for info in pool.last_infos]
  out = {k: float(np.median(v)) for k, v in rates.items()}
  out.update(candidates=candidates, steps=steps, repeats=repeats,
             workers=workers, max_obs_diff=diff, check_steps=n,
             episode_steps=steps_run, returns=[float(v) for v in values])
  return out


def render_section(loops: dict, generation: Optional[dict],
                   command: str, machine: str, versions: str) -> str:
  """Markdown of the rollout section (between its markers)."""
  r = loops
  lines = [
      f'<!-- {SECTION} -->',
      '## Framework rollout rate vs a bare loop',
      '',
      'Default task (balance_steer: road bike, adult rider, flat ground, '
      f'{r["substeps"]} physics steps of '
      f'{1000 * r["control_dt"] / r["substeps"]:.3g} ms per '
      f'{1000 * r["control_dt"]:g} ms control step), a '
      'fixed hand PD steering policy (observations [handlebar, '
      'handlebar_error, roll, roll_rate]; normalized steer rate '
      '`clip(8 (-(3 roll + 0.8 roll_rate) - handlebar) / 3, -1, 1)`), which '
      f'rides whole episodes; {r["steps"]}-step episodes from seeds '
      f'{r["seeds"]}, the framework and bare episodes of each seed '
      f'interleaved; median of {r["repeats"]} repeats.',
      '',
      '- framework: `rollout.run_episode` (BikeTask before_step / after_step '
      '/ reward / termination, RiderControl, the states accessors), the '
      'search\'s loop.',
      '- bare: a hand-written loop doing only what the same behaviour '
      'needs: the 4 observations from qpos/qvel, the same policy, handlebar '
      'and crank targets, the same `pose.solve_into` IK, servo targets into '
      '`data.ctrl`, `mujoco.mj_step(m, d, substeps)`; no task, state, reward '
      'or termination code (`bikestunts/framework/bench/rollout.py`).',
      f'- Same trajectory: over the first {r["check_steps"]} control steps '
      f'the observations of the two loops differ by at most '
      f'{r["max_obs_diff"]:.1e} (rounding: the bare loop reads roll from the '
      'quaternion, the framework from xmat).',
      '- physics only: `mujoco.mj_step(m, d, substeps)` with the servo '
      'targets held, from the initial state every 100 control steps.',
      '- CPU-time columns use `time.process_time()` (this process\'s CPU '
      'time), less sensitive than wall time to the other jobs on the '
      'machine.',
      machine,
      versions,
      f'- Command: `{command}`',
      '',
      '| loop | control steps/s (wall) | control steps/s (CPU time) |',
      '|---|---:|---:|',
      f'| framework (`rollout.run_episode`) | {r["framework"]:,.0f} | '
      f'{r["framework_cpu"]:,.0f} |',
      f'| bare loop (same policy, IK, mj_step) | {r["bare"]:,.0f} | '
      f'{r["bare_cpu"]:,.0f} |',
      f'| physics only (mj_step, held ctrl) | {r["physics"]:,.0f} | |',
      f'| **framework / bare** | **{r["ratio"]:.2f}** | '
      f'**{r["ratio_cpu"]:.2f}** |',
      '',
      'Target (issue 11): framework / bare >= 0.9.',
  ]
  if generation:
    g = generation
    best = max(('batch', 'process'), key=lambda k: g[k])
    lines += [
        '',
        '### One generation: `mujoco.batch` lockstep vs the process pool',
        '',
        f'{g["candidates"]} candidates (the PD policy with gains within '
        f'±10%), one {g["steps"]}-step episode each from the same initial '
        f'state; candidate control steps per second, median of '
        f'{g["repeats"]} repeats (back-ends timed in turn).',
        '',
        f'- batch: `mujoco.batch.Batch(model, nsim={g["candidates"]}, '
        f'nthread={g["workers"]})`; per control step the observations and '
        'policy of all simulations vectorized in numpy, then `pose.solve_into` '
        'for each simulation in turn (serial, in this process), ctrl '
        'written, one `Batch.step(nstep=substeps)`. Bare-loop logic, no task '
        f'framework. Simulation 0 matches `run_episode` to '
        f'{g["max_obs_diff"]:.1e} over {g["check_steps"]} steps.',
        f'- process: `ProcessEvaluator(workers={g["workers"]})` (default 4 '
        'chunks per worker) running `rollout.run_episode` (pool started '
        'and scenes built before timing).',
        '- serial: `rollout.run_episode` for each candidate in this process.',
        '',
        '| back-end | candidate control steps/s |',
        '|---|---:|',
        f'| mujoco.batch, {g["workers"]} threads | {g["batch"]:,.0f} |',
        f'| mujoco.batch, 1 thread | {g["batch_1thread"]:,.0f} |',
        f'| ProcessEvaluator, {g["workers"]} workers | {g["process"]:,.0f} |',
        f'| serial run_episode | {g["serial"]:,.0f} |',
        '',
        f'Faster here: **{best}** '
        f'({g[best] / min(g["batch"], g["process"]):.2f}x). Batch '
        f'{g["workers"]} threads / 1 thread = '
        f'{g["batch"] / g["batch_1thread"]:.2f}; process pool / serial = '
        f'{g["process"] / g["serial"]:.2f}; batch 1 thread / serial = '
        f'{g["batch_1thread"] / g["serial"]:.2f}.',
        '',
        'Reading: under `mujoco.batch` only `Batch.step` runs on the '
        'threads; the observations, policy and one `pose.solve_into` per '
        'simulation stay serial Python in one process (a quarter to a '
        'third of the '
        'bare loop\'s time per control step, see above), so the batch can '
        'at best parallelize the physics part, and the 1-thread / 2-thread '
        'ratio shows how much of the second core it actually got. Its lead '
        'over serial `run_episode` at 1 thread comes from running the bare '
        'loop\'s logic (the framework / bare ratio above), not from lockstep '
        'stepping. The process pool parallelizes everything (IK included) '
        'but needs free cores: with the machine loaded (load average above '
        'the core count) its workers compete with the other jobs. Using the '
        'batch for training would mean re-implementing `BikeTask` '
        'observations, termination, rewards, command schedules, brakes and '
        'seat weld per simulation over the batch\'s (nsim, ...) arrays '
        '(a persistent batch with `stage=mjSTAGE_VEL` keeps xmat/cvel '
        'current for the state accessors), plus per-candidate episode '
        'lengths and K initial states; it is not integrated.',
    ]
  lines.append(f'<!-- /{SECTION} -->')
  return '\n'.join(lines) + '\n'
