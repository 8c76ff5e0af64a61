"""This code against an older commit, timed in one run, interleaved.

`compare(ref)` unpacks commit `ref` of this repository (`git archive`) into
a temporary folder and starts two timing workers (`bench/worker.py`): one
importing that checkout, one importing this one. The two take turns
segment by segment (which goes first alternates), so a slow spell of the
machine falls on both alike. The machine's speed drifts by up to 2x within
minutes; only ratios of work timed side by side mean anything here.

Reported per case: each version's best and median segment (control steps
per second) and the median of the per-pair ratios new / old.
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import sys
import tarfile
import tempfile
from typing import Dict, Iterator, List, Sequence

import numpy as np

from bikestunts.framework.bench import cycles

SECTION = 'bench:baseline'
WORKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'worker.py')
# The source root of this checkout (bikestunts/framework/bench/ -> root).
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))


class Worker:
  """A worker process timing the code under `root`."""

  def __init__(self, root: str):
    env = dict(os.environ, PYTHONPATH=root)
    self.process = subprocess.Popen(
        [sys.executable, WORKER, root], stdin=subprocess.PIPE,
        stdout=subprocess.PIPE, text=True, env=env, cwd=root)
    hello = self._read()
    self.package = hello['package']
    if not self.package.startswith(os.path.abspath(root)):
      self.close()
      raise RuntimeError(f'the worker for {root} imported bikestunts from '
                         f'{self.package}')

  def _read(self) -> dict:
    line = self.process.stdout.readline()
    if not line:
      raise RuntimeError(f'timing worker exited (code {self.process.poll()})')
    return json.loads(line)

  def run(self, **request) -> dict:
    """Sends one request; returns the reply (raises on a worker error)."""
    self.process.stdin.write(json.dumps(request) + '\n')
    self.process.stdin.flush()
    reply = self._read()
    if 'error' in reply:
      raise RuntimeError(f'timing worker ({self.package}): {reply["error"]}')
    return reply

  def close(self) -> None:
    with contextlib.suppress(Exception):
      self.process.stdin.write(json.dumps(dict(kind='quit')) + '\n')
      self.process.stdin.flush()
    self.process.wait(timeout=30)


@contextlib.contextmanager
def checkout(ref: str) -> Iterator[str]:
  """Commit `ref` of this repository unpacked in a temporary folder."""
  with tempfile.TemporaryDirectory(prefix='bikestunts-baseline-') as folder:
    archive = os.path.join(folder, 'src.tar')
    try:
      subprocess.run(['git', 'archive', '--format=tar', '-o', archive, ref],
                     cwd=ROOT, check=True, capture_output=True, text=True)
    except subprocess.CalledProcessError as e:
      raise ValueError(f'baseline={ref}: not a commit of {ROOT} '
                       f'({e.stderr.strip()})') from e
    with tarfile.open(archive) as tar:
      tar.extractall(os.path.join(folder, 'src'), filter='data')
    yield os.path.join(folder, 'src')


def commit_of(ref: str) -> str:
  """The abbreviated commit hash of `ref` (or of this tree for 'HEAD')."""
  return subprocess.run(['git', 'rev-parse', '--short', ref], cwd=ROOT,
                        check=True, capture_output=True, text=True
                        ).stdout.strip()


def _requests(bikes: Sequence[str], rider_steps: int, rollouts: int,
              speed: float) -> List[dict]:
  cases = [dict(kind='rider', bike=b, steps=rider_steps, speed=speed)
           for b in bikes]
  for search in (True, False):
    cases += [dict(kind='rollout', seed=s, search=search)
              for s in range(rollouts)]
  return cases


def _case_name(request: dict) -> str:
  if request['kind'] == 'rider':
    return f"rider: {request['bike']}"
  return ('rollout: balance_steer, as the search runs it' if request['search']
          else 'rollout: balance_steer, every outcome measured (eval)')


def compare(ref: str, bikes: Sequence[str], rounds: int = 20,
            rider_steps: int = 100, rollouts: int = 1,
            speed: float = 4.0) -> Dict[str, dict]:
  """Times this code against commit `ref`, interleaved.

  Args:
    ref: The baseline commit (any git ref).
    bikes: Bike configs for the rider cases.
    rounds: Timed segments per case and version.
    rider_steps: Control steps per rider segment.
    rollouts: Rollout episodes (seeds 0..n-1) per round.
    speed: Rolling start speed of the rider cases, m/s.

  Returns:
    Per case name: old/new best and median control steps/s, the median
    new/old rate ratio, the timesteps, and whether the checks agreed.
  """
  requests = _requests(bikes, rider_steps, rollouts, speed)
  with checkout(ref) as old_root:
    old, new = Worker(old_root), Worker(ROOT)
    try:
      for r in requests:  # warm-up round (imports, scene builds), untimed
        old.run(**r)
        new.run(**r)
      samples = {_case_name(r): dict(old=[], new=[], same=True)
                 for r in requests}
      for k in range(rounds):
        for r in requests:
          pair = (old, new) if k % 2 == 0 else (new, old)
          replies = {id(w): w.run(**r) for w in pair}
          a, b = replies[id(old)], replies[id(new)]
          s = samples[_case_name(r)]
          s['old'].append(a['seconds'] / a['steps'])
          s['new'].append(b['seconds'] / b['steps'])
          s['same'] &= a['check'] == b['check']
          s['timestep'] = (a['timestep'], b['timestep'])
    finally:
      old.close()
      new.close()
  out = {}
  for name, s in samples.items():
    o, n = np.asarray(s['old']), np.asarray(s['new'])
    out[name] = dict(old_best=1 / o.min(), old_median=1 / np.median(o),
                     new_best=1 / n.min(), new_median=1 / np.median(n),
                     ratio=float(np.median(o / n)), same=bool(s['same']),
                     old_timestep=s['timestep'][0],
                     new_timestep=s['timestep'][1])
  return out


def render_section(results: Dict[str, dict], ref: str, command: str) -> str:
  """The markdown section for docs/performance.md."""
  lines = [
      f'<!-- {SECTION} -->',
      '## This code against a baseline commit, interleaved',
      '',
      f'Baseline: `{ref}` (commit {commit_of(ref)}), unpacked with '
      '`git archive` and run in its own worker process; this code in '
      'another. The two take turns segment by segment (which goes first '
      'alternates), so a slow spell of the machine falls on both alike.',
      '',
      '- rider: `RiderControl.step` (IK, control layer, physics) with a '
      'constant command (handlebar 0, driven wheel at 4 m/s) from the '
      'rolling start, 100 control steps a segment.',
      '- rollout: one `rollout.run_episode` of the default task '
      '(balance_steer) with the hand PD policy of the rollout section, '
      '1000 control steps; as the search runs it (this code measures the '
      'stunt outcomes only if the task reads them, which balance_steer does '
      'not; the baseline always measured them, its search too), and with '
      'every outcome measured, as `bikestunts-eval` runs it.',
      '- speed-up: the median over segments of old time / new time, each '
      'pair timed back to back.',
      '- same result: whether both versions ended in the same state (rider: '
      'sum of qpos; rollout: the return), bit for bit.',
      f'- {cycles.machine_line()[2:]}',
      f'- Command: `{command}`',
      '',
      '| case | timestep old → new (ms) | baseline best | median | this code '
      'best | median | **speed-up** | same result |',
      '|---|---|---:|---:|---:|---:|---:|---|',
  ]
  for name, r in results.items():
    lines.append(
        f"| {name} | {r['old_timestep'] * 1e3:.3g} → "
        f"{r['new_timestep'] * 1e3:.3g} | {r['old_best']:,.0f} | "
        f"{r['old_median']:,.0f} | {r['new_best']:,.0f} | "
        f"{r['new_median']:,.0f} | **{r['ratio']:.2f}x** | "
        f"{'yes' if r['same'] else 'no'} |")
  lines += ['', 'Rates are control steps per second on one core.',
            f'<!-- /{SECTION} -->']
  return '\n'.join(lines)
