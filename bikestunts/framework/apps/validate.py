"""`bikestunts-validate`: regenerate the Whipple benchmark report and plot.

    bikestunts-validate [--docs docs]
"""

from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence

from bikestunts.framework.sim import validation


def main(argv: Optional[Sequence[str]] = None) -> int:
  """CLI: regenerate the validation report."""
  parser = argparse.ArgumentParser(description=__doc__)
  parser.add_argument('--docs', default='docs',
                      help='folder for validation.md and the plot')
  args = parser.parse_args(argv)
  path = validation.report(args.docs)
  print(f'wrote {path}')
  return 0


if __name__ == '__main__':
  sys.exit(main())
