"""The interactive ride: commands steer the learned balance policy, zoo
stunts start from the ride and hand back to it, and bikestunts-ride runs in
a real window (Xvfb), driven by key events."""

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from bikestunts.framework import config as config_lib
from bikestunts.framework.ride import controller


def until_begun(ride, name):
  """Rides on until a started stunt `name` begins (at level cranks, at
  most half a crank turn later); the ride's message then."""
  for _ in range(60):
    if ride.stunt == name:
      return ride.message
    assert ride.queued == name, ride.message
    ride.step()
  raise AssertionError(f'{name} did not begin: {ride.message}')


def ride_for(ride, seconds, each=None):
  for _ in range(int(round(seconds / 0.01))):
    if each:
      each(ride)
    ride.step()


@pytest.fixture(scope='module')
def road():
  return controller.Ride('road', 'flat', seed=2)


@pytest.fixture(scope='module')
def curb():
  # The curb 7 m ahead: time to slow to the curb lift's speeds first (from
  # 9 m, 2 of 3 seeds fall: docs/interactive.md).
  terrain = dict(config_lib.load_config('terrain', 'curb'), distance=7.0)
  return controller.Ride('road', terrain, seed=2)


@pytest.fixture(scope='module')
def bmx():
  return controller.Ride('bmx', 'flat', seed=2)


@pytest.mark.parametrize('angle', [0.15, -0.15])
def test_the_handlebar_command_turns_the_rider_that_way(road, angle):
  road.reset(seed=3)
  ride_for(road, 0.5)
  road.set_handlebar(angle)
  ride_for(road, 1.0)
  heading = road.status()['heading_deg']
  assert not road.fallen
  # balance_steer follows the command: a left (positive) angle turns left.
  assert np.sign(heading) == np.sign(angle) and abs(heading) > 5, heading


def test_the_speed_command_changes_the_pedalling(road):
  road.reset(seed=3)
  road.change_speed(-1.0)
  ride_for(road, 3.0)
  assert road.status()['speed'] == pytest.approx(3.0, abs=0.25)
  assert road.speed == 3.0 and not road.fallen


def test_the_curb_lift_climbs_the_curb_from_the_ride(curb):
  road = curb
  road.reset(seed=4)
  road.change_speed(-1.0)   # the curb stunt was learned from 2.5-3.5 m/s

  ride_for(road, 0.5)
  # The key arms the lift: the stunt's approach rides on to the curb
  # distance it was learned from (1.2 m), then lifts.
  assert road.start_stunt('curb')[0], road.message
  assert until_begun(road, 'curb') == 'curb: armed'
  ride_for(road, 8.0)
  stunt = road.stunts['curb'].task
  assert road.performed == ['curb'] and not road.fallen
  assert stunt.outcomes.values['curb_climbed'] == 1.0
  assert road.stunt is None and road.active is road.task   # handed back


def test_a_stunt_is_refused_when_its_start_conditions_do_not_hold(curb, bmx):
  road = curb
  road.reset(seed=4)
  ride_for(road, 0.5)
  ok, message = road.start_stunt('curb')   # the start is at 4 ± 0.5 m/s
  assert not ok and message.startswith('curb: needs 2.5-3.5 m/s (now ')
  assert road.message == message and road.stunt is None
  ok, message = road.start_stunt('bunny_hop')
  assert not ok and message == 'bunny_hop: not in the zoo for this cycle'
  assert bmx.unavailable == {'curb_bmx': "needs terrain with ['curb_climbed'] "
                                         '(this terrain has none)'}
  assert 'curb' not in bmx.stunts


def test_a_stunt_waits_until_the_bike_goes_straight(bmx):
  # Settled, as the outcome settled_s counts it: lean <= 0.1 rad, yaw rate
  # <= 0.3 rad/s (a turning bike lifted into an endo went over).
  bmx.reset(seed=2)
  bmx.set_handlebar(0.2)
  ride_for(bmx, 2.0)
  assert abs(bmx.physics.yaw_rate()) > 0.3
  ok, message = bmx.start_stunt('bunny_hop')
  assert not ok and message.startswith(
      'bunny_hop: needs the bike upright and going straight (leaning '), message
  assert 'deg/s)' in message
  bmx.set_handlebar(0.0)
  ride_for(bmx, 3.0)
  assert bmx.start_stunt('bunny_hop')[0], bmx.message


def test_a_stunt_needing_a_terrain_feature_is_not_offered_without_it(road):
  ride = road
  assert 'curb' not in ride.stunts
  assert ride.unavailable['curb'].startswith("needs terrain with "
                                             "['curb_climbed']")


