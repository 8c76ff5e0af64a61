"""`record=<file.npz>` in bikestunts-eval and bikestunts-play
(docs/recording.md)."""

import json

import numpy as np
import pytest

from bikestunts.framework.apps import evaluate
from bikestunts.framework.apps import play
from bikestunts.tasks import trajectory


def _last_json(capsys):
  return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


def test_eval_records_every_episode_as_its_outcomes_saw_it(tmp_path, capsys):
  out = tmp_path / 'endo.npz'
  assert evaluate.main(['policy=zoo:endo_lift', 'episodes=3', 'workers=1',
                        'seed=2', f'record={out}']) == 0
  line = _last_json(capsys)
  assert line['record'] == str(out)
  d = np.load(out)
  assert set(d.files) == set(trajectory.KEYS) | {'action_names'}
  assert list(d['action_names']) == ['front_brake', 'pelvis_up_target',
                                     'pelvis_forward_target', 'steer_rate']
  n = len(d['time'])
  assert d['cycle_qpos'].shape == (n, 7) and d['actions'].shape == (n, 4)
  assert d['front_contact'].dtype == bool and d['episode'].dtype.kind == 'i'
  assert sorted(set(d['episode'].tolist())) == [0, 1, 2]
  for k in range(3):
    ep = d['episode'] == k
    # 250 steps: 0.5 s approach, 1 s lift, 1 s recover; time 0.01 ... 2.5.
    assert d['time'][ep] == pytest.approx(np.arange(1, 251) * 0.01)
    assert np.bincount(d['phase'][ep]).tolist() == [50, 100, 100]
    q = d['cycle_qpos'][ep]
    assert np.linalg.norm(q[:, 3:], axis=1) == pytest.approx(1.0)
    assert q[-1, 0] > q[0, 0] + 5  # rode forward downhill
  # The outcomes' means are those of the recorded columns.
  rear_max = [d['rear_tire_height'][d['episode'] == k].max() for k in range(3)]
  assert line['outcome/max_rear_height_m'] == pytest.approx(np.mean(rear_max))
  assert min(rear_max) >= 0.2  # the endo lifts the rear tire
  lift = d['phase'] == 1
  assert np.isfinite(d['actions'][lift]).all()
  assert np.isnan(d['actions'][d['phase'] == 0][:, 1:3]).all()


def test_play_records_its_episode(tmp_path, capsys):
  out = tmp_path / 'curb.npz'
  assert play.main(['policy=zoo:curb', f'record={out}', 'seed=4']) == 0
  line = _last_json(capsys)
  assert line['record'] == str(out)
  assert line['outcomes']['curb_climbed'] == 1.0 and line['outcomes'][
      'success']
  d = np.load(out)
  assert (d['episode'] == 0).all()
  assert len(d['time']) == pytest.approx(line['upright_s'] / 0.01)
  # Both tires on the ground most of the ride; the front up as it climbs.
  assert d['rear_contact'].mean() > 0.8
  assert (~d['front_contact']).any()


def test_record_with_a_controller_ride_is_refused(capsys):
  with pytest.raises(SystemExit) as exit_info:
    play.main(['controller=balance_pd', 'record=x.npz', 'duration=1'])
  assert exit_info.value.code == 2
  assert 'record=x.npz: records a policy' in capsys.readouterr().err


def test_record_must_be_a_path(capsys):
  with pytest.raises(SystemExit) as exit_info:
    evaluate.main(['policy=zoo:curb', 'episodes=1', 'record=3'])
  assert exit_info.value.code == 2
  assert 'record=3: must be a file path' in capsys.readouterr().err


def test_every_column_has_its_type_and_values(tmp_path, capsys):
  """Dtypes as documented; both tires' heights finite and near the ground
  while they touch it; the front tire mostly down on the curb ride."""
  out = tmp_path / 'curb.npz'
  assert play.main(['policy=zoo:curb', f'record={out}', 'seed=1']) == 0
  capsys.readouterr()
  d = np.load(out)
  kinds = {k: d[k].dtype.kind for k in trajectory.KEYS}
  assert kinds == {'episode': 'i', 'time': 'f', 'cycle_qpos': 'f',
                   'front_tire_height': 'f', 'rear_tire_height': 'f',
                   'front_contact': 'b', 'rear_contact': 'b', 'actions': 'f',
                   'phase': 'i'}
  for wheel in ('front', 'rear'):
    height, touch = d[f'{wheel}_tire_height'], d[f'{wheel}_contact']
    assert np.isfinite(height).all()
    assert touch.mean() > 0.8, wheel
    # Touching, the tire is on the ground below it, except on the curb's
    # edge on the way up (the ground below its lowest point is still the
    # road: up to the curb's 0.12 m).
    assert (abs(height[touch]) < 0.02).mean() > 0.99, wheel
    assert (height[touch] < 0.12 + 0.02).all(), wheel
    assert (height[~touch] > -0.005).all(), wheel
  assert d['front_tire_height'].max() > 0.1      # lifted onto the curb
  assert np.unique(d['phase']).tolist() == [0, 1, 2]


def test_a_unicycle_records_no_front_tire():
  from hydra import compose, initialize_config_module  # pylint: disable=import-outside-toplevel
  from omegaconf import OmegaConf  # pylint: disable=import-outside-toplevel
  from bikestunts.policies import LinearPolicy  # pylint: disable=import-outside-toplevel
  from bikestunts.tasks import rollout  # pylint: disable=import-outside-toplevel
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=['task=unicycle', 'task.horizon=20'])
  task, physics = rollout.build(OmegaConf.to_container(cfg, resolve=True))
  rows = trajectory.Recorder(episode=3)
  policy = LinearPolicy(len(task.spec.states), len(task.spec.actions))
  episode = rollout.run_episode(task, physics, policy, 0, recorder=rows)
  d = rows.arrays()
  assert len(d['time']) == episode.steps
  assert (d['episode'] == 3).all()
  assert np.isnan(d['front_tire_height']).all()
  assert not d['front_contact'].any() and d['rear_contact'].all()
  assert d['cycle_qpos'].shape == (episode.steps, 7)
