"""Stunt outcomes on constructed trajectories, and each stunt's success rule.

A trajectory here is a list of `outcomes.Sample`s (tire heights, contacts,
hub positions, yaw) fed to `Outcomes.add`, as `after_step` does with the
measured ones; the expected outcomes are counted by hand.
"""


import dataclasses

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework.sim import terrain as terrain_lib
from bikestunts.tasks import outcomes as outcomes_lib
from bikestunts.tasks import rollout

DT = 0.01


def _build(task):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=[f'task={task}', 'algo=cma',
                                      'policy=spline'])
  return rollout.build(OmegaConf.to_container(cfg, resolve=True))


@pytest.fixture(scope='module', params=['curb', 'endo_lift', 'pivot',
                                        'bunny_hop', 'stairs',
                                        'endo_lift_recover', 'endo_balance',
                                        'endo', 'back_hop'])
def stunt(request):
  task, physics = _build(request.param)
  task.initialize_episode(physics)
  return request.param, task


def sample(hf=0.0, hr=0.0, cf=None, cr=None, xf=1.0, xr=0.0, zf=0.0, zr=0.0,
           yaw=0.0, xy=(0.0, 0.0), touched=False, roll=0.0, yaw_rate=0.0):
  """A step's sample; a tire below 2 cm is in contact unless told."""
  return outcomes_lib.Sample(
      height={'front_wheel': hf, 'rear_wheel': hr},
      contact={'front_wheel': hf < 0.02 if cf is None else cf,
               'rear_wheel': hr < 0.02 if cr is None else cr},
      hub_x={'front_wheel': xf, 'rear_wheel': xr},
      bottom_z={'front_wheel': zf, 'rear_wheel': zr}, yaw=yaw,
      xy=np.array(xy, float), touched_obstacle=touched, roll=roll,
      yaw_rate=yaw_rate)


def run(task, samples, fall_at=None):
  """Feeds `samples` (one per step from t = DT) into a fresh accumulator;
  returns the outcomes."""
  out = task.outcomes
  out.start(samples[0])
  for k, s in enumerate(samples[1:], start=1):
    out.add(s, k * DT, upright=fall_at is None or k < fall_at)
    if fall_at is not None and k >= fall_at:
      break
  return dict(out.values)


def test_tire_up_runs_heights_and_clearance(stunt):
  _, task = stunt
  # 5 steps level; 30 steps rear up 0.25 m on the front wheel (an endo); 10
  # level; 20 steps both up (min height 0.3 m at the top); 10 level.
  traj = ([sample()] * 6 + [sample(hr=0.25)] * 30 + [sample()] * 10
          + [sample(hf=0.4, hr=0.3)] * 20 + [sample()] * 10)
  v = run(task, traj)
  assert v['rear_up_s'] == pytest.approx(0.30)
  assert v['front_up_s'] == 0.0
  assert v['both_up_s'] == pytest.approx(0.20)
  assert v['max_rear_height_m'] == pytest.approx(0.3)
  assert v['max_front_height_m'] == pytest.approx(0.4)
  assert v['max_clearance_m'] == pytest.approx(0.3)
  # Landed at step 66 (t = 0.66 s); upright to t = 0.75 s.
  assert v['after_landing_s'] == pytest.approx(0.09)
  assert v['upright_s'] == pytest.approx(0.75)


def test_a_tire_just_under_two_cm_is_not_up(stunt):
  _, task = stunt
  v = run(task, [sample()] + [sample(hr=0.0199, cr=False)] * 50)
  assert v['rear_up_s'] == 0.0 and v['both_up_s'] == 0.0


def test_wheelie_run_needs_the_rear_tire_on_the_ground(stunt):
  _, task = stunt
  v = run(task, [sample()] + [sample(hf=0.1)] * 20
          + [sample(hf=0.1, hr=0.05)] * 5 + [sample(hf=0.1)] * 40)
  assert v['front_up_s'] == pytest.approx(0.40)   # the longer run counts
  assert v['both_up_s'] == pytest.approx(0.05)


def test_back_hops_keep_the_front_lifted_and_are_counted(stunt):
  """A back hop: the front up 1 s, the rear tire leaving the ground three
  times in it (each 5 steps, 4 cm up); a rear tire above 2 cm but still in
  contact, or rising without having touched down, is no new hop."""
  _, task = stunt
  hop = [sample(hf=0.3, hr=0.04)] * 5
  down = [sample(hf=0.3)] * 10
  traj = [sample()] + down + hop + down + hop + [sample(hf=0.3, hr=0.03)] + hop
  traj += down + [sample(hf=0.3, hr=0.03, cr=True)] * 3 + hop + down
  traj += [sample()] * 5 + down + hop    # a second lift, one hop
  v = run(task, traj)
  assert v['rear_hops'] == 3.0
  assert v['front_lifted_s'] == pytest.approx(0.64)
  assert v['front_up_s'] == pytest.approx(0.13)   # the hops break that one
  assert v['both_up_s'] == pytest.approx(0.11)


