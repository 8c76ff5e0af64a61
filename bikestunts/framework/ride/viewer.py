"""The ride in MuJoCo's viewer (`mujoco.viewer.launch_passive`), driven by
keys (and a joystick or gamepad where one is present).

The viewer draws the scene and reports keys; this loop steps the `Ride`
in real time (or as fast as the machine allows), shows the commands and
the ride's state on screen, and applies the keys to the ride.
"""

from __future__ import annotations

import glob
import os
import queue
import struct
import threading
import time
from typing import Callable, Dict, List, Optional

import mujoco

from bikestunts.framework.ride import controller as controller_lib
from bikestunts.framework.sim import scene as scene_lib

STEER_STEP = 0.05   # rad per key press
SPEED_STEP = 0.5    # m/s per key press
SYNC_PERIOD = 1 / 60  # s of wall time between frames
TEXT_PERIOD = 0.25    # s between text updates (set_texts waits for a frame)
STEP_BUDGET = 0.1     # s of wall time stepping between two frames at most

# GLFW key codes. The viewer binds most letters to display toggles; the
# stunt keys are among those that toggle a flag of `viewer.opt`, which the
# loop restores after each of our keys, or bind nothing (L, N).
KEY_LEFT, KEY_RIGHT, KEY_DOWN, KEY_UP = 263, 262, 264, 265
KEY_BACKSPACE, KEY_SPACE = 259, 32
# Each key's stunt: the first of its zoo entries this cycle has (the curb
# lift is `curb` on the road bike, `curb_bmx` on the BMX; the endo lift
# with its learned recovery where there is one).
STUNT_KEYS = {ord('C'): ('curb', 'curb_bmx'), ord('H'): ('bunny_hop',),
              ord('E'): ('endo_lift_recover', 'endo_lift'),
              ord('L'): ('wheelie',),
              ord('N'): ('pivot',)}
KEY_GUST = ord('B')

# Joystick buttons: the keys they press.
JOYSTICK_BUTTONS = {0: ord('C'), 1: ord('H'), 2: ord('E'), 3: ord('L'),
                    4: KEY_GUST}

HELP = ('left/right  handlebar\nup/down  speed\nC  curb lift\nH  bunny hop\n'
        'E  endo lift\nL  wheelie\nN  pivot\nB  gust\nspace  pause\n'
        'backspace  reset')


class Session:
  """Keys into ride commands; the viewer's callback only queues them.

  Args:
    ride: The ride to drive.
    log: Called with every event (a key and what it did), for tests and
      the final report.
  """

  def __init__(self, ride: controller_lib.Ride,
               log: Optional[Callable[[Dict], None]] = None):
    self.ride = ride
    self.keys: queue.SimpleQueue = queue.SimpleQueue()
    self.paused = False
    self.events: List[Dict] = []
    self._log = log

  def on_key(self, key: int) -> None:
    """The viewer's key callback (its own thread): queue the key (a
    SimpleQueue: the viewer thread never waits on this one)."""
    self.keys.put(int(key))

  def handle_keys(self) -> bool:
    """Applies the queued keys; True if one of them was ours."""
    keys = []
    while True:
      try:
        keys.append(self.keys.get_nowait())
      except queue.Empty:
        break
    ours = False
    for key in keys:
      what = self.apply(key)
      if what is not None:
        ours = True
        event = dict(time=round(self.ride.time, 3), key=key, action=what,
                     message=self.ride.message)
        self.events.append(event)
        if self._log:
          self._log(event)
    return ours

  def apply(self, key: int) -> Optional[str]:
    """Applies one key to the ride; the action's name, or None."""
    ride = self.ride
    if key in (KEY_LEFT, KEY_RIGHT):
      ride.steer(STEER_STEP if key == KEY_LEFT else -STEER_STEP)
      return 'steer'
    if key in (KEY_UP, KEY_DOWN):
      ride.change_speed(SPEED_STEP if key == KEY_UP else -SPEED_STEP)
      return 'speed'
    if key in STUNT_KEYS:
      names = STUNT_KEYS[key]
      name = next((n for n in names if n in ride.stunts), names[0])
      ride.start_stunt(name)
      return name
    if key == KEY_GUST:
      ride.gust()
      return 'gust'
    if key == KEY_SPACE:
      self.paused = not self.paused
      return 'pause'
    if key == KEY_BACKSPACE:
      ride.reset()
      return 'reset'
    return None

  def joystick(self, pad: Optional['Joystick']) -> None:
    """Applies a joystick's events: axis 0 the handlebar, axis 1 the speed,
    buttons 0-4 the stunts and the gust (JOYSTICK_BUTTONS)."""
    if pad is None:
      return
    for kind, number, value in pad.events():
      if kind == 'axis' and number == 0:
        self.ride.set_handlebar(-value * controller_lib.HANDLEBAR_LIMIT)
      elif kind == 'axis' and number == 1:
        low, high = controller_lib.SPEED_LIMITS
        self.ride.set_speed(low + (1 - value) / 2 * (high - low))
      elif kind == 'button' and value and number in JOYSTICK_BUTTONS:
        self.apply(JOYSTICK_BUTTONS[number])

  def texts(self):
    """The on-screen texts: the keys (top left), the state (bottom left)."""
    s = self.ride.status()
    state = (f"time {s['time']:.1f} s\nspeed {s['speed']:.1f} m/s "
             f"(desired {s['desired_speed']:.1f})\nhandlebar command "
             f"{s['handlebar']:+.2f} rad\nstunt {s['stunt'] or '-'}\n"
             f"{'PAUSED ' if self.paused else ''}{s['message']}")
    font = mujoco.mjtFontScale.mjFONTSCALE_150
    grid = mujoco.mjtGridPos
    return [(font, grid.mjGRID_TOPLEFT, 'keys', HELP),
            (font, grid.mjGRID_BOTTOMLEFT, 'ride', state)]


