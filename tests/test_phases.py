"""Task phases: who drives which action, when a phase ends, what it pays."""

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts import policies
from bikestunts.framework.config import ConfigError
from bikestunts.policies import zoo as zoo_lib
from bikestunts.tasks import phases as phases_lib
from bikestunts.tasks import rollout
from bikestunts.tasks import trajectory


def _cfg(task, *overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=[f'task={task}', 'algo=cma',
                                      'policy=spline', *overrides])
  return OmegaConf.to_container(cfg, resolve=True)


class Clock:
  """A searched policy that returns a constant and logs the times it saw."""

  def __init__(self, n, value=0.3):
    self.n, self.value, self.times = n, value, []

  def act(self, t, obs):
    del obs
    self.times.append(t)
    return np.full(self.n, self.value)


@pytest.fixture(scope='module')
def endo():
  task, physics = rollout.build(_cfg('endo_lift'))
  clock = Clock(3)
  rows = trajectory.Recorder()
  episode = rollout.run_episode(task, physics, clock, 0, recorder=rows)
  return task, episode, clock, rows.arrays()


def test_endo_phases_run_their_times_and_end_the_episode(endo):
  task, episode, _, rows = endo
  counts = np.bincount(rows['phase'], minlength=3)
  if episode.fallen:  # a constant lift may throw the rider: still ordered
    assert (np.diff(rows['phase']) >= 0).all()
  else:
    assert counts.tolist() == [50, 100, 100]  # 0.5 s, 1.0 s, 1.0 s
    assert episode.steps == 250 < task.spec.horizon
    assert episode.outcomes['phases_completed'] == 3.0


def test_the_searched_policy_sees_its_phase_clock(endo):
  """It acts only while a `search` phase runs, at times 0, 0.01, ... from
  that phase's start."""
  _, _, clock, rows = endo
  lift = int((rows['phase'] == 1).sum())
  assert len(clock.times) >= lift
  # run_episode asks the policy every step; the lift's steps see 0.00-0.99.
  first = int(np.argmax(rows['phase'] == 1))
  seen = np.array(clock.times[first:first + lift])
  assert seen == pytest.approx(np.arange(lift) * 0.01)


def test_sources_of_each_action_by_phase(endo):
  """approach: the brake held off, the pelvis not driven (NaN); lift: the
  searched values; recover: brake off and pelvis home; steering from the
  frozen balance policy in every phase."""
  task, _, _, rows = endo
  names = list(rows and task.action_names)
  assert names == ['front_brake', 'pelvis_up_target',
                   'pelvis_forward_target', 'steer_rate']
  a, phase = rows['actions'], rows['phase']
  approach, lift, recover = (a[phase == k] for k in range(3))
  assert (approach[:, 0] == -1.0).all()
  assert np.isnan(approach[:, 1:3]).all()
  assert lift[:, :3] == pytest.approx(0.3)
  if len(recover):
    assert (recover[:, :3] == [-1.0, 0.0, 0.0]).all()
  assert np.isfinite(a[:, 3]).all() and np.ptp(a[:, 3]) > 0


def test_phase_start_settings_apply():
  """endo_lift's lift starts standing: the seat weld is off from then."""
  task, physics = rollout.build(_cfg('endo_lift'))
  task._random = np.random.RandomState(0)
  task.initialize_episode(physics)
  clock = Clock(3, value=0.0)
  seated = []
  for _ in range(60):
    task.before_step(clock.act(task.policy_time, None), physics)
    task.control.advance()
    task.after_step(physics)
    seated.append(task.targets.seated)
  assert seated[:49] == [True] * 49 and seated[50:] == [False] * 10


def test_a_signal_ends_the_approach():
  """curb's approach ends on the first step that the curb face is less
  than 1.2 m ahead of the front hub; the lift starts its clock there."""
  task, physics = rollout.build(_cfg('curb'))
  seen = []
  rollout.run_episode(
      task, physics, Clock(2, 0.0), 3,
      recorder=lambda t, p: seen.append(
          (t.phase, t.outcomes.values['feature_distance_m'])))
  phase = np.array([p for p, _ in seen])
  distance = np.array([d for _, d in seen])
  switch = int(np.argmax(phase == 1))
  assert switch > 0 and (phase[:switch] == 0).all()
  assert distance[switch - 1] >= 1.2 > distance[switch]