def test_a_short_lift_then_a_short_hop_is_no_landing(stunt):
  """The front up 0.06 s, then both up 0.06 s: the front is lifted 0.12 s,
  but no tire-up run reached 0.1 s, so coming down is no landing (the
  bunny hop's after_landing_s must not count from it)."""
  _, task = stunt
  traj = ([sample()] + [sample(hf=0.1)] * 6 + [sample(hf=0.1, hr=0.05)] * 6
          + [sample()] * 20)
  v = run(task, traj)
  assert v['front_lifted_s'] == pytest.approx(0.12)
  assert v['after_landing_s'] == 0.0


def test_heading_change_unwraps_through_pi(stunt):
  """A pivot from yaw 170 deg turning left by 200 deg (through ±180) with
  the rear up: heading change 200 deg, all of it within the rear-up run."""
  _, task = stunt
  yaws = np.radians(170 + np.linspace(0, 200, 101))
  yaws = (yaws + np.pi) % (2 * np.pi) - np.pi
  traj = [sample(yaw=yaws[0])] + [sample(hr=0.1, yaw=y) for y in yaws[1:]]
  traj += [sample(yaw=yaws[-1])] * 10
  v = run(task, traj)
  assert v['heading_change_deg'] == pytest.approx(200, abs=1e-6)
  assert v['rear_up_turn_deg'] == pytest.approx(200 - 2, abs=1e-6)
  assert v['rear_up_s'] == pytest.approx(1.00)


def test_distance_and_upright_after_a_fall(stunt):
  _, task = stunt
  traj = [sample(xy=(k * 0.03, k * 0.04)) for k in range(100)]
  v = run(task, traj, fall_at=50)
  assert v['upright_s'] == pytest.approx(0.49)     # the fall step is not up
  assert v['distance_m'] == pytest.approx(50 * 0.05)


def test_backward_is_along_the_start_heading(stunt):
  """Heading 90 deg (+y): 0.3 m back along -y, then 2 m forward and 5 m
  sideways: backward 0.3 m (sideways is not backward), distance 5.28 m."""
  _, task = stunt
  yaw = np.pi / 2
  back = [sample(yaw=yaw, xy=(0.0, -0.01 * k)) for k in range(31)]
  ahead = [sample(yaw=yaw, xy=(-0.05 * k, -0.3 + 0.02 * k))
           for k in range(1, 101)]
  v = run(task, back + ahead)
  assert v['backward_m'] == pytest.approx(0.3)
  assert v['distance_m'] == pytest.approx(np.hypot(5.0, 1.7))


def test_settled_counts_the_last_unbroken_calm_time(stunt):
  """Settled: both tires down, lean <= 0.1 rad, yaw rate <= 0.3 rad/s;
  any step outside restarts the count."""
  _, task = stunt
  calm = sample(roll=0.09, yaw_rate=-0.29)
  v = run(task, [calm] * 31)
  assert v['settled_s'] == pytest.approx(0.30)
  for upset in (sample(roll=-0.11), sample(yaw_rate=0.31),
                sample(hr=0.05)):
    v = run(task, [calm] * 31 + [upset] + [calm] * 12)
    assert v['settled_s'] == pytest.approx(0.12), upset
  v = run(task, [calm] * 31, fall_at=20)   # a fall ends it
  assert v['settled_s'] == 0.0


def test_curb_outcomes():
  task, physics = _build('curb')
  task.initialize_episode(physics)
  x, h = 5.0, 0.12
  assert task.outcomes.features['curb'] == {'x': x, 'height': h}
  traj = [sample(xf=3.0, xr=2.0)]
  traj += [sample(xf=x + 0.1, xr=x - 0.9, zf=h)] * 10   # front on top
  traj += [sample(xf=x + 1.2, xr=x + 0.06, zf=h, zr=h - 0.02)] * 300
  v = run(task, traj, fall_at=250)
  assert v['front_climbed'] == 1.0 and v['curb_climbed'] == 1.0
  assert v['after_climb_s'] == pytest.approx((249 - 11) * DT)
  assert v['feature_distance_m'] == pytest.approx(x - (x + 1.2))
  # The rear hub past the face but its tire below the top: not climbed.
  v = run(task, [sample(xf=3.0, xr=2.0)]
          + [sample(xf=x + 1.2, xr=x + 0.1, zf=h, zr=h - 0.04)] * 10)
  assert v['front_climbed'] == 1.0 and v['curb_climbed'] == 0.0