class Joystick:
  """A Linux joystick device (/dev/input/js*), read without blocking.

  The viewer's GLFW belongs to its own thread, so the joystick is read
  from the device: 8-byte events (time, value, type, number).
  """
  EVENT = struct.Struct('<IhBB')

  def __init__(self, path: str):
    self.fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)

  @classmethod
  def find(cls) -> Optional['Joystick']:
    """The first joystick present, or None."""
    for path in sorted(glob.glob('/dev/input/js*')):
      try:
        return cls(path)
      except OSError:
        continue
    return None

  def events(self):
    """(kind 'axis' or 'button', number, value: axes in [-1, 1])."""
    while True:
      try:
        raw = os.read(self.fd, self.EVENT.size)
      except BlockingIOError:
        return
      if len(raw) < self.EVENT.size:
        return
      _, value, kind, number = self.EVENT.unpack(raw)
      kind &= 0x7F   # without the 'initial state' flag
      if kind == 0x02:
        yield 'axis', number, value / 32767.0
      elif kind == 0x01:
        yield 'button', number, value


class _Overlay:
  """Sets the viewer's texts from a thread of its own: `set_texts` waits
  for the viewer's next frame, which must not hold up the ride."""

  def __init__(self, viewer):
    self.viewer = viewer
    self.latest: queue.Queue = queue.Queue(maxsize=1)
    self.thread = threading.Thread(target=self._run, daemon=True)
    self.thread.start()

  def show(self, texts) -> None:
    try:
      self.latest.get_nowait()   # drop a text not shown yet
    except queue.Empty:
      pass
    self.latest.put(texts)

  def stop(self) -> None:
    self.show(None)

  def _run(self) -> None:
    while True:
      texts = self.latest.get()
      if texts is None or not self.viewer.is_running():
        return
      self.viewer.set_texts(texts)


def run(ride: controller_lib.Ride, duration: Optional[float] = None,
        realtime: bool = True, log: Optional[Callable[[Dict], None]] = None,
        finish: Optional[Callable[[Session], None]] = None) -> Session:
  """Opens the viewer and rides until the window closes (or `duration` s
  of simulated time have passed); `finish(session)` runs before the
  viewer closes (its teardown under Xvfb can crash: write results first)."""
  import mujoco.viewer  # pylint: disable=import-outside-toplevel
  session = Session(ride, log)
  pad = Joystick.find()
  physics = ride.physics
  model, data = physics.model.ptr, physics.data.ptr
  with mujoco.viewer.launch_passive(model, data, key_callback=session.on_key,
                                    show_left_ui=False,
                                    show_right_ui=False) as viewer:
    viewer.cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
    viewer.cam.fixedcamid = physics.model.name2id(scene_lib.FOLLOW_CAMERA,
                                                  'camera')
    flags = viewer.opt.flags.copy()
    overlay = _Overlay(viewer)
    start, last_text, shown = time.monotonic(), -1.0, None
    while viewer.is_running():
      if session.handle_keys():
        viewer.opt.flags[:] = flags   # undo the viewer's own toggle
      else:
        flags = viewer.opt.flags.copy()
      session.joystick(pad)
      frame = time.monotonic()
      if session.paused:
        time.sleep(SYNC_PERIOD)
        start += time.monotonic() - frame   # the clock waits too
      else:
        # Step until the simulation has caught up with the wall clock
        # (realtime) or this frame's stepping budget is spent: a slow
        # frame (a loaded machine) then costs frames, not simulated time.
        while duration is None or ride.time < duration:
          ride.step()
          now = time.monotonic()
          if realtime and ride.time >= now - start:
            break
          if now - frame >= STEP_BUDGET:
            break
      if duration is not None and ride.time >= duration:
        break
      now = time.monotonic()
      if realtime and not session.paused and ride.time > now - start:
        time.sleep(min(ride.time - (now - start), SYNC_PERIOD))
      if now - last_text >= TEXT_PERIOD:
        texts = session.texts()
        if texts != shown:
          overlay.show(texts)
          shown = texts
        last_text = now
      viewer.sync()
    overlay.stop()
    if finish is not None:
      finish(session)
  return session
