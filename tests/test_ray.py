"""evaluator=ray: a run on a local Ray cluster equals the serial run."""

import json
import logging
import os
import pickle
import secrets
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest
import ray
from ray._private import ray_constants
import yaml

from bikestunts import policies
from bikestunts.framework.search import checkpoint
from bikestunts.tasks import rollout

BIN = os.path.dirname(sys.executable)
TINY = ['algo.pop_size=6', 'algo.generations=2', 'task.horizon=100',
        'validation.episodes=2']
# The cluster stays on this machine's loopback: no usage reports; Ray's
# loopback-only switch (named after the platforms where it is the default,
# and read at import, hence also patched below); and Python HTTP requests off
# loopback, such as the cloud-metadata probe that Ray's dashboard makes even
# with usage reports off, go to a closed loopback port and fail at once.
_PROXIES = {'http_proxy': 'http://127.0.0.1:9',
            'https_proxy': 'http://127.0.0.1:9',
            'no_proxy': '127.0.0.1,localhost'}
ENV = {'RAY_USAGE_STATS_ENABLED': '0', 'RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER': '0',
       **_PROXIES, **{k.upper(): v for k, v in _PROXIES.items()}}


def _descendants(pid):
  """PIDs of the live descendants of process `pid` (Linux /proc)."""
  children = {}
  for entry in os.listdir('/proc'):
    if not entry.isdigit():
      continue
    try:
      with open(f'/proc/{entry}/stat') as f:
        stat = f.read()
    except OSError:
      continue  # exited meanwhile
    fields = stat[stat.rindex(')') + 2:].split()
    if fields[0] != 'Z':  # zombies are gone, only not yet reaped
      children.setdefault(int(fields[1]), []).append(int(entry))
  out, todo = set(), [pid]
  while todo:
    for child in children.get(todo.pop(), []):
      out.add(child)
      todo.append(child)
  return out


@pytest.fixture(scope='module')
def cluster():
  """A 2-CPU local cluster on loopback; yields its address, then stops it.

  Teardown checks that no process the cluster started is left running.
  """
  before = _descendants(os.getpid())
  # A short root folder: Ray's socket paths must fit in 107 characters.
  temp = tempfile.mkdtemp(prefix='ray')
  try:
    with pytest.MonkeyPatch.context() as patch:
      for key, value in ENV.items():
        patch.setenv(key, value)
      patch.setenv('RAY_AUTH_TOKEN', secrets.token_hex(32))  # not in ~/.ray
      patch.setattr(ray_constants, 'ENABLE_RAY_CLUSTER', False)
      try:
        ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False,
                 logging_level=logging.WARNING, object_store_memory=100 << 20,
                 _temp_dir=temp)
        yield ray.get_runtime_context().gcs_address
      finally:
        ray.shutdown()
    deadline = time.time() + 30
    while _descendants(os.getpid()) - before and time.time() < deadline:
      time.sleep(0.2)
    left = _descendants(os.getpid()) - before
  finally:
    shutil.rmtree(temp, ignore_errors=True)
  assert not left, f'Ray processes left running: {sorted(left)}'


def _train(out, *overrides):
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-train'), *TINY, f'hydra.run.dir={out}',
       *overrides], capture_output=True, text=True, timeout=300,
      env={**os.environ, **ENV})
  assert proc.returncode == 0, proc.stderr[-5000:]
  return proc


def _run(out):
  with open(out / 'result.json') as f:
    result = json.load(f)
  history = checkpoint.load(out / 'checkpoint.pkl')['search']['history']
  return result, history


def test_ray_run_equals_serial_run(tmp_path, cluster):
  serial, on_ray = tmp_path / 'serial', tmp_path / 'ray'
  _train(serial, 'evaluator=serial')
  proc = _train(on_ray, 'evaluator=ray', f'evaluator.address={cluster}')
  assert len(proc.stdout) + len(proc.stderr) < 20_000  # no log flood
  with open(on_ray / 'run.yaml') as f:
    cfg = yaml.safe_load(f)
  assert cfg['evaluator']['_target_'].endswith('RayEvaluator')
  assert 'Connected to Ray cluster' in proc.stderr  # the test's, 2 CPUs

  result, history = _run(serial)
  ray_result, ray_history = _run(on_ray)
  assert result['generations'] == ray_result['generations'] == 2
  assert ray_result['failures'] == 0
  assert ray_result['best_value'] == result['best_value']
  assert ray_result['best_generation'] == result['best_generation']
  assert ray_history == history
  assert pickle.dumps(ray_history) == pickle.dumps(history)  # bit for bit

  # best.policy acts the same: on random observations and on an episode.
  policy = policies.load(serial / 'best.policy')
  ray_policy = policies.load(on_ray / 'best.policy')
  rng = np.random.default_rng(0)
  for t in np.linspace(0.0, 1.0, 20):
    obs = rng.normal(size=policy.num_obs)
    assert np.array_equal(ray_policy.act(t, obs), policy.act(t, obs))
  task, physics = rollout.build(cfg)
  episodes = [rollout.run_episode(task, physics, p, seed=11)
              for p in (policy, ray_policy)]
  assert episodes[1].steps == episodes[0].steps
  assert episodes[1].ret == episodes[0].ret