def test_obstacle_outcomes():
  task, physics = _build('bunny_hop')
  task.initialize_episode(physics)
  x = task.outcomes.features['obstacle']['x']
  v = run(task, [sample(xf=x - 2, xr=x - 3)]
          + [sample(xf=x + 1.1, xr=x + 0.1)] * 5)
  assert v['obstacle_passed'] == 1.0 and v['obstacle_touched'] == 0.0
  v = run(task, [sample(xf=x - 2, xr=x - 3), sample(touched=True)])
  assert v['obstacle_touched'] == 1.0 and v['obstacle_passed'] == 0.0


def test_stairs_count_the_drops_the_rear_hub_passed():
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=['task=stairs'])
  task, physics = rollout.build(OmegaConf.to_container(cfg, resolve=True))
  task.initialize_episode(physics)
  edges = task.outcomes.features['steps']['edges']
  x0 = terrain_lib.stairs_run_up(seed=0, run_up=5.0, run_up_jitter=0.5)
  assert edges == pytest.approx([x0 + 0.8 * k for k in range(5)])
  v = run(task, [sample()] + [sample(xf=x0 + 2.2, xr=x0 + 1.7)] * 3)
  assert v['steps_descended'] == 3.0
  assert v['feature_distance_m'] == pytest.approx(-2.2)
  assert v['after_stairs_s'] == 0.0


def test_time_upright_after_the_stairs():
  """after_stairs_s counts from the step the rear hub passed the last drop
  (both hubs past it), to the fall."""
  task, physics = _build('stairs')
  task.initialize_episode(physics)
  last = task.outcomes.features['steps']['edges'][-1]
  traj = [sample()]
  traj += [sample(xf=last + 0.5, xr=last - 0.49)] * 20    # front past only
  traj += [sample(xf=last + 1.1, xr=last + 0.11)] * 200   # both past
  traj += [sample(xf=last - 3.0, xr=last - 2.0)] * 100    # back, beside them
  v = run(task, traj, fall_at=250)
  assert v['steps_descended'] == 5.0
  assert v['after_stairs_s'] == pytest.approx((249 - 21) * DT)
  # A fall before the last drop: never descended, no time after.
  v = run(task, traj, fall_at=15)
  assert v['steps_descended'] == 4.0 and v['after_stairs_s'] == 0.0


def test_time_to_the_feature_is_distance_over_speed():
  task, physics = _build('bunny_hop')
  task.initialize_episode(physics)
  x = task.outcomes.features['obstacle']['x']
  traj = [sample(xf=x - 3.0, xr=x - 4.0)]
  traj += [dataclasses.replace(sample(xf=x - 1.6, xr=x - 2.6), speed=4.0)]
  assert run(task, traj)['feature_time_s'] == pytest.approx(0.4)
  traj[-1] = dataclasses.replace(traj[-1], speed=0.0)   # at least 0.1 m/s
  assert run(task, traj)['feature_time_s'] == pytest.approx(16.0)


# ---- each stunt's success rule on both sides of each criterion -------------

GOOD = {
    'curb': dict(curb_climbed=1.0, after_climb_s=3.0),
    'endo_lift': dict(max_rear_height_m=0.2, phases_completed=2.0,
                      max_front_height_m=0.05),
    'endo_lift_recover': dict(max_rear_height_m=0.2, phases_completed=3.0,
                              max_front_height_m=0.05, settled_s=1.0),
    'pivot': dict(rear_up_turn_deg=150.0, after_landing_s=2.0),
    'bunny_hop': dict(obstacle_passed=1.0, obstacle_touched=0.0,
                      after_landing_s=2.0, both_up_s=0.1),
    'stairs': dict(steps_descended=5.0, after_stairs_s=2.0),
    'endo_balance': dict(max_rear_height_m=0.2, phases_completed=2.0,
                         max_front_height_m=0.05, rear_up_s=5.5),
    'back_hop': dict(front_lifted_s=10.0, rear_hops=3.0),
}
GOOD['endo'] = GOOD['endo_balance']   # the same rule after a higher lift
BAD = {   # each alone fails the rule
    'curb': [dict(curb_climbed=0.0), dict(after_climb_s=2.99)],
    'endo_lift': [dict(max_rear_height_m=0.199), dict(phases_completed=1.0),
                  dict(max_front_height_m=0.051)],
    'endo_lift_recover': [dict(max_rear_height_m=0.199),
                          dict(phases_completed=2.0),
                          dict(max_front_height_m=0.051),
                          dict(settled_s=0.99)],
    'pivot': [dict(rear_up_turn_deg=149.0), dict(after_landing_s=1.99)],
    'bunny_hop': [dict(obstacle_passed=0.0), dict(obstacle_touched=1.0),
                  dict(after_landing_s=1.99), dict(both_up_s=0.0)],
    'stairs': [dict(steps_descended=4.0), dict(after_stairs_s=1.99)],
    'endo_balance': [dict(rear_up_s=5.49), dict(max_front_height_m=0.051)],
    'back_hop': [dict(front_lifted_s=9.99), dict(rear_hops=2.0)],
}
BAD['endo'] = BAD['endo_balance']