def test_the_bunny_hop_leaves_the_ground_and_rides_on(bmx):
  bmx.reset(seed=5)
  ride_for(bmx, 1.5)
  assert bmx.start_stunt('bunny_hop')[0], bmx.message
  ride_for(bmx, 7.0)
  hop = bmx.stunts['bunny_hop'].task.outcomes.values
  assert bmx.performed == ['bunny_hop'] and not bmx.fallen
  assert hop['both_up_s'] >= 0.05 and hop['max_clearance_m'] > 0.1


def test_the_bunny_hop_from_the_ride_lands_from_every_start_time(bmx):
  # The hop was learned from one standing start, cranks level; from the
  # ride the rider first coasts APPROACH_S (2 s) into its pose, from level
  # cranks. Measured: 40 of these 40 start times land (before the ride
  # waited for level cranks, 36 of 40; with a 1 s coast, 31 of 40).
  landed = 0
  for i, start in enumerate(np.arange(1.0, 5.0, 0.1)):
    bmx.reset(seed=i)
    ride_for(bmx, start)
    assert bmx.start_stunt('bunny_hop')[0], bmx.message
    ride_for(bmx, 7.0)
    landed += bmx.performed == ['bunny_hop'] and not bmx.fallen
  assert landed == 40, landed


def _between_level_cranks(ride):
  """Resets `ride` (seed 0) and rides 1 s on, to a moment when the cranks
  are not level (a key press between two level positions)."""
  ride.reset(seed=0)
  ride_for(ride, 1.0)
  while ride.cranks_level():
    ride.step()


def test_the_bunny_hop_waits_for_level_cranks(bmx):
  _between_level_cranks(bmx)
  assert bmx.start_stunt('bunny_hop') == (True, 'bunny_hop: at level cranks')
  assert bmx.stunt is None and bmx.queued == 'bunny_hop'
  assert bmx.start_stunt('endo_lift') == (
      False, 'endo_lift: bunny_hop waits for level cranks')
  waited = 0.0
  while bmx.stunt is None:
    assert bmx.physics.chain_engaged()   # still pedalling
    crank = bmx.physics.crank_angle()
    bmx.step()
    waited += 0.01
  # It began at the step's start: the crank then within 0.15 rad of level.
  assert abs(math.remainder(crank, math.pi)) <= controller.LEVEL_CRANKS_RAD
  assert 0.0 < waited <= 0.6   # at most half a crank turn at ~4 m/s
  assert bmx.stunt == 'bunny_hop' and bmx.queued is None
  assert bmx.message == 'bunny_hop!'


def test_a_stunt_whose_cranks_do_not_come_level_begins_after_a_second(
    bmx, monkeypatch):
  _between_level_cranks(bmx)
  assert bmx.start_stunt('bunny_hop')[0] and bmx.queued == 'bunny_hop'
  monkeypatch.setattr(bmx.physics, 'crank_angle', lambda: 1.0)  # standing
  ride_for(bmx, controller.LEVEL_CRANKS_WAIT_S - 0.01)
  assert bmx.queued == 'bunny_hop' and bmx.stunt is None
  ride_for(bmx, 0.02)
  assert bmx.stunt == 'bunny_hop' and bmx.queued is None


def test_a_gust_pushes_the_rider_who_stays_up(bmx):
  def max_sideways(gust):
    bmx.reset(seed=6)
    ride_for(bmx, 1.0)
    if gust:
      bmx.gust()
    ys = []
    ride_for(bmx, 3.0,
             lambda r: ys.append(abs(r.physics.frame_position()[1])))
    return max(ys)

  calm, windy = max_sideways(False), max_sideways(True)
  # Measured: 0.10 m calm, 2.1 m in the gust (and 14 deg off course).
  assert calm < 0.3 and windy > 1.0, (calm, windy)
  assert not bmx.fallen


def test_joystick_events_steer_set_the_speed_and_start_stunts(bmx, tmp_path):
  from bikestunts.framework.ride import viewer
  device = tmp_path / 'js0'
  event = viewer.Joystick.EVENT
  device.write_bytes(b''.join([
      event.pack(0, -32767, 0x02, 0),      # axis 0 full left
      event.pack(1, 0, 0x02, 1),           # axis 1 centred: mid speed
      event.pack(2, 1, 0x01 | 0x80, 1),    # button 1 (initial state): hop
  ]))
  bmx.reset(seed=5)
  session = viewer.Session(bmx)
  session.joystick(viewer.Joystick(str(device)))
  assert bmx.handlebar == pytest.approx(controller.HANDLEBAR_LIMIT)
  assert bmx.speed == pytest.approx(4.0)
  assert bmx.stunt == 'bunny_hop'


