"""`bikestunts-export`: writes a composed scene as one standalone MJCF file.

Usage::

  bikestunts-export bike=road terrain=bumpy rider=none out=scene.xml

The file loads with `mujoco.MjModel.from_xml_path` from any directory:
textures are procedural and height fields carry their elevations inline, so
there are no asset files. Relative `out` paths resolve against the current
directory (Hydra does not change it and writes no output directories).
"""

from __future__ import annotations

import os
import sys
from typing import Optional, Sequence

from omegaconf import OmegaConf

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import cli
from bikestunts.framework.sim import scene as scene_lib

APP = 'bikestunts-export'


def export(scene: scene_lib.Scene, path: str) -> str:
  """Writes `scene` to `path` as a standalone MJCF file.

  A scene with a rider gets a first keyframe, 'riding', with the rider on
  the cycle in its default riding pose (`scene.riding_keyframe`), so that
  `mj_resetDataKeyframe(model, data, 0)` opens it ready to ride. Without a
  rider the file has no keyframe. `scene` itself is left as built.

  Returns:
    The absolute path written.

  Raises:
    ValueError: if the model references asset files (it could not stand
      alone).
  """
  values = scene_lib.riding_keyframe(scene)
  key = None if values is None else scene.model.keyframe.insert(
      'key', 0, name=scene_lib.RIDING_KEY, **values)
  try:
    xml, assets = scene_lib.to_xml(scene)
  finally:
    if key is not None:
      key.remove()
  if assets:
    raise ValueError(f'the scene references asset files {sorted(assets)}; '
                     'export needs builtin textures and inline data')
  path = os.path.abspath(os.path.expanduser(path))
  os.makedirs(os.path.dirname(path), exist_ok=True)
  with open(path, 'w') as f:
    f.write(xml)
  return path


def main(argv: Optional[Sequence[str]] = None) -> int:
  """Composes bike + terrain + rider (conf/export.yaml) and writes `out`."""
  argv = sys.argv[1:] if argv is None else list(argv)
  with cli.errors(APP):
    cfg = cli.compose('export', cli.lines(
        cli.parse(argv, help_text=cli.usage(__doc__))))
    if OmegaConf.is_missing(cfg, 'out') or not isinstance(cfg.out, str):
      raise config_lib.ConfigError('missing output path; pass out=<file.xml>')
    scene = cli.check(scene_lib.build, cfg.bike, cfg.terrain, cfg.rider,
                      cfg.sim)
    path = export(scene, cfg.out)
  print(f'wrote {path}')
  return 0


if __name__ == '__main__':
  sys.exit(main())