def test_final_reward_is_paid_once_and_adds_up(endo):
  task, episode, _, _ = endo
  terms = episode.reward_terms
  assert set(terms) == {'final/max_rear_height_m', 'final/phases_completed',
                        'final/max_front_height_m'}
  o = episode.outcomes
  assert terms['final/max_rear_height_m'] == pytest.approx(
      5 * min(o['max_rear_height_m'], 0.3))
  assert terms['final/phases_completed'] == o['phases_completed']
  assert terms['final/max_front_height_m'] == pytest.approx(
      -10 * max(0.0, o['max_front_height_m'] - 0.05))
  assert episode.ret == pytest.approx(sum(terms.values()))
  del task


def test_environment_runs_the_same_phases():
  """The dm_control Environment runs the same task code: same return and
  outcomes as run_episode for the same initial state and actions."""
  cfg = _cfg('endo_lift')
  task, physics = rollout.build(cfg)
  episode = rollout.run_episode(task, physics, Clock(3), 5)
  env = rollout.environment(cfg, decorate=False)
  env.task._random = np.random.RandomState(5)
  ts, total = env.reset(), 0.0
  while not ts.last():
    ts = env.step(np.full(3, 0.3))
    total += ts.reward or 0.0
  assert total == pytest.approx(episode.ret)
  assert env.task.outcome_values() == episode.outcomes


def test_frozen_policy_is_the_zoo_file():
  task, _ = rollout.build(_cfg('curb'))
  frozen = task._phase_frozen[0][0]
  assert frozen.source == 'zoo:balance_steer'
  assert [s.name for s in frozen.states] == ['handlebar', 'handlebar_error',
                                             'roll', 'roll_rate']
  assert frozen.actions == ('steer_rate',)
  zoo = policies.load(zoo_lib.path('balance_steer'))
  obs = np.array([0.1, -0.2, 0.3, 0.05])
  assert frozen.policy.act(0.0, obs) == pytest.approx(zoo.act(0.0, obs))


@pytest.mark.parametrize('phase,key,value,message', [
    (1, 'frozen', ['zoo:nothing'], 'no such zoo policy'),
    (0, 'hold', {'steer_rate': 0.0},
     "hold.steer_rate: already driven by frozen 'zoo:balance_steer'"),
    (0, 'search', True,
     'hold.front_brake: already driven by the searched policy'),
    (1, 'hold', {'steer_rate': 0.0}, 'already driven by frozen'),
    (1, 'reward', [{'term': 'upright'}], None),
    (0, 'end', {'signal': 'pitch'}, 'exactly one of above: or below:'),
    (0, 'end', {'after': 1}, r"unknown key\(s\) \['after'\]"),
    (0, 'end', {'signal': 'lift_height', 'above': 1},
     'not a state or an outcome'),
    (0, 'start', {'sitting': True}, r"unknown key\(s\) \['sitting'\]"),
    (0, 'hold', {'front_brake': 2}, 'must be a normalized action'),
    (0, 'name', 'lift', 'phase names must be unique'),
    (0, 'end', {'time': 0}, 'end.time'),
    (0, 'colour', 'red', 'colour'),
])
def test_bad_phases_fail_at_config_time(phase, key, value, message):
  cfg = _cfg('endo_lift')
  cfg['task']['phases'][phase][key] = value
  if message is None:
    rollout.build(cfg)  # a valid change
    return
  with pytest.raises((ConfigError, ValueError), match=message):
    rollout.build(cfg)


def test_an_action_driven_twice_fails():
  cfg = _cfg('curb', 'task.actions=[steer_rate,rear_accel]')
  with pytest.raises(ConfigError, match="action 'steer_rate' is driven by "
                     "both the searched policy and frozen "
                     "'zoo:balance_steer'"):
    rollout.build(cfg)


