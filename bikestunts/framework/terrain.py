"""Terrains (arenas) that any cycle can be attached to.

Each terrain kind is one builder function registered in `BUILDERS`; a
terrain config names its `kind` and that builder's keyword parameters.
Every arena has its ground geoms in collision group (contype 1,
conaffinity 3) so that tires and frame parts touch it, a light, a sky and a
floor texture. The cycle starts at x = 0 heading +x; `start_height` gives the
ground height there.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Callable, Dict, Mapping

from dm_control import mjcf

from bikestunts.framework import spec_utils

GROUND_CONTYPE, GROUND_CONAFFINITY = 1, 3


@dataclasses.dataclass
class Arena:
  """A built terrain.

  Attributes:
    model: The MJCF root (the scene root the cycle is attached to).
    start_height: Ground height under the start position, m.
    start_pitch: Ground slope at the start, radians, nose-up positive.
  """
  model: mjcf.RootElement
  start_height: float = 0.0
  start_pitch: float = 0.0


def _base(name: str) -> mjcf.RootElement:
  """A root with light, sky and floor material."""
  model = spec_utils.new_model(name)
  model.visual.headlight.ambient = [0.35, 0.35, 0.35]
  model.visual.headlight.diffuse = [0.5, 0.5, 0.5]
  model.visual.quality.shadowsize = 4096
  model.asset.add('texture', name='sky', type='skybox', builtin='gradient',
                  rgb1=[0.55, 0.7, 0.9], rgb2=[0.1, 0.15, 0.25],
                  width=256, height=256)
  model.asset.add('texture', name='grid', type='2d', builtin='checker',
                  rgb1=[0.32, 0.36, 0.3], rgb2=[0.4, 0.44, 0.37],
                  width=512, height=512, mark='edge', markrgb=[0.5, 0.5, 0.45])
  model.asset.add('material', name='ground', texture='grid',
                  texrepeat=[1, 1], texuniform=True, reflectance=0.05)
  model.worldbody.add('light', name='sun', pos=[0, 0, 20], dir=[0.3, 0.2, -1],
                      directional=True, castshadow=True,
                      diffuse=[0.7, 0.7, 0.7])
  return model


def _ground_geom(model, **kwargs):
  kwargs.setdefault('material', 'ground')
  return model.worldbody.add('geom', contype=GROUND_CONTYPE,
                             conaffinity=GROUND_CONAFFINITY, condim=3,
                             **kwargs)


def flat(name: str = 'flat', size: float = 200.0) -> Arena:
  """Level ground: an infinite plane (drawn `size` m across)."""
  model = _base(name)
  _ground_geom(model, name='ground', type='plane', size=[size, size, 0.1])
  return Arena(model)


BUILDERS: Dict[str, Callable[..., Arena]] = {
    'flat': flat,
}


def build(cfg: Mapping[str, Any]) -> Arena:
  """Builds the terrain described by a config with a `kind` key.

  Raises:
    ValueError: for an unknown kind or unknown parameters, listing valid ones.
  """
  cfg = dict(spec_utils.to_plain(cfg))
  kind = cfg.pop('kind', None)
  if kind not in BUILDERS:
    raise ValueError(f'unknown terrain kind {kind!r}; valid kinds: '
                     f'{sorted(BUILDERS)}')
  builder = BUILDERS[kind]
  import inspect
  params = inspect.signature(builder).parameters
  unknown = sorted(set(cfg) - set(params))
  if unknown:
    raise ValueError(f'terrain {kind!r}: unknown parameter(s) {unknown}; '
                     f'valid: {sorted(params)}')
  return builder(**cfg)
