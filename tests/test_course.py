"""bikestunts-course: the ride driven by a script. The course terrain, the
path follower, course checks, and course=paper against its target (the
goal without a fall in at least 90% of 20 seeds)."""

import json
import math
import os
import subprocess
import sys

import imageio.v2 as imageio
import pytest

from bikestunts.framework import config as config_lib
from bikestunts.framework.ride import course as course_lib
from bikestunts.framework.sim import terrain as terrain_lib

BIN = os.path.dirname(sys.executable)


def test_the_course_terrain_has_a_curb_up_then_stairs_down():
  arena = terrain_lib.build(dict(kind='course', curb_x=7.0, curb_height=0.12,
                                 stairs_x=20.0, step_count=5,
                                 step_height=0.15, step_depth=0.8))
  f = arena.features
  assert f['curb'] == {'x': 7.0, 'height': 0.12}
  assert f['steps']['edges'] == pytest.approx([20.0, 20.8, 21.6, 22.4, 23.2])
  geoms = {g.name: g for g in arena.model.worldbody.find_all('geom')}
  top = lambda g: g.pos[2] + g.size[2]   # pylint: disable=unnecessary-lambda-assignment
  assert top(geoms['run_up']) == pytest.approx(0.0)
  assert top(geoms['walk']) == pytest.approx(0.12)
  assert [top(geoms[f'step{i}']) for i in range(1, 5)] == pytest.approx(
      [-0.03, -0.18, -0.33, -0.48])
  assert geoms['ground'].pos[2] == pytest.approx(0.12 - 5 * 0.15)
  assert geoms['goal'].contype == 0 and geoms['path0'].contype == 0


def test_pursuit_aims_at_the_route_ahead():
  path = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)]
  assert course_lib.pursuit((2.0, 0.0), 0.0, path, 3.0) == pytest.approx(0.0)
  # 1 m right of the route: the point 3 m on is up and to the left.
  assert course_lib.pursuit((2.0, -1.0), 0.0, path, 3.0) == pytest.approx(
      math.atan2(1.0, 3.0))
  # Round the corner: 2 m before it, the point is 1 m up the next leg.
  assert course_lib.pursuit((8.0, 0.0), 0.0, path, 3.0) == pytest.approx(
      math.atan2(1.0, 2.0))
  # Heading back along -x, the error wraps to the short way round.
  assert abs(course_lib.pursuit((2.0, 0.0), math.pi, path, 3.0)) == (
      pytest.approx(math.pi))
  # Past the end: on along the last leg.
  assert course_lib.pursuit((10.0, 11.0), math.pi / 2, path,
                            3.0) == pytest.approx(0.0)


@pytest.mark.parametrize('change, message', [
    (dict(speeds=3.0), "unknown key(s) ['speeds']"),
    (dict(terrain={'kind': 'curb'}), 'must be a terrain of kind course'),
    (dict(events=[{'stunt': 'curb'}]), 'events[0]: must be a mapping with an x'),
    (dict(events=[{'x': 1.0, 'jump': 1}]), "events[0]: unknown key(s) ['jump']"),
    (dict(events=[{'x': 'far', 'gust': 1}]), "events[0].x='far': must be a number"),
    (dict(bike='tandem'), "unknown bike 'tandem'"),
    (dict(speed=-1), 'course.speed=-1: must be a number > 0'),
])
def test_a_bad_course_is_a_config_error(change, message):
  cfg = dict(config_lib.load_config('course', 'paper'), **change)
  with pytest.raises(config_lib.ConfigError) as error:
    course_lib.Course.from_config(cfg)
  assert message in str(error.value)


def test_a_stunt_or_balance_policy_that_cannot_run_is_refused_before_the_run():
  cfg = config_lib.load_config('course', 'paper')
  with pytest.raises(config_lib.ConfigError, match='bunny_hop'):
    course_lib.Runner(course_lib.Course.from_config(
        dict(cfg, events=[{'x': 1.0, 'stunt': 'bunny_hop'}])))
  with pytest.raises(config_lib.ConfigError, match='balance policy'):
    course_lib.Runner(course_lib.Course.from_config(
        dict(cfg, events=[{'x': 1.0, 'balance': 'zoo:curb'}])))


@pytest.fixture(scope='module')
def paper():
  return course_lib.Runner(course_lib.load('paper'))


def test_the_paper_course_climbs_the_curb_takes_the_gust_and_stairs(paper):
  result = paper.run(3)
  assert result['reached_goal'] and result['falls'] == 0
  assert result['performed'] == ['curb'] and result['curb_climbed'] == 1.0
  assert result['steps_descended'] == 5.0
  fired = [k for e in result['events'] for k in e if k in (
      'stunt', 'started', 'gust', 'balance')]
  assert fired == ['stunt', 'started', 'gust', 'balance', 'balance']
  assert result['goal_distance_m'] <= 1.5


