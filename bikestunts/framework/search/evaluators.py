"""Back-ends that evaluate one generation of candidates.

An objective is a picklable callable `objective(candidate, generation_seed)`
returning a float to MAXIMIZE, or a pair (float, info dict) whose info is
kept in `last_infos` (e.g. simulation steps, diverged episodes; None where
absent or raised). All back-ends return the values in candidate order and
give identical results for any worker count: each candidate is
evaluated independently with the same `generation_seed`, so any randomness
inside the objective comes only from the seed and the candidate.

Failures: a non-finite value (nan or +-inf, e.g. a diverged simulation) or a
raised exception is replaced by `failed_value` and counted in `failures`
(total) and `last_failures` (last `map` call). Each distinct traceback is
logged once through `logging`.
"""

from concurrent import futures
import logging
import math
import multiprocessing
import os
import signal
import threading
import time
import traceback

logger = logging.getLogger(__name__)

RAY_MISSING = ('RayEvaluator needs ray, which is not installed: '
               'pip install bikestunts[ray]')


def _evaluate_chunk(objective, candidates, generation_seed):
  """Evaluates candidates in order; never raises.

  Returns:
    A list of (value, traceback_text, info) triples; traceback_text is None
    unless the objective raised, in which case value and info are None.
  """
  results = []
  for candidate in candidates:
    try:
      out = objective(candidate, generation_seed)
      value, info = out if isinstance(out, tuple) else (out, None)
      results.append((float(value), None, info))
    except Exception:  # pylint: disable=broad-except
      results.append((None, traceback.format_exc(), None))
  return results


def _worker_init(main_pid):
  """Pool worker initializer. Ctrl-C reaches the whole process group, and
  only the main process handles it (it closes the pool); a worker whose main
  process died (kill -9) exits instead of waiting for work forever."""
  signal.signal(signal.SIGINT, signal.SIG_IGN)
  threading.Thread(target=_exit_without, args=(main_pid,),
                   daemon=True).start()


def _exit_without(main_pid):
  """Exits this worker once the main process is gone."""
  # A spawned worker is the main process's child until the main dies; one
  # started by a forkserver, or after the main died, checks the pid.
  child = os.getppid() == main_pid
  while (os.getppid() == main_pid) if child else _exists(main_pid):
    time.sleep(1.0)
  os._exit(1)  # pylint: disable=protected-access


def _exists(pid):
  try:
    os.kill(pid, 0)
  except ProcessLookupError:
    return False
  except PermissionError:
    pass
  return True


def chunk(items, num_chunks):
  """Splits `items` into at most `num_chunks` contiguous, near-equal chunks.

  The split depends only on len(items) and num_chunks, never on timing.
  """
  n = len(items)
  num_chunks = max(1, min(num_chunks, n))
  size, extra = divmod(n, num_chunks)
  chunks, start = [], 0
  for i in range(num_chunks):
    stop = start + size + (1 if i < extra else 0)
    chunks.append(items[start:stop])
    start = stop
  return [c for c in chunks if c]


def default_workers():
  """Number of CPU cores usable by this process."""
  try:
    return len(os.sched_getaffinity(0))
  except AttributeError:  # Not on Linux.
    return os.cpu_count() or 1


class Evaluator:
  """Base class: failure mapping and counting; subclasses do the calls.

  Attributes:
    failed_value: value given to a failed candidate.
    failures: failed candidates over all `map` calls.
    last_failures: failed candidates in the last `map` call.
    evaluations: candidates evaluated over all `map` calls.
  """

  def __init__(self, failed_value=0.0):
    self.failed_value = float(failed_value)
    self.failures = 0
    self.last_failures = 0
    self.evaluations = 0
    self.last_infos = []
    self._logged = set()

  def map(self, objective, candidates, generation_seed):
    """Evaluates every candidate with the same `generation_seed`.

    Args:
      objective: picklable callable (candidate, generation_seed) -> float.
      candidates: list of candidates.
      generation_seed: int shared by the whole generation.

    Returns:
      list of finite floats in candidate order.
    """
    candidates = list(candidates)
    raw = self._map(objective, candidates, int(generation_seed))
    if len(raw) != len(candidates):
      raise RuntimeError(f'{type(self).__name__} returned {len(raw)} results '
                         f'for {len(candidates)} candidates')
    values, failed = [], 0
    self.last_infos = [info for _, _, info in raw]
    for index, (value, error, _) in enumerate(raw):
      if error is not None:
        self._log_once(error, index, generation_seed)
      if error is not None or not math.isfinite(value):
        failed += 1
        value = self.failed_value
      values.append(value)
    self.last_failures = failed
    self.failures += failed
    self.evaluations += len(candidates)
    if failed:
      logger.warning('%d of %d candidates failed (generation seed %d); '
                     'given %g', failed, len(candidates), generation_seed,
                     self.failed_value)
    return values

  def _map(self, objective, candidates, generation_seed):
    """Returns [(value or None, traceback or None, info)] in candidate order."""
    raise NotImplementedError

  def _log_once(self, error, index, generation_seed):
    if error in self._logged:
      return
    self._logged.add(error)
    logger.error('objective raised for candidate %d (generation seed %d):\n%s',
                 index, generation_seed, error)

  def state_dict(self):
    """Failure counters, for checkpoints."""
    return {'failures': self.failures, 'last_failures': self.last_failures,
            'evaluations': self.evaluations}

  def load_state_dict(self, state):
    self.failures = int(state['failures'])
    self.last_failures = int(state['last_failures'])
    self.evaluations = int(state['evaluations'])

  def close(self):
    """Releases workers; the evaluator may not be used afterwards."""

  def __enter__(self):
    return self

  def __exit__(self, *exc):
    self.close()