def test_final_reward_is_paid_on_a_fall_and_at_the_horizon():
  """The final terms are paid on the episode's last step, whichever ends
  it: a fall, the last phase, or the horizon of a task without phases."""
  cfg = _cfg('endo_lift')
  cfg['task']['phases'] = []          # no phases: the horizon ends it
  cfg['task']['horizon'] = 30
  task, physics = rollout.build(cfg)
  episode = rollout.run_episode(task, physics, Clock(3, -1.0), 0)
  assert episode.steps == 30 and not episode.fallen
  assert episode.reward_terms['final/phases_completed'] == 0.0
  assert episode.reward_terms['final/max_rear_height_m'] == pytest.approx(
      5 * min(episode.outcomes['max_rear_height_m'], 0.3))
  assert episode.ret == pytest.approx(sum(episode.reward_terms.values()))
  # A full brake and the pelvis thrown forward: over the bars.
  cfg = _cfg('endo_lift')
  task, physics = rollout.build(cfg)
  episode = rollout.run_episode(task, physics, Clock(3, 1.0), 0)
  assert episode.fallen
  assert episode.outcomes['phases_completed'] == 1.0
  assert episode.reward_terms['final/phases_completed'] == 1.0
  assert episode.ret == pytest.approx(sum(episode.reward_terms.values()))


def test_start_settings_by_hand():
  """Each start key sets its target (`nominal`: the task's initial speed);
  `chain` engages or releases the chain."""
  from bikestunts.tasks import actions as actions_lib  # pylint: disable=import-outside-toplevel
  from bikestunts.tasks import phases as phases_lib  # pylint: disable=import-outside-toplevel

  class Chain:
    engaged = None

    def set_chain(self, engaged):
      self.engaged = engaged
  spec = phases_lib.PhaseSpec(name='p', start={
      'chain': 0, 'pelvis': [0.1, -0.05, 0.02], 'torso': [0.3, 0.0, -0.1],
      'wheel_speed': 'nominal', 'seated': False, 'front_brake': 12.0,
      'handlebar': 0.2})
  targets, physics = actions_lib.Targets(wheel_speed=1.0, seated=True), Chain()
  phases_lib.apply_start(spec, targets, 3.5, physics)
  assert physics.engaged is False
  assert targets.pelvis == [0.1, -0.05, 0.02]
  assert targets.torso == [0.3, 0.0, -0.1]
  assert targets.wheel_speed == 3.5 and targets.seated is False
  assert targets.front_brake == 12.0 and targets.handlebar == 0.2
  spec = phases_lib.PhaseSpec(name='p', start={'chain': True,
                                               'wheel_speed': 2.0})
  phases_lib.apply_start(spec, targets, 3.5, physics)
  assert physics.engaged is True and targets.wheel_speed == 2.0


def test_phase_ends_by_hand():
  from bikestunts.tasks import phases as phases_lib  # pylint: disable=import-outside-toplevel
  timed = phases_lib.PhaseSpec(name='p', end={'time': 0.5})
  assert not phases_lib.ended(timed, 0.49, {})
  assert phases_lib.ended(timed, 0.5, {})
  above = phases_lib.PhaseSpec(name='p', end={'signal': 'x', 'above': 1.0})
  assert not phases_lib.ended(above, 9.0, {'x': 1.0})   # strictly above
  assert phases_lib.ended(above, 0.0, {'x': 1.001})
  below = phases_lib.PhaseSpec(name='p', end={'signal': 'x', 'below': 1.0,
                                              'time': 2.0})
  assert not phases_lib.ended(below, 0.0, {'x': 1.0})   # strictly below
  assert phases_lib.ended(below, 0.0, {'x': 0.999})
  assert phases_lib.ended(below, 2.0, {'x': 5.0})        # whichever first
  assert not phases_lib.ended(phases_lib.PhaseSpec(name='p'), 99.0, {})


