"""`bikestunts-validate`: regenerate the Whipple benchmark report and plot.

    bikestunts-validate [docs=docs]

Options in conf/validate.yaml.
"""

from __future__ import annotations

import sys
from typing import Optional, Sequence

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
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
  print(f'wrote {path}')
  return 0


if __name__ == '__main__':
  sys.exit(main())