def test_the_curb_key_starts_the_curb_lift_of_this_cycle():
  from bikestunts.framework.ride import viewer  # pylint: disable=import-outside-toplevel
  terrain = dict(config_lib.load_config('terrain', 'curb'), distance=7.0)
  ride = controller.Ride('bmx', terrain, seed=2, stunts=['curb', 'curb_bmx'])
  ride.change_speed(-1.0)   # the curb lifts' speeds, 2.5-3.5 m/s
  ride_for(ride, 1.0)       # (the curb is 7 m ahead)
  session = viewer.Session(ride)
  assert session.apply(ord('C')) == 'curb_bmx'
  assert until_begun(ride, 'curb_bmx') == 'curb_bmx: armed'


def test_the_endo_key_takes_the_endo_lift_with_its_learned_recovery(bmx):
  from bikestunts.framework.ride import viewer  # pylint: disable=import-outside-toplevel
  assert 'endo_lift_recover' in bmx.stunts and 'endo_lift' in bmx.stunts
  assert viewer.Session(bmx).apply(ord('E')) == 'endo_lift_recover'


# ---- the window ---------------------------------------------------------------

def _xdotool(display, *args):
  return subprocess.run(['xdotool', *args], env=dict(os.environ,
                                                     DISPLAY=display),
                        capture_output=True, text=True)


