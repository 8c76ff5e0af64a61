"""A timing worker for `bench.baseline`: times one version of the code.

Run as a script, not imported: ``python worker.py <source root>`` puts
`<source root>` first on `sys.path`, so that `import bikestunts` loads that
checkout (today's code, or an older commit unpacked by `bench.baseline`).
It uses only APIs that every version since the rider landed has: the
scene, `RiderControl`, `rollout.build` / `run_episode` and the bench's
hand PD policy.

Protocol: one JSON request per stdin line, one JSON reply per stdout line.

* ``{"kind": "rider", "bike": "road", "steps": 100, "speed": 4.0}``: one
  segment of `steps` control steps of bike + rider from the rolling start
  (`RiderControl.step` with handlebar 0 and the driven wheel at `speed`).
* ``{"kind": "rollout", "seed": 0, "search": true}``: one
  `rollout.run_episode` of the default train task with the hand PD policy;
  with ``search``, as the search runs it (stunt outcomes only if the task
  reads them, where the code has that option; older code always measured
  them all, as its search did).

Each reply has ``seconds`` (wall time of the timed work), ``steps`` and a
``check`` value (the final state's sum, or the episode's return) that shows
whether the two versions computed the same thing.
"""

import inspect
import json
import os
import sys
import time


def _rider(cache, request):
  from bikestunts.framework import config as config_lib  # pylint: disable=g-import-not-at-top
  from bikestunts.framework.rider import control as rider_control  # pylint: disable=g-import-not-at-top
  from bikestunts.framework.sim import physics as physics_lib  # pylint: disable=g-import-not-at-top
  from bikestunts.framework.sim import scene as scene_lib  # pylint: disable=g-import-not-at-top
  key = ('rider', request['bike'])
  if key not in cache:
    scene = scene_lib.build(config_lib.load_config('bike', request['bike']),
                            {'kind': 'flat'},
                            config_lib.load_config('rider', 'adult'),
                            decorate=False)
    physics = physics_lib.BikePhysics.from_scene(scene)
    cache[key] = (physics, rider_control.RiderControl(physics))
  physics, control = cache[key]
  speed = float(request.get('speed', 4.0))
  command = rider_control.Command(handlebar=0.0, wheel_speed=speed)
  rider_control.start_riding(physics, speed)
  control.reset()
  steps = int(request['steps'])
  t0 = time.perf_counter()
  for _ in range(steps):
    control.step(command)
  seconds = time.perf_counter() - t0
  return dict(seconds=seconds, steps=steps,
              check=float(physics.data.qpos.sum()),
              timestep=float(physics.model.opt.timestep),
              substeps=int(control.substeps))


def _rollout(cache, request):
  from bikestunts.framework.bench import rollout as bench_rollout  # pylint: disable=g-import-not-at-top
  from bikestunts.tasks import rollout  # pylint: disable=g-import-not-at-top
  if 'rollout' not in cache:
    task, physics = rollout.build(bench_rollout.default_config())
    policy = bench_rollout.HandPD(bench_rollout.GAINS,
                                  bench_rollout.obs_scales(task))
    rollout.run_episode(task, physics, policy, 0)  # warm up (untimed)
    cache['rollout'] = (task, physics, policy)
  task, physics, policy = cache['rollout']
  options = {}
  if 'report_outcomes' in inspect.signature(rollout.run_episode).parameters:
    options['report_outcomes'] = not request.get('search', False)
  t0 = time.perf_counter()
  episode = rollout.run_episode(task, physics, policy, int(request['seed']),
                                **options)
  seconds = time.perf_counter() - t0
  return dict(seconds=seconds, steps=int(episode.steps),
              check=float(episode.ret),
              timestep=float(physics.model.opt.timestep))


def main(root: str) -> None:
  sys.path.insert(0, os.path.abspath(root))
  os.environ.setdefault('MUJOCO_GL', 'egl')
  import bikestunts  # pylint: disable=g-import-not-at-top,unused-import
  where = os.path.dirname(os.path.abspath(bikestunts.__file__))
  print(json.dumps(dict(ready=True, package=where)), flush=True)
  kinds = dict(rider=_rider, rollout=_rollout)
  cache = {}
  for line in sys.stdin:
    request = json.loads(line)
    if request.get('kind') == 'quit':
      break
    try:
      reply = kinds[request['kind']](cache, request)
    except Exception as e:  # pylint: disable=broad-except
      reply = dict(error=f'{type(e).__name__}: {e}')
    print(json.dumps(reply), flush=True)


if __name__ == '__main__':
  main(sys.argv[1])