class SerialEvaluator(Evaluator):
  """Evaluates in this process, one candidate after the other."""

  def _map(self, objective, candidates, generation_seed):
    return _evaluate_chunk(objective, candidates, generation_seed)


class ProcessEvaluator(Evaluator):
  """Evaluates on a persistent pool of local worker processes.

  Workers are started with 'spawn' (default) or 'forkserver', never 'fork':
  MuJoCo and torch are not fork-safe once threads exist. The candidates are
  split into contiguous chunks (a few per worker to balance load); the split
  affects speed only, never the values. If a worker process dies (e.g. a
  segfault in the simulator), the pool is restarted and the candidates of
  the lost chunks are re-run one by one; a candidate that kills its worker
  again counts as a failure.

  Args:
    workers: number of processes; None means all usable cores.
    failed_value: value given to failed candidates.
    start_method: 'spawn' or 'forkserver'.
    chunks_per_worker: chunks handed to each worker per generation.
  """

  def __init__(self, workers=None, failed_value=0.0, start_method='spawn',
               chunks_per_worker=4):
    super().__init__(failed_value)
    if start_method not in ('spawn', 'forkserver'):
      raise ValueError(f'start_method must be spawn or forkserver, '
                       f'got {start_method!r}')
    self.workers = int(workers) if workers else default_workers()
    self.start_method = start_method
    self.chunks_per_worker = int(chunks_per_worker)
    self._pool = None

  def _get_pool(self):
    if self._pool is None:
      self._pool = futures.ProcessPoolExecutor(
          self.workers, mp_context=multiprocessing.get_context(
              self.start_method), initializer=_worker_init,
          initargs=(os.getpid(),))
    return self._pool

  def _restart(self):
    if self._pool is not None:
      self._pool.shutdown(wait=True, cancel_futures=True)
      self._pool = None

  def _map(self, objective, candidates, generation_seed):
    chunks = chunk(candidates, self.workers * self.chunks_per_worker)
    pool = self._get_pool()
    pending = [pool.submit(_evaluate_chunk, objective, c, generation_seed)
               for c in chunks]
    results, lost = [], False
    for candidates_chunk, future in zip(chunks, pending):
      try:
        results.extend(future.result())
        continue
      except futures.process.BrokenProcessPool:
        lost = True
      results.extend(self._one_by_one(objective, candidates_chunk,
                                      generation_seed))
    if lost:
      logger.warning('a worker process died; restarted the pool')
    return results

  def _one_by_one(self, objective, candidates, generation_seed):
    """Re-runs candidates of a lost chunk, each in its own task."""
    self._restart()
    results = []
    for candidate in candidates:
      future = self._get_pool().submit(_evaluate_chunk, objective,
                                       [candidate], generation_seed)
      try:
        results.extend(future.result())
      except futures.process.BrokenProcessPool:
        results.append((None, 'worker process died evaluating a candidate '
                        '(crash in the objective, e.g. a segfault)', None))
        self._restart()
    return results

  def close(self):
    self._restart()

  def __getstate__(self):
    raise TypeError('ProcessEvaluator is not picklable; checkpoint '
                    'state_dict() instead')

  def __del__(self):
    pool = getattr(self, '_pool', None)
    if pool is not None:
      pool.shutdown(wait=False, cancel_futures=True)


class RayEvaluator(Evaluator):
  """Evaluates on a Ray cluster (optional dependency, imported lazily).

  Args:
    address: address of an existing cluster (e.g. 'auto' or
      'ray://head:10001'); None starts or reuses a local one.
    failed_value: value given to failed candidates.
    chunks: number of tasks per generation; None means one per cluster CPU.
  """

  def __init__(self, address=None, failed_value=0.0, chunks=None):
    super().__init__(failed_value)
    try:
      import ray  # pylint: disable=import-outside-toplevel
    except ImportError as e:
      raise ImportError(RAY_MISSING) from e
    self._ray = ray
    if not ray.is_initialized():
      ray.init(address=address, ignore_reinit_error=True)
    self.address = address
    self.chunks = chunks
    self._remote = ray.remote(_evaluate_chunk)

  def _map(self, objective, candidates, generation_seed):
    ray = self._ray
    num_chunks = self.chunks or max(
        1, int(ray.cluster_resources().get('CPU', 1)))
    objective_ref = ray.put(objective)
    refs = [self._remote.remote(objective_ref, c, generation_seed)
            for c in chunk(candidates, num_chunks)]
    return [r for result in ray.get(refs) for r in result]