def _set(task, values, fallen=False):
  task.outcomes.values = {n: 0.0 for n in task.outcomes.names}
  task.outcomes.values.update(values)
  task.steps, task.fallen, task.diverged, task.done = 10, fallen, False, True


def test_stunt_success_rules(stunt):
  name, task = stunt
  _set(task, GOOD[name])
  assert task.succeeded(), name
  # A fall after the stunt does not undo it where the rule counts upright
  # steps (the back hop's asks for no fall at all); a diverged simulation
  # always does.
  _set(task, GOOD[name], fallen=True)
  assert task.succeeded() == (task.spec.success.upright_steps is not None)
  task.diverged = True
  assert not task.succeeded()
  for bad in BAD[name]:
    _set(task, {**GOOD[name], **bad})
    assert not task.succeeded(), (name, bad)


def test_success_rules_name_only_measured_outcomes(stunt):
  name, task = stunt
  rule = task.spec.success
  used = set(rule.at_least) | set(rule.at_most)
  assert used and used <= set(task.outcomes.names), name


def test_unknown_outcome_is_a_config_error():
  from bikestunts.framework.config import ConfigError
  with pytest.raises(ConfigError, match=r'task.success.at_least.lift_m: '
                     'unknown outcome'):
    with initialize_config_module(config_module='bikestunts.conf',
                                  version_base=None):
      cfg = compose('train', overrides=['task=curb',
                                        '+task.success.at_least.lift_m=1'])
    rollout.build(OmegaConf.to_container(cfg, resolve=True))


def test_an_outcome_the_terrain_lacks_is_a_config_error():
  from bikestunts.framework.config import ConfigError
  with pytest.raises(ConfigError, match='curb_climbed: an outcome this '
                     'terrain does not have'):
    with initialize_config_module(config_module='bikestunts.conf',
                                  version_base=None):
      cfg = compose('train', overrides=['task=curb', 'terrain=flat'])
    rollout.build(OmegaConf.to_container(cfg, resolve=True))


def test_final_reward_by_hand():
  term = outcomes_lib.parse_final(
      [{'outcome': 'max_front_height_m', 'scale': -10, 'offset': 0.05}],
      'x')[0]
  assert outcomes_lib.final_value(term, {'max_front_height_m': 0.08}) == (
      pytest.approx(-0.3))
  assert outcomes_lib.final_value(term, {'max_front_height_m': 0.01}) == 0.0
  capped = outcomes_lib.parse_final([{'outcome': 'max_rear_height_m',
                                      'scale': 5, 'cap': 0.3}], 'x')[0]
  assert outcomes_lib.final_value(capped, {'max_rear_height_m': 0.5}) == (
      pytest.approx(1.5))
  assert outcomes_lib.final_value(capped, {'max_rear_height_m': 0.2}) == (
      pytest.approx(1.0))


class _Still:
  """All-zero normalized actions (the task's action count)."""

  def __init__(self, task):
    self.n = len(task.action_names)

  def act(self, t, obs):
    del t, obs
    return np.zeros(self.n)


def test_the_search_skips_outcomes_only_where_the_task_reads_none():
  """report_outcomes=False (the search) leaves out the stunt outcomes of a
  task that reads none, with the same return; a stunt task still measures
  the ones its rule needs, and every outcome is the same as eval's."""
  task, physics = _build('balance_steer')
  assert task.outcomes_read() == []
  full = rollout.run_episode(task, physics, _Still(task), seed=3)
  lean = rollout.run_episode(task, physics, _Still(task), seed=3,
                             report_outcomes=False)
  assert full.outcomes and not lean.outcomes
  assert lean.ret == full.ret and lean.steps == full.steps
  task, physics = _build('curb')
  assert 'curb_climbed' in task.outcomes_read()
  policy = _Still(task)
  full = rollout.run_episode(task, physics, policy, seed=3)
  lean = rollout.run_episode(task, physics, policy, seed=3,
                             report_outcomes=False)
  assert lean.outcomes == full.outcomes and lean.ret == full.ret



def test_feature_distance_is_to_the_next_feature_ahead():
  # A course: the curb at 7 m, then the first drop of the stairs at 20 m.
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=['task=stairs'])
  plain = OmegaConf.to_container(cfg, resolve=True)
  plain['terrain'] = dict(kind='course', curb_x=7.0, stairs_x=20.0)
  task, physics = rollout.build(plain)
  task.initialize_episode(physics)
  for hub, expected in ((3.0, 4.0), (7.5, 12.5), (25.0, -5.0)):
    v = run(task, [sample()] + [sample(xf=hub, xr=hub - 1.0)])
    assert v['feature_distance_m'] == pytest.approx(expected), hub
