"""`bikestunts-validate`: regenerate the physics validation report.

    bikestunts-validate [docs=docs]

Writes docs/validation.md: the Whipple benchmark (eigenvalues, critical
speeds, self-stability rides; `sim.validation`) and the rider checks at the
everyday settings (balance_pd rides of 30 s on the road bike, BMX and high
wheeler, and the BMX front-wheel lift by throwing the torso back).
Options in conf/validate.yaml.
"""

from __future__ import annotations

import sys
from typing import Optional, Sequence

import math

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
from bikestunts.framework.apps import play
from bikestunts.framework.rider import controllers
from bikestunts.framework.rider import scripted
from bikestunts.framework.sim import scene as scene_lib
from bikestunts.framework.sim import validation

APP = 'bikestunts-validate'


def main(argv: Optional[Sequence[str]] = None) -> int:
  """CLI: regenerate the validation report."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    args = cli.options('validate', cli.parse(
        argv, help_text=cli.usage(__doc__, 'validate')))
    if not args.docs:
      raise config_lib.ConfigError("docs='': must be a folder")
    path = validation.report(args.docs)
    with open(path, 'a') as f:
      f.write(rider_checks())
  print(f'wrote {path}')
  return 0


def rider_checks() -> str:
  """The rider checks (tests/test_riding.py, tests/test_momentum.py) at the
  everyday settings, as a markdown section."""
  sim = scene_lib.SimOptions()
  lines = ['', '## Rider checks (everyday settings)', '',
           f"Timestep {sim.timestep * 1e3:.4g} ms, the bike configs' "
           'contacts, the adult rider (conf/rider/adult.yaml). Rides: '
           '`controllers.BalancePD` at 4 m/s for 30 s after a 0.5 rad/s roll '
           'kick (`play.ride`; the test asks for no fall, speed within '
           '3.5–4.5 m/s after the first second, mean within 0.1 m/s of 4, '
           'hand/foot gap < 10 mm).', '',
           '| bike | upright | speed after 1 s (m/s) | mean speed | '
           r'max \|roll\| | max hand/foot gap |',
           '|---|---|---|---|---|---|']
  for bike in ('road', 'bmx', 'high_wheeler'):
    r = play.ride(scripted.make_physics(bike), controllers.BalancePD(speed=4.0),
                  duration=30.0, speed=4.0, kick_roll_rate=0.5)
    lines.append(f'| {bike} | {r.upright_s:g} s{" (fell)" if r.fell else ""}'
                 f' | {r.min_speed:.2f}–{r.max_speed:.2f} | '
                 f'{r.mean_speed:.3f} | {math.degrees(r.max_abs_roll):.1f}° | '
                 f'{r.max_attach_err_m * 1e3:.1f} mm |')
  lift = scripted.front_wheel_lift('bmx')
  still = scripted.front_wheel_lift('bmx', rider_motion=False)
  lines += ['', 'Momentum: the BMX rider throws the torso back at 3 m/s '
            '(`scripted.front_wheel_lift`; the test asks for a lift of '
            '0.19 ± 0.03 m, |roll| < 0.5 rad, gap < 2 cm, and under 1 cm '
            'without the motion): front wheel lifted '
            f'{lift.max_lift:.3f} m at {lift.time_of_max:.2f} s, max |roll| '
            f'{lift.max_abs_roll:.3f} rad, max gap '
            f'{lift.max_attachment_error * 1e3:.1f} mm; without the motion '
            f'{still.max_lift * 1e3:.1f} mm.', '']
  return '\n'.join(lines)


if __name__ == '__main__':
  sys.exit(main())