@pytest.fixture
def xvfb():
  if not (shutil.which('Xvfb') and shutil.which('xdotool')):
    pytest.skip('Xvfb and xdotool are not installed '
                '(tools/system-packages.sh installs them)')
  display = ':93'
  server = subprocess.Popen(['Xvfb', display, '-screen', '0', '1024x768x24'],
                            stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
  time.sleep(1.0)
  yield display
  server.terminate()
  server.wait()


def _window(display, proc, timeout=120.0):
  deadline = time.time() + timeout
  while time.time() < deadline and proc.poll() is None:
    found = _xdotool(display, 'search', '--name', 'MuJoCo').stdout.split()
    if found:
      return found[0]
    time.sleep(0.5)
  proc.kill()
  out, err = proc.communicate()
  raise AssertionError(f'no viewer window appeared: {out[-500:]} {err[-2000:]}')


def _ride_in_a_window(display, tmp_path, monkeypatch):
  """Runs bikestunts-ride in `display`, hops, turns left; (result, image)."""
  import mss  # pylint: disable=import-outside-toplevel
  import mss.tools  # pylint: disable=import-outside-toplevel
  tmp_path.mkdir(exist_ok=True)
  log = tmp_path / 'ride.json'
  proc = subprocess.Popen(
      [sys.executable, '-m', 'bikestunts.framework.apps.ride', 'bike=bmx',
       'duration=14', f'log={log}'],
      env=dict(os.environ, DISPLAY=display), stdout=subprocess.PIPE,
      stderr=subprocess.PIPE, text=True)
  window = _window(display, proc)
  time.sleep(1.5)
  _xdotool(display, 'key', '--window', window, 'h')   # hop from straight riding
  time.sleep(6.0)
  for _ in range(3):                                   # then turn left
    _xdotool(display, 'key', '--window', window, 'Left')
    time.sleep(0.2)
  time.sleep(2.0)
  shot = tmp_path / 'ride.png'
  monkeypatch.setenv('DISPLAY', display)
  with mss.MSS() as screen:
    image = screen.grab(screen.monitors[1])
    mss.tools.to_png(image.rgb, image.size, output=str(shot))
  try:
    out, err = proc.communicate(timeout=240)
  except subprocess.TimeoutExpired:
    proc.send_signal(signal.SIGUSR1)   # the app dumps its threads' stacks
    time.sleep(2)
    proc.kill()
    out, err = proc.communicate()
    raise AssertionError(f'bikestunts-ride did not end: {out[-1000:]} '
                         f'{err[-3000:]}')
  assert proc.returncode == 0, err
  result = json.loads(out.strip().splitlines()[-1])
  assert json.load(open(log)) == result
  return result, image


@pytest.mark.slow
def test_ride_in_a_window_turns_hops_and_stays_up(xvfb, tmp_path,
                                                  monkeypatch):
  # The key lands at a wall-clock moment, so the hop starts from a state no
  # seed fixes; it lands from all those the tests above tried.
  result, image = _ride_in_a_window(xvfb, tmp_path, monkeypatch)
  assert not result['fallen'], result
  actions = [e['action'] for e in result['events']]
  assert actions == ['bunny_hop'] + ['steer'] * 3, result['events']
  assert result['events'][0]['message'] in ('bunny_hop!',
                                            'bunny_hop: at level cranks')
  assert result['handlebar'] == pytest.approx(0.15)
  assert result['yaw_rate'] > 0.2             # turning left, rad/s
  assert result['performed'] == ['bunny_hop']  # hopped and handed back
  pixels = np.frombuffer(image.rgb, np.uint8).reshape(-1, 3)
  assert pixels.std(axis=0).min() > 10          # a rendered scene, not blank


def test_after_the_bunny_hop_the_rider_pedals_again_and_the_endo_follows(bmx):
  # The hop coasts (chain off); handing back re-engages the chain, so the
  # rider can pedal down to the endo lift's speeds (2.5-3.5 m/s) and lift.
  bmx.reset(seed=2)
  ride_for(bmx, 1.5)
  assert bmx.start_stunt('bunny_hop')[0]
  ride_for(bmx, 6.0)
  assert bmx.performed == ['bunny_hop'] and bmx.physics.chain_engaged()
  bmx.set_speed(3.0)
  for _ in range(500):
    if bmx.start_stunt('endo_lift')[0]:
      break
    bmx.step()
  until_begun(bmx, 'endo_lift')
  ride_for(bmx, 4.0)
  assert bmx.performed == ['bunny_hop', 'endo_lift'] and not bmx.fallen
  assert bmx.outcomes['endo_lift']['max_rear_height_m'] >= 0.2


def test_a_stunt_learned_on_another_cycle_is_not_offered():
  ride = controller.Ride('bmx', 'curb', stunts=['curb', 'bunny_hop'])
  assert ride.unavailable['curb'] == 'learned on the road'
  # On a terrain with a curb but no obstacle, the bunny hop is not armed
  # against the curb: its approach is the 2 s coast.
  assert ride.stunts['bunny_hop'].approach is None


def test_the_balance_policy_can_change_to_one_with_the_same_states(road):
  road.use_balance('zoo:stairs')
  try:
    assert road.active_policy is road.policy
    with pytest.raises(config_lib.ConfigError, match='balance policy'):
      road.use_balance('zoo:curb')
  finally:
    road.use_balance('zoo:balance_steer')


@pytest.mark.parametrize('args, message', [
    (['bike=tandem'], "unknown bike 'tandem'"),
    (['seed=-1'], 'seed=-1'),
    (['duration=0'], 'duration=0: must be a number > 0'),
    (['log=3'], 'log=3: must be the path of a JSON file'),
    (['realtime=maybe'], "realtime='maybe': must be true or false"),
    (['speed=3'], 'speed'),
])
def test_bad_ride_options_exit_2_before_any_window(args, message):
  proc = subprocess.run([sys.executable, '-m', 'bikestunts.framework.apps.ride',
                         *args], capture_output=True, text=True,
                        env=dict(os.environ, DISPLAY=''))
  assert proc.returncode == 2 and message in proc.stderr, proc.stderr
  assert len(proc.stderr.strip().splitlines()) == 1


def _chain(ride, names, seed):
  """Each stunt in turn on flat ground: its speed set 3 s ahead, started
  as soon as its start conditions hold, ridden to its end; then 2 s on."""
  ride.reset(seed)
  for name in names:
    ride.set_speed(sum(ride.stunts[name].speeds) / 2)
    ride_for(ride, 3.0)
    for _ in range(1000):
      if ride.fallen or ride.start_stunt(name)[0]:
        break
      ride.step()
    while (ride.stunt or ride.queued) and not ride.fallen:
      ride.step()
  ride_for(ride, 2.0)
  return ride.performed == list(names) and not ride.fallen


@pytest.mark.slow
def test_the_learned_recovery_lets_the_endo_lift_chain_both_ways(bmx):
  # Measured, 20 seeds each: endo lift (with its learned recovery) -> bunny
  # hop -> endo lift 20 of 20; with the endo lift's own last phase (the road
  # bike's balance_steer) 0 of 20: it falls pedalling up to the hop's speed.
  names = ['endo_lift_recover', 'bunny_hop', 'endo_lift_recover']
  assert sum(_chain(bmx, names, seed) for seed in range(8)) >= 7
  assert sum(_chain(bmx, ['endo_lift', 'bunny_hop'], seed)
             for seed in range(3)) == 0
