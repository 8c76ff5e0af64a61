"""`bikestunts-ride`: ride it yourself, in MuJoCo's viewer.

    bikestunts-ride [bike=road] [terrain=curb] [seed=0] [duration=60]
        [realtime=true] [log=ride.json]

Opens `mujoco.viewer` on the rider, the cycle and the terrain, in real
time, from the scene's follow camera (`[` and `]` cycle the cameras). The
zoo's balance_steer policy balances and steers; the keys (listed on
screen) give the high-level commands: left/right the desired handlebar
angle, up/down the desired speed, C/H/E the zoo stunts of this cycle (curb
lift on the road bike; bunny hop and endo lift on the BMX), entered only
when their start conditions hold (speed, both wheels down; otherwise the
screen says why not), B a sideways gust, space pause, backspace reset. A
joystick's first two axes steer and set the speed. Needs a display (or
Xvfb: docs/interactive.md). The last line printed is JSON: the final state
(`time`, `speed`, `heading_deg`, `fallen`, `performed` stunts) and the key
`events`; `log=` also writes it to a file.
"""

from __future__ import annotations

import faulthandler
import json
import os
import signal
import sys
from typing import Optional, Sequence

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli

APP = 'bikestunts-ride'


def main(argv: Optional[Sequence[str]] = None) -> int:
  """CLI entry point."""
  argv = sys.argv[1:] if argv is None else list(argv)
  if hasattr(signal, 'SIGUSR1'):   # kill -USR1 <pid>: where is it stuck?
    faulthandler.register(signal.SIGUSR1, all_threads=True)
  with cli.errors(APP):
    opts = cli.options('ride', cli.parse(argv, help_text=cli.usage(
        __doc__, 'ride')))
    for group in ('bike', 'terrain'):
      config_lib.load_config(group, opts[group])   # a clear error if unknown
    seed = config_lib.check_int('seed', opts.seed, 0)
    if opts.duration is not None:
      config_lib.check_positive('duration', opts.duration)
    if opts.log is not None and not isinstance(opts.log, str):
      raise config_lib.ConfigError(f'log={config_lib.show(opts.log)}: must '
                                   'be the path of a JSON file to write')
    if not isinstance(opts.realtime, bool):
      raise config_lib.ConfigError(
          f'realtime={config_lib.show(opts.realtime)}: must be true or false')
    from bikestunts.framework.ride import controller  # pylint: disable=import-outside-toplevel
    from bikestunts.framework.ride import viewer  # pylint: disable=import-outside-toplevel
    ride = controller.Ride(opts.bike, opts.terrain, seed=seed)
    print(f'{APP}: stunts {sorted(ride.stunts)}'
          + (f'; not here: {ride.unavailable}' if ride.unavailable else ''),
          flush=True)

    def finish(session) -> None:
      # Written while the viewer is still open, then a plain exit: the
      # viewer's GLX teardown under Xvfb can crash the process.
      result = dict(ride.status(), events=session.events,
                    stunts=sorted(ride.stunts))
      if opts.log:
        with open(opts.log, 'w') as f:
          json.dump(result, f, indent=1)
      print(json.dumps(result), flush=True)
      sys.stderr.flush()
      os._exit(0)  # pylint: disable=protected-access

    viewer.run(ride, duration=opts.duration, realtime=bool(opts.realtime),
               log=lambda e: print(json.dumps(e), flush=True), finish=finish)
  return 0


if __name__ == '__main__':
  sys.exit(main())
