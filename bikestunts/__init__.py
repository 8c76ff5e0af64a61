"""bikestunts: learning bicycle stunts (Tan, Gu, Liu & Turk 2014) on MuJoCo."""

import ctypes.util
import os

# Headless rendering through EGL where the library is present; dm_control
# picks its OpenGL back-end at import time, so this must come first.
if 'MUJOCO_GL' not in os.environ and ctypes.util.find_library('EGL'):
  os.environ['MUJOCO_GL'] = 'egl'

__version__ = '0.1.0'


def _register_environments():
  """Every task as a Gymnasium environment, bikestunts/<Task>-v0
  (framework/gym_env.py)."""
  from bikestunts.framework import gym_env  # pylint: disable=import-outside-toplevel
  gym_env.register_all()


_register_environments()
