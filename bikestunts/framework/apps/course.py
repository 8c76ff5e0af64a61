"""`bikestunts-course`: the ride driven by a script (a course) instead of keys.

    bikestunts-course [course=paper] [seed=3] [video=course.mp4]
        [strip=course.png]
    bikestunts-course course=paper seeds=20

Runs the course (conf/course/<name>.yaml; framework/ride/course.py): the
zoo's balance policy rides, a path follower sets the desired handlebar
angle toward the route, and the course's events start the zoo stunts,
apply the gust, switch the balance policy (zoo:stairs down the stairs) and
set the speed where the bike passes them. The last line printed is JSON:
`reached_goal` (without a fall), `time_s`, `falls`, the stunts
`performed` and the events; with `seeds=N`, one line per seed and then the
share that reached the goal. `video=` films the run, `strip=` writes the
stills (docs/interactive.md).
"""

from __future__ import annotations

import json
import sys
from typing import Optional, Sequence

import numpy as np

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli

APP = 'bikestunts-course'
STILL_SIZE = (320, 240)


def _filming(video: Optional[str], strip: Optional[str], stills):
  """(on_step, finish): a recorder of the video and the still strip."""
  # pylint: disable=import-outside-toplevel
  from bikestunts.framework.sim import render
  recorder = render.VideoRecorder(video) if video else None
  frames, marks = [], list(stills) if strip else []

  def on_step(ride):
    if recorder is not None:
      recorder.maybe_capture(ride.physics)
    if marks and ride.physics.frame_position()[0] >= marks[0]:
      marks.pop(0)
      frames.append(render.frame(ride.physics, *STILL_SIZE))

  def finish(ride):
    if recorder is not None:
      recorder.close()
    if strip:
      import imageio.v2 as imageio
      frames.append(render.frame(ride.physics, *STILL_SIZE))  # the end
      imageio.imwrite(strip, np.concatenate(frames, axis=1))

  return on_step, finish


def main(argv: Optional[Sequence[str]] = None) -> int:
  """CLI entry point."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    opts = cli.options('course', cli.parse(argv, help_text=cli.usage(
        __doc__, 'course')))
    from bikestunts.framework.ride import course as course_lib  # pylint: disable=import-outside-toplevel
    course = course_lib.load(opts.course)
    seed = config_lib.check_int('seed', opts.seed, 0)
    seeds = (None if opts.seeds is None
             else config_lib.check_int('seeds', opts.seeds, 1))
    for key in ('video', 'strip'):
      if opts[key] is not None and not isinstance(opts[key], str):
        raise config_lib.ConfigError(
            f'{key}={config_lib.show(opts[key])}: must be the path of a file '
            'to write')
    if seeds and (opts.video or opts.strip):
      raise config_lib.ConfigError('video= and strip= film one run: drop '
                                   'seeds= (or give seed=N instead)')
    runner = course_lib.Runner(course)
    if seeds:
      reached = 0
      for s in range(seeds):
        result = runner.run(s)
        reached += result['reached_goal'] and not result['falls']
        print(json.dumps({k: v for k, v in result.items() if k != 'events'}),
              flush=True)
      print(json.dumps(dict(course=course.name, seeds=seeds,
                            reached_goal=reached / seeds)))
      return 0
    on_step, finish = _filming(opts.video, opts.strip, course.stills)
    result = runner.run(seed, on_step)
    finish(runner.ride)
  print(json.dumps(result))
  return 0


if __name__ == '__main__':
  sys.exit(main())
