"""Peak memory of a command and its child processes (Linux /proc).

    python tools/peak_memory.py bikestunts-train algo.generations=2

Samples every 0.1 s the resident (RSS) and proportional (PSS: shared pages
split between the processes that map them) set sizes of the command's
process tree, and prints the peaks of their sums and the processes at the
PSS peak. Used for docs/performance.md.
"""

import subprocess
import sys
import time


def _tree(pid):
  out = [pid]
  try:
    with open(f'/proc/{pid}/task/{pid}/children') as f:
      for child in f.read().split():
        out += _tree(int(child))
  except OSError:
    pass
  return out


def _field(path, key):
  try:
    with open(path) as f:
      for line in f:
        if line.startswith(key):
          return int(line.split()[1])  # kB
  except OSError:
    pass
  return 0


def _name(pid):
  try:
    with open(f'/proc/{pid}/cmdline') as f:
      return f.read().replace('\0', ' ')[:80]
  except OSError:
    return '?'


def main(argv):
  process = subprocess.Popen(argv, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
  peak_rss = peak_pss = 0
  at_peak = []
  t0 = time.time()
  while process.poll() is None:
    pids = _tree(process.pid)
    rss = [_field(f'/proc/{p}/status', 'VmRSS:') for p in pids]
    pss = [_field(f'/proc/{p}/smaps_rollup', 'Pss:') for p in pids]
    peak_rss = max(peak_rss, sum(rss))
    if sum(pss) > peak_pss:
      peak_pss = sum(pss)
      at_peak = [(p, r, q, _name(p)) for p, r, q in zip(pids, rss, pss)]
    time.sleep(0.1)
  print(f'peak summed RSS {peak_rss / 1024:.0f} MiB, PSS '
        f'{peak_pss / 1024:.0f} MiB; wall {time.time() - t0:.1f} s; exit '
        f'{process.returncode}')
  for pid, rss, pss, name in at_peak:
    print(f'  {pid}: RSS {rss / 1024:.0f} MiB, PSS {pss / 1024:.0f} MiB  {name}')
  return process.returncode


if __name__ == '__main__':
  sys.exit(main(sys.argv[1:]))
