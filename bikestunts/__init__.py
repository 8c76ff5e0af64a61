"""bikestunts: learning bicycle stunts (Tan, Gu, Liu & Turk 2014) on MuJoCo."""

import os

# Headless by default: dm_control picks its OpenGL back-end at import time.
os.environ.setdefault('MUJOCO_GL', 'egl')

__version__ = '0.1.0'