def test_a_frozen_policy_sees_its_normalized_states_and_the_phase_clock():
  from bikestunts.tasks import phases as phases_lib  # pylint: disable=import-outside-toplevel
  from bikestunts.tasks import states as states_lib  # pylint: disable=import-outside-toplevel

  class Echo:
    def act(self, t, obs):
      return np.concatenate([[t], obs])
  states = tuple(states_lib.lookup(['roll', 'handlebar']))
  frozen = phases_lib.Frozen('x', Echo(), states, ('steer_rate',))
  out = frozen.act(0.25, {'roll': 0.05, 'handlebar': 0.1, 'pitch': 9.0})
  assert out.tolist() == pytest.approx([0.25, 0.05 / 0.1, 0.1 / 0.2])


def test_phases_completed_counts_as_each_phase_ends():
  task, physics = rollout.build(_cfg('endo_lift'))
  seen = []
  rollout.run_episode(task, physics, Clock(3, 0.0), 1, recorder=lambda t, p:
                      seen.append((t.step_phase, t.phase,
                                   t.outcomes.values['phases_completed'])))
  for step_phase, phase, completed in seen:
    # After a step, the phases before the current one have completed (the
    # last one also when it ended the episode).
    assert completed in (phase, phase + 1.0)
    assert completed >= step_phase
  assert seen[49][2] == 1.0 and seen[48][2] == 0.0   # the approach: 0.5 s


# ---- replaying a trained stunt (recovery controllers) -----------------------

def test_a_replay_stands_for_the_stunts_phases_frozen():
  phases = phases_lib.expand_replays(
      [{'replay': 'zoo:endo_lift', 'until': 'lift'}, {'name': 'recover'}],
      'task.phases')
  assert [p['name'] for p in phases] == ['approach', 'lift', 'recover']
  approach, lift, _ = phases
  assert approach['frozen'] == ['zoo:balance_steer']     # as it was
  assert lift['frozen'] == ['zoo:balance_steer', 'zoo:endo_lift']
  assert not approach['search'] and not lift['search']
  assert approach['reward'] == lift['reward'] == []
  run = zoo_lib.run_config('endo_lift')['task']['phases']
  assert lift['start'] == run[1]['start'] and lift['end'] == run[1]['end']
  assert approach['hold'] == run[0]['hold']
  whole = phases_lib.expand_replays([{'replay': 'zoo:endo_lift'}], 'p')
  assert [p['name'] for p in whole] == ['approach', 'lift', 'recover']


@pytest.mark.parametrize('entry,message', [
    ({'replay': 'zoo:endo_lift', 'until': 'landing'},
     r"until='landing': not a phase of zoo:endo_lift; valid: "
     r"\['approach', 'lift', 'recover'\]"),
    ({'replay': 'zoo:balance_steer'}, 'has no phases to replay'),
    ({'replay': 'zoo:endo_lift', 'end': {'time': 1}},
     r"unknown key\(s\) \['end'\] beside replay"),
    ({'replay': 'zoo:nothing'}, 'no such zoo policy'),
])
def test_a_bad_replay_fails_at_config_time(entry, message):
  cfg = _cfg('endo_lift_recover')
  cfg['task']['phases'][0] = entry
  with pytest.raises(ConfigError, match=message):
    rollout.build(cfg)


def test_the_replayed_stunt_moves_exactly_as_the_stunt():
  """endo_lift_recover's first 1.5 s are zoo:endo_lift's own episode (on
  the same flat ground, same seed), step for step."""
  rows = {}
  for name, policy in (('endo_lift', policies.load(zoo_lib.path(
      'endo_lift'))), ('endo_lift_recover', Clock(1, 0.0))):
    task, physics = rollout.build(_cfg(name, 'terrain=flat'))
    rec = trajectory.Recorder()
    rollout.run_episode(task, physics, policy, 3, recorder=rec)
    rows[name] = rec.arrays()
  n = 150   # the approach and the lift
  a, b = rows['endo_lift'], rows['endo_lift_recover']
  assert (a['phase'][:n] == b['phase'][:n]).all() and a['phase'][n - 1] == 1
  np.testing.assert_array_equal(a['cycle_qpos'][:n], b['cycle_qpos'][:n])
  assert b['phase'][n] == 2 and len(b['phase']) > n
