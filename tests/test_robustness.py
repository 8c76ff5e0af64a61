"""bikestunts-robustness: the bisection of torque limits, the paper's
Table 4 ratio, and the app on a zoo policy."""

import json

import pytest

from bikestunts.framework.apps import robustness

# Table 4, balance and steering (flat): learning limits, then the lowest.
PAPER_FLAT = dict(wrist=50, elbow=150, scapula=200, shoulder=550,
                  pelvis=2000, hip=500, knee=500, ankle=500)
PAPER_FLAT_LOWEST = dict(wrist=5, elbow=20, scapula=30, shoulder=40,
                         pelvis=100, hip=150, knee=50, ankle=50)


def test_ratio_reproduces_the_papers_last_column():
  # 1 - 445/4450: the paper's 0.9.
  assert robustness.ratio(PAPER_FLAT, PAPER_FLAT_LOWEST) == pytest.approx(0.9)
  wheelie = dict(PAPER_FLAT, wrist=10, elbow=100, scapula=100, shoulder=150,
                 knee=100, ankle=60)
  wheelie_lowest = dict(wrist=10, elbow=30, scapula=50, shoulder=80,
                        pelvis=100, hip=150, knee=100, ankle=60)
  # 1 - 580/3020 = 0.808: the paper's 0.81.
  assert robustness.ratio(wheelie, wheelie_lowest) == pytest.approx(
      1 - 580 / 3020)
  # A group not lowered keeps its learning limit.
  assert robustness.ratio(PAPER_FLAT, {'pelvis': 0.0}) == pytest.approx(
      2000 / 4450)


def test_bisection_finds_each_groups_threshold_and_the_joint_blend():
  # A fake policy: works while knee >= 130 and hip >= 260, and while the
  # sum of all limits is at least 4000 (the groups together).
  calls = []

  def works(limits):
    calls.append(dict(limits))
    return (limits['knee'] >= 130 and limits['hip'] >= 260
            and sum(limits.values()) >= 4000)

  found = robustness.lowest_limits(PAPER_FLAT, works, ['knee', 'hip'], 4)
  # Knee: 250 works, 125 fails, 187.5 works, 156.25 works.
  assert found['lowest']['knee'] == 156.25
  # Hip: 250 fails, 375 works, 312.5 works, 281.25 works.
  assert found['lowest']['hip'] == 281.25
  # Both at once sum to 4450 - 343.75 - 218.75 = 3887.5 < 4000: the blend
  # alpha toward the learning limits is bisected (0.5, 0.25, 0.125, 0.1875
  # give sums 4168.75, 4028.125, 3957.8125, 3992.96875).
  assert found['together']['knee'] == 156.25 + 0.25 * (500 - 156.25)
  assert found['together']['hip'] == 281.25 + 0.25 * (500 - 281.25)
  assert found['together']['wrist'] == 50
  assert len(calls) == 4 + 4 + 1 + 4


def test_bisection_keeps_the_lowest_values_when_they_work_together():
  found = robustness.lowest_limits(PAPER_FLAT, lambda limits: True,
                                   ['ankle'], 3)
  assert found['lowest'] == {'ankle': 62.5}   # 500 / 2^3: every step worked
  assert found['together'] == dict(PAPER_FLAT, ankle=62.5)


def test_table_row_is_in_table_4s_form():
  row = robustness.table_row('curb', PAPER_FLAT, {'knee': 187.5}, 0.0421)
  assert row == ('| curb | 50 (-) | 150 (-) | 200 (-) | 550 (-) | 2000 (-) | '
                 '500 (-) | 500 (187.5) | 500 (-) | 0.04 |')


def _run(capsys, *argv):
  code = robustness.main(['policy=zoo:endo_lift', 'episodes=2', 'workers=1',
                          *argv])
  out = capsys.readouterr()
  return code, out


def test_lowers_a_zoo_policys_knees_until_the_endo_lift_fails(capsys, tmp_path):
  code, out = _run(capsys, 'iterations=2', 'groups=[knee]',
                   f'out={tmp_path}/endo.json')
  assert code == 0, out.err
  result = json.loads(out.out.strip().splitlines()[-1])
  assert result['baseline_success'] == 1.0
  # Measured: the lift still works with 250 N m knees and fails at 125
  # (the rider can no longer throw the weight forward).
  assert result['lowest'] == {'knee': 250.0}
  assert result['lowest_together']['knee'] == 250.0
  assert result['ratio'] == pytest.approx(1 - 4050 / 4300)
  assert [t['success_rate'] for t in result['trials']] == [1.0, 1.0, 0.0, 1.0]
  assert '| endo_lift | 50 (-) |' in out.out and '500 (250) |' in out.out
  assert json.load(open(tmp_path / 'endo.json'))['lowest'] == {'knee': 250.0}


@pytest.mark.parametrize('argv, message', [
    (['groups=[knees]'],
     "groups=['knees']: unknown joint group knees; valid: ['wrist',"),
    (['keep=1.5'], 'keep=1.5: must be in (0, 1]'),
    (['iterations=0'], 'iterations'),
    (['rider.torque_limits.knee=20'],
     'the policy succeeds in none of 2 episodes at its learning torque '
     'limits'),
])
def test_bad_input_is_one_clear_line(capsys, argv, message):
  with pytest.raises(SystemExit) as exit_info:
    _run(capsys, *argv)
  assert exit_info.value.code == 2
  err = capsys.readouterr().err
  assert err.startswith('bikestunts-robustness: ') and message in err, err
