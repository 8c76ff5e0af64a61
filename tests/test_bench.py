"""Smoke test of `bikestunts-bench` (writes to a temporary docs file)."""

import os
import subprocess
import sys

from bikestunts.framework import bench

BENCH = os.path.join(os.path.dirname(sys.executable), 'bikestunts-bench')


def test_bench_writes_table_idempotently(tmp_path):
  doc = tmp_path / 'performance.md'
  doc.write_text('# Performance\n\n<!-- other -->\nkeep me\n<!-- /other -->\n')
  for _ in range(2):
    result = subprocess.run([BENCH, '--steps', '20', '--segment', '10',
                             '--repeats', '1', '--out', str(doc)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
  text = doc.read_text()
  assert text.count('<!-- bench:bicycles -->') == 1
  assert text.count('<!-- /bench:bicycles -->') == 1
  assert 'keep me' in text
  assert '| bike |' in text and 'bikestunts-bench --steps 20' in text
  for name in bench.bike_configs():
    assert f'| {name} |' in text
