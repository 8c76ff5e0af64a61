"""Headless rendering: stills and videos from the follow camera.

Uses dm_control's renderer; set MUJOCO_GL=egl (the package does so where
libEGL is installed) to render without a display.
"""

from __future__ import annotations

from typing import Optional

import numpy as np
from dm_control import mjcf

from bikestunts.framework.sim import scene as scene_lib


def frame(physics: mjcf.Physics, width: int = 640, height: int = 480,
          camera: str = scene_lib.FOLLOW_CAMERA) -> np.ndarray:
  """One RGB image (height x width x 3, uint8) from `camera`."""
  return physics.render(height=height, width=width, camera_id=camera)


class VideoRecorder:
  """Collects frames at a fixed rate of simulated time and writes an MP4.

  Call `maybe_capture(physics)` after every control step; it renders only
  when `1 / fps` of simulated time has passed since the last frame.
  """

  def __init__(self, path: str, fps: int = 30, width: int = 640,
               height: int = 480, camera: str = scene_lib.FOLLOW_CAMERA):
    import imageio  # deferred: only video needs it
    self.path = path
    self.fps = fps
    self.width, self.height, self.camera = width, height, camera
    self._writer = imageio.get_writer(path, fps=fps, macro_block_size=8)
    self._next_time: Optional[float] = None
    self.frames = 0

  def maybe_capture(self, physics: mjcf.Physics) -> None:
    """Renders a frame if one is due at the current simulated time."""
    t = physics.data.time
    if self._next_time is not None and t + 1e-9 < self._next_time:
      return
    self._writer.append_data(frame(physics, self.width, self.height,
                                   self.camera))
    self.frames += 1
    self._next_time = (t if self._next_time is None else
                       self._next_time) + 1.0 / self.fps

  def close(self) -> None:
    """Finishes the file."""
    self._writer.close()