@pytest.mark.slow
def test_the_paper_course_meets_its_target_on_20_seeds(paper):
  # The target of the paper's video (issue 14): the goal without a fall in
  # at least 18 of 20 seeds; the seed draws the start, the gust's side and
  # place. Measured: 20 of 20.
  results = [paper.run(seed) for seed in range(20)]
  reached = [r['reached_goal'] and not r['falls'] for r in results]
  assert sum(reached) >= 18, [r for r in results if not r['reached_goal']]
  sides = {next(e['gust'] for e in r['events'] if 'gust' in e)
           for r in results}
  assert sides == {1.0, -1.0}            # the seed picks the side


def test_the_app_films_a_strip_and_scores_several_seeds(tmp_path):
  strip = tmp_path / 'strip.png'
  proc = subprocess.run([os.path.join(BIN, 'bikestunts-course'), 'seed=1',
                         f'strip={strip}'], capture_output=True, text=True)
  assert proc.returncode == 0, proc.stderr
  result = json.loads(proc.stdout.strip().splitlines()[-1])
  assert result['reached_goal'] and result['course'] == 'paper'
  image = imageio.imread(strip)
  stills = len(course_lib.load('paper').stills) + 1
  assert image.shape == (240, 320 * stills, 3)
  assert image.reshape(-1, 3).std(axis=0).min() > 10
  proc = subprocess.run([os.path.join(BIN, 'bikestunts-course'), 'seeds=2'],
                        capture_output=True, text=True, check=True)
  lines = [json.loads(l) for l in proc.stdout.strip().splitlines()]
  assert [l['seed'] for l in lines[:2]] == [0, 1]
  assert lines[-1] == dict(course='paper', seeds=2, reached_goal=1.0)


@pytest.mark.parametrize('args, message', [
    (['course=moon'], "unknown course 'moon'"),
    (['seeds=3', 'video=a.mp4'], 'video= and strip= film one run'),
    (['sede=3'], 'sede'),
    (['strip=3'], 'strip=3: must be the path of a file to write'),
    (['seeds=0'], 'seeds=0'),
])
def test_bad_options_exit_2_with_one_line(args, message):
  proc = subprocess.run([os.path.join(BIN, 'bikestunts-course'), *args],
                        capture_output=True, text=True)
  assert proc.returncode == 2 and message in proc.stderr, proc.stderr
  assert len(proc.stderr.strip().splitlines()) == 1


@pytest.mark.slow
def test_three_different_stunts_chain_in_at_least_half_of_20_seeds():
  # course=chain_bmx: ride, bunny hop over an obstacle, ride, endo lift,
  # ride, curb lift, ride to the goal (issue 14's chain target: 50% of 20
  # seeds). Measured: 20 of 20 (60 of 60) reach the goal with all three
  # performed; 15 of 20 before stunts began at level cranks.
  done, results = _chained('chain_bmx', ['bunny_hop', 'endo_lift',
                                         'curb_bmx'])
  assert done >= 10, results


@pytest.mark.slow
def test_the_chain_with_the_endo_lifts_learned_recovery_reaches_the_goal():
  # The same course with the endo lift's learned recovery controller
  # (zoo:endo_lift_recover) in place of its last phase. Measured: 20 of 20
  # (60 of 60); 19 of 20 (53 of 60) before stunts began at level cranks.
  done, results = _chained('chain_bmx_recover',
                           ['bunny_hop', 'endo_lift_recover', 'curb_bmx'])
  assert done >= 17, results


def _chained(name, stunts):
  """(seeds of 0-19 that reach the goal with all `stunts` performed, each
  seed's stunts and end position for the failure message)."""
  runner = course_lib.Runner(course_lib.load(name))
  results = [runner.run(seed) for seed in range(20)]
  done = [r for r in results if r['reached_goal'] and not r['falls']
          and r['performed'] == stunts]
  return len(done), [(r['seed'], r['performed'], r['position'])
                     for r in results]


@pytest.mark.parametrize('layout, message', [
    (dict(curb_x=30.0, stairs_x=20.0), 'need 0 < curb_x (30.0) < stairs_x'),
    (dict(curb_x=7.0, obstacle_x=6.5), 'must lie on the run-up'),
])
def test_a_course_terrain_that_does_not_fit_is_refused(layout, message):
  with pytest.raises(ValueError) as error:
    terrain_lib.build(dict(kind='course', **layout))
  assert message in str(error.value)
