"""Smoke test of `bikestunts-bench` (writes to a temporary docs file)."""

import os
import subprocess
import sys

from bikestunts.framework.bench import cycles as bench

BENCH = os.path.join(os.path.dirname(sys.executable), 'bikestunts-bench')


def test_bench_writes_table_idempotently(tmp_path):
  doc = tmp_path / 'performance.md'
  doc.write_text('# Performance\n\n<!-- other -->\nkeep me\n<!-- /other -->\n')
  for _ in range(2):
    result = subprocess.run([BENCH, 'steps=20', 'segment=10', 'repeats=1',
                             'rider_steps=4', 'rider_segment=2',
                             'rollout_steps=0', f'out={doc}'],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
  text = doc.read_text()
  assert text.count('<!-- bench:bicycles -->') == 1
  assert text.count('<!-- /bench:bicycles -->') == 1
  assert 'keep me' in text
  assert '| bike |' in text and 'bikestunts-bench steps=20' in text
  for name in bench.bike_configs():
    assert f'| {name} |' in text
  # Bicycle + rider section: one row per bike with pedals.
  assert text.count('<!-- bench:rider -->') == 1
  assert text.count('<!-- /bench:rider -->') == 1
  rider = text.split('<!-- bench:rider -->')[1].split('<!-- /bench:rider')[0]
  assert '| IK (µs) |' in rider and 'rider_steps=4' in rider
  assert 'road' in bench.rider_bikes() and 'whipple' not in bench.rider_bikes()
  for name in bench.rider_bikes():
    row = [l for l in rider.splitlines() if l.startswith(f'| {name} |')]
    assert len(row) == 1, rider
    assert row[0].split('|')[4].strip() == '3'  # substeps at 0.01 s / (1/300 s)


def test_bench_rollout_section(tmp_path):
  """Framework vs bare loop and batch vs process pool, tiny step counts."""
  doc = tmp_path / 'performance.md'
  for _ in range(2):
    result = subprocess.run([BENCH, 'steps=10', 'segment=10', 'repeats=1',
                             'rider_steps=0', 'rollout_steps=20',
                             'rollout_seeds=1', 'rollout_check=20',
                             'batch_candidates=2', 'batch_steps=5',
                             f'out={doc}'],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
  text = doc.read_text()
  assert text.count('<!-- bench:rollout -->') == 1
  assert text.count('<!-- /bench:rollout -->') == 1
  assert text.count('<!-- bench:bicycles -->') == 1
  section = text.split('<!-- bench:rollout -->')[1].split(
      '<!-- /bench:rollout')[0]
  assert '| **framework / bare** |' in section
  assert 'mujoco.batch, 2 threads' in section
  assert 'ProcessEvaluator, 2 workers' in section
  assert 'rollout_steps=20' in section
  # The two loops follow the same trajectory (to rounding).
  line = [l for l in section.splitlines() if 'differ by at most' in l][0]
  assert float(line.split('at most ')[1].split(' ')[0]) < 1e-9


def test_bench_against_a_baseline_commit(tmp_path):
  """baseline=<ref> times that commit (unpacked by git archive, in its own
  worker process) against this code, in turn; against HEAD the two compute
  the same thing (in a clean checkout: bit for bit)."""
  doc = tmp_path / 'performance.md'
  result = subprocess.run([BENCH, 'sections=[]', 'baseline=HEAD',
                           'baseline_rounds=2', 'rider_segment=5',
                           'bikes=[road,unicycle]', f'out={doc}'],
                          capture_output=True, text=True, timeout=300)
  assert result.returncode == 0, result.stderr
  section = doc.read_text().split('<!-- bench:baseline -->')[1]
  for case in ('rider: road', 'rider: unicycle',
               'rollout: balance_steer, as the search runs it',
               'rollout: balance_steer, every outcome measured'):
    rows = [l for l in section.splitlines() if l.startswith(f'| {case}')]
    assert len(rows) == 1, (case, section)
    speedup = float(rows[0].split('**')[1].rstrip('x'))
    assert 0.2 < speedup < 5.0, rows[0]


def test_bench_rejects_an_unknown_baseline(tmp_path):
  result = subprocess.run([BENCH, 'sections=[]', 'baseline=no-such-ref',
                           f'out={tmp_path / "p.md"}'],
                          capture_output=True, text=True, timeout=120)
  assert result.returncode == 2, result.stderr
  assert 'baseline=no-such-ref: not a commit of' in result.stderr


def test_a_baseline_hash_that_hydra_reads_as_a_number_says_to_quote_it(
    tmp_path):
  result = subprocess.run([BENCH, 'sections=[]', 'baseline=368e637',
                           f'out={tmp_path / "p.md"}'],
                          capture_output=True, text=True, timeout=120)
  assert result.returncode == 2, result.stderr
  assert 'baseline=inf: must be a git ref' in result.stderr
  assert "baseline=\"'368e637'\"" in result.stderr
