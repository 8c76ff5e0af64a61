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
                             '--repeats', '1', '--rider-steps', '4',
                             '--rider-segment', '2', '--out', str(doc)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
  text = doc.read_text()
  assert text.count('<!-- bench:bicycles -->') == 1
  assert text.count('<!-- /bench:bicycles -->') == 1
  assert 'keep me' in text
  assert '| bike |' in text and 'bikestunts-bench --steps 20' in text
  for name in bench.bike_configs():
    assert f'| {name} |' in text
  # Bicycle + rider section: one row per bike with pedals.
  assert text.count('<!-- bench:rider -->') == 1
  assert text.count('<!-- /bench:rider -->') == 1
  rider = text.split('<!-- bench:rider -->')[1].split('<!-- /bench:rider')[0]
  assert '| IK (µs) |' in rider and '--rider-steps 4' in rider
  assert 'road' in bench.rider_bikes() and 'whipple' not in bench.rider_bikes()
  for name in bench.rider_bikes():
    row = [l for l in rider.splitlines() if l.startswith(f'| {name} |')]
    assert len(row) == 1, rider
    assert row[0].split('|')[4].strip() == '5'  # substeps at 0.01 s / 2 ms
