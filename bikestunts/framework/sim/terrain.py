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
import math
from typing import Any, Callable, Dict, Mapping

import numpy as np
from dm_control import mjcf

from bikestunts.framework import config as config_lib

GROUND_CONTYPE, GROUND_CONAFFINITY = 1, 3
# Spacing of a plane's rendering grid, m (MuJoCo draws size / spacing quads a
# side: 0.1 m on a 400 m plane was 4 million quads and 0.4 s a frame).
PLANE_GRID = 2.0


@dataclasses.dataclass
class Arena:
  """A built terrain.

  Attributes:
    model: The MJCF root (the scene root the cycle is attached to).
    start_height: Ground height under the start position, m.
    start_pitch: Ground slope at the start, radians, nose-up positive.
    features: What the stunt outcomes measure against (tasks/outcomes.py):
      'curb': {x, height}; 'obstacle': {x, geom}; 'steps': {edges (x of
      each drop), height}; a course's 'path' (x-y waypoints) and 'goal'
      {xy, radius}. Empty for plain ground.
  """
  model: mjcf.RootElement
  start_height: float = 0.0
  start_pitch: float = 0.0
  features: Dict[str, Any] = dataclasses.field(default_factory=dict)


def _base(name: str) -> mjcf.RootElement:
  """A root with light, sky and floor material."""
  model = config_lib.new_model(name)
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


def _material(model, name: str, rgb1, rgb2, builtin: str = 'checker',
              repeat=(1, 1), **kwargs):
  """Adds a procedural 2-D texture and a material of the same name."""
  model.asset.add('texture', name=name, type='2d', builtin=builtin,
                  rgb1=list(rgb1), rgb2=list(rgb2), width=256, height=256,
                  **kwargs)
  return model.asset.add('material', name=name, texture=name,
                         texrepeat=list(repeat), texuniform=True,
                         reflectance=0.05)


def flat(name: str = 'flat', size: float = 200.0) -> Arena:
  """Level ground: an infinite plane (drawn `size` m across)."""
  model = _base(name)
  _ground_geom(model, name='ground', type='plane', size=[size, size, PLANE_GRID])
  return Arena(model)


def slope(name: str = 'slope', angle: float = 2.5,
          size: float = 200.0) -> Arena:
  """A uniform incline through the start point.

  Args:
    name: Model name.
    angle: Inclination in degrees; > 0 is DOWNHILL along +x (the ground
      falls by tan(angle) per metre ridden), < 0 uphill. The paper's endo
      uses 2.5 degrees downhill.
    size: Drawn half-size of the plane, m.

  Returns:
    An `Arena` whose `start_pitch` (-angle, in radians: nose down when
    downhill) aligns the cycle with the ground, so that both wheels touch it.
  """
  model = _base(name)
  a = math.radians(angle)
  # Rotating the plane by +a about y tilts its normal forward: downhill in +x.
  _ground_geom(model, name='ground', type='plane', size=[size, size, PLANE_GRID],
               quat=[math.cos(a / 2), 0.0, math.sin(a / 2), 0.0])
  return Arena(model, start_height=0.0, start_pitch=-a)


def bumpy_heights(seed: int = 0, resolution: float = 0.2,
                  max_height: float = 0.05, length: float = 60.0,
                  width: float = 20.0, behind: float = 10.0,
                  flat_start: float = 2.0, ramp: float = 1.0) -> np.ndarray:
  """Elevation grid of `bumpy`, m; rows run along +y, columns along +x.

  Grid points are i.i.d. U(0, max_height) drawn from `seed`, multiplied by
  a ramp that is 0 for x < flat_start and rises linearly to 1 over `ramp`
  m, so the cycle starts on level ground (at height 0) at x = 0.
  """
  ncol = int(round((length + behind) / resolution)) + 1
  nrow = int(round(width / resolution)) + 1
  rng = np.random.default_rng(seed)
  heights = rng.uniform(0.0, max_height, size=(nrow, ncol))
  x = np.linspace(-behind, length, ncol)
  taper = np.clip((x - flat_start) / max(ramp, 1e-9), 0.0, 1.0)
  return heights * taper[None, :]


def bumpy(name: str = 'bumpy', seed: int = 0, resolution: float = 0.2,
          max_height: float = 0.05, length: float = 60.0, width: float = 20.0,
          behind: float = 10.0, flat_start: float = 2.0,
          ramp: float = 1.0) -> Arena:
  """Random bumps: a height field with U(0, max_height) elevations.

  Args:
    name: Model name.
    seed: Random seed of the elevations (same seed, same terrain).
    resolution: Grid spacing, m.
    max_height: Upper bound of the uniform elevation, m.
    length: Extent of the field ahead of the start (+x), m.
    width: Extent across (y), centred on the start line, m.
    behind: Extent behind the start (-x), m.
    flat_start: Bumps begin this far ahead of the start, m.
    ramp: Distance over which bumps grow to full height, m.

  Returns:
    An `Arena` starting at height 0. Outside the field the ground is a plane
    1 cm below it.
  """
  model = _base(name)
  heights = bumpy_heights(seed, resolution, max_height, length, width,
                          behind, flat_start, ramp)
  lo, hi = float(heights.min()), float(heights.max())
  span = max(hi - lo, 1e-6)
  nrow, ncol = heights.shape
  # MuJoCo rescales elevations to [0, 1] times size[2] and reads the first
  # row as y = +size[1]; undo both so that world heights equal `heights`.
  model.asset.add('hfield', name='bumps', nrow=nrow, ncol=ncol,
                  size=[(length + behind) / 2, width / 2, span, 0.1],
                  elevation=np.flipud((heights - lo) / span).ravel().tolist())
  _material(model, 'dirt', [0.45, 0.38, 0.28], [0.5, 0.43, 0.32],
            repeat=(2, 2), mark='random', markrgb=[0.35, 0.3, 0.22],
            random=0.05)
  _ground_geom(model, name='ground', type='plane', pos=[0, 0, -0.01],
               size=[200.0, 200.0, PLANE_GRID])
  _ground_geom(model, name='bumps', type='hfield', hfield='bumps',
               material='dirt', pos=[(length - behind) / 2, 0.0, lo])
  return Arena(model, start_height=float(lo))


def stairs_run_up(seed: int = 0, run_up: float = 5.0,
                  run_up_jitter: float = 0.0) -> float:
  """x of the first drop of `stairs`, m: `run_up` plus an offset drawn from
  U(-run_up_jitter, run_up_jitter) with `seed` (same seed, same stairs)."""
  offset = np.random.default_rng(seed).uniform(-1.0, 1.0) * run_up_jitter
  return float(run_up + offset)


def stairs(name: str = 'stairs', count: int = 5, height: float = 0.15,
           depth: float = 0.8, run_up: float = 5.0,
           width: float = 6.0, seed: int = 0,
           run_up_jitter: float = 0.0) -> Arena:
  """A staircase going DOWN along +x (figure 4 of the paper).

  The cycle starts on a flat run-up at height 0; at x = `stairs_run_up(seed,
  run_up, run_up_jitter)` (run_up ± run_up_jitter, drawn with `seed`; so a
  held-out seed puts the stairs elsewhere) the first of `count` drops of
  `height` m; the treads between drops are `depth` m long; after the last
  drop a level plane continues at -count * height.
  """
  run_up = stairs_run_up(seed, run_up, run_up_jitter)
  model = _base(name)
  _material(model, 'stone', [0.55, 0.55, 0.52], [0.6, 0.6, 0.57],
            repeat=(2, 2), mark='edge', markrgb=[0.4, 0.4, 0.38])
  bottom = -count * height
  _ground_geom(model, name='ground', type='plane', pos=[0, 0, bottom],
               size=[200.0, 200.0, PLANE_GRID])
  back = 20.0
  _ground_geom(model, name='run_up', type='box',
               pos=[(run_up - back) / 2, 0, bottom / 2],
               size=[(run_up + back) / 2, width / 2, -bottom / 2])
  for i in range(1, count):
    top = -i * height
    x0 = run_up + (i - 1) * depth
    _ground_geom(model, name=f'step{i}', type='box', material='stone',
                 pos=[x0 + depth / 2, 0, (top + bottom) / 2],
                 size=[depth / 2, width / 2, (top - bottom) / 2])
  edges = [run_up + i * depth for i in range(count)]
  return Arena(model, features={'steps': {'edges': edges, 'height': height}})


def curb(name: str = 'curb', distance: float = 5.0, height: float = 0.12,
         length: float = 30.0, width: float = 20.0) -> Arena:
  """Flat run-up, then a step UP of `height` m at x = distance."""
  model = _base(name)
  _material(model, 'concrete', [0.62, 0.62, 0.6], [0.66, 0.66, 0.64],
            repeat=(1, 1), mark='edge', markrgb=[0.5, 0.5, 0.48])
  _ground_geom(model, name='ground', type='plane', size=[200.0, 200.0, PLANE_GRID])
  _ground_geom(model, name='curb', type='box', material='concrete',
               pos=[distance + length / 2, 0, height / 2],
               size=[length / 2, width / 2, height / 2])
  return Arena(model, features={'curb': {'x': distance, 'height': height}})


def obstacle(name: str = 'obstacle', distance: float = 6.0,
             height: float = 0.3, shape: str = 'cylinder',
             length: float = 1.8, depth: float = 0.3) -> Arena:
  """Flat ground with a fixed obstacle across the path (the bunny hop).

  Args:
    name: Model name.
    distance: x of the obstacle's centre line, m.
    height: Obstacle height, m (a lying clown is about 0.3 m).
    shape: 'cylinder' (lying, axis along y, diameter = height) or 'box'.
    length: Extent across the path (y), m.
    depth: Extent along the path for a box, m.
  """
  if shape not in ('box', 'cylinder'):
    raise ValueError(f"obstacle shape {shape!r}; valid: ['box', 'cylinder']")
  model = _base(name)
  _ground_geom(model, name='ground', type='plane', size=[200.0, 200.0, PLANE_GRID])
  return Arena(model, features={
      'obstacle': _obstacle(model, distance, height, shape, length, depth)})


def _obstacle(model, x: float, height: float, shape: str = 'cylinder',
              length: float = 1.8, depth: float = 0.3) -> Dict[str, Any]:
  """A clown-coloured obstacle across the path, on ground at height 0: a
  lying cylinder (axis along y, diameter `height`) or a box; its feature."""
  model.asset.add('texture', name='clown', type='2d', builtin='checker',
                  rgb1=[0.85, 0.15, 0.1], rgb2=[0.95, 0.85, 0.2],
                  width=64, height=64)
  model.asset.add('material', name='clown', texture='clown',
                  texrepeat=[4, 1], reflectance=0.1)
  if shape == 'cylinder':
    _ground_geom(model, name='obstacle', type='cylinder', material='clown',
                 pos=[x, 0, height / 2],
                 quat=[math.sqrt(0.5), math.sqrt(0.5), 0, 0],
                 size=[height / 2, length / 2])
  else:
    _ground_geom(model, name='obstacle', type='box', material='clown',
                 pos=[x, 0, height / 2],
                 size=[depth / 2, length / 2, height / 2])
  return {'x': x, 'height': height, 'geom': 'obstacle'}


def course(name: str = 'course', curb_x: float = 8.0,
           curb_height: float = 0.12, stairs_x: float = 24.0,
           step_count: int = 5, step_height: float = 0.15,
           step_depth: float = 0.8, width: float = 6.0,
           path=((0.0, 0.0), (40.0, 0.0)), goal=(40.0, 0.0),
           goal_radius: float = 1.5, obstacle_x=None,
           obstacle_height: float = 0.3) -> Arena:
  """A stunt course (the paper's video): a flat run-up at height 0, a curb
  UP of `curb_height` at x = `curb_x` onto a walk, a flight of `step_count`
  drops of `step_height` DOWN from x = `stairs_x` (treads `step_depth`
  long), then an open field, with the route (`path`, x-y waypoints) and
  the goal (a disc of `goal_radius` at `goal`) drawn on it (not collided
  with). `step_count` 0: no stairs, the walk goes on; `obstacle_x`: a lying
  cylinder `obstacle_height` thick across the run-up (the bunny hop's).
  Features: the curb, the steps, the obstacle, the path and the goal."""
  if not 0 < curb_x < stairs_x:
    raise ValueError(f'course: need 0 < curb_x ({curb_x}) < stairs_x '
                     f'({stairs_x})')
  if obstacle_x is not None and not 0 < obstacle_x < curb_x - 1.0:
    raise ValueError(f'course: the obstacle (obstacle_x={obstacle_x}) must '
                     f'lie on the run-up, before curb_x - 1 m')
  model = _base(name)
  _material(model, 'concrete', [0.62, 0.62, 0.6], [0.66, 0.66, 0.64],
            repeat=(1, 1), mark='edge', markrgb=[0.5, 0.5, 0.48])
  _material(model, 'stone', [0.55, 0.55, 0.52], [0.6, 0.6, 0.57],
            repeat=(2, 2), mark='edge', markrgb=[0.4, 0.4, 0.38])
  bottom = min(0.0, curb_height - step_count * step_height)
  _ground_geom(model, name='ground', type='plane', pos=[0, 0, bottom],
               size=[200.0, 200.0, PLANE_GRID])
  back, far = 20.0, 200.0
  stairs_end = stairs_x + (step_count - 1) * step_depth if step_count else far

  def block(geom_name, x0, x1, top, material='ground'):
    if top > bottom:
      _ground_geom(model, name=geom_name, type='box', material=material,
                   pos=[(x0 + x1) / 2, 0, (top + bottom) / 2],
                   size=[(x1 - x0) / 2, width / 2, (top - bottom) / 2])

  block('run_up', -back, curb_x, 0.0)
  block('walk', curb_x, stairs_x if step_count else far, curb_height,
        'concrete')
  for i in range(1, step_count):
    x0 = stairs_x + (i - 1) * step_depth
    block(f'step{i}', x0, x0 + step_depth, curb_height - i * step_height,
          'stone')
  features = {'curb': {'x': curb_x, 'height': curb_height}}
  if step_count:
    features['steps'] = {'edges': [stairs_x + i * step_depth
                                   for i in range(step_count)],
                         'height': step_height}
  if obstacle_x is not None:
    features['obstacle'] = _obstacle(model, obstacle_x, obstacle_height)
  path = [tuple(map(float, p)) for p in path]
  levels = ((curb_x, 0.0), (stairs_x if step_count else far, curb_height),
            (stairs_end, None), (math.inf, bottom))  # (up to x, height)
  pieces = []
  for a, b in zip(path[:-1], path[1:]):   # split where the ground changes
    cuts = sorted({0.0, 1.0} | {(x - a[0]) / (b[0] - a[0]) for x, _ in
                                levels[:3] if b[0] != a[0]
                                and 0 < (x - a[0]) / (b[0] - a[0]) < 1})
    for u0, u1 in zip(cuts[:-1], cuts[1:]):
      p0 = (a[0] + u0 * (b[0] - a[0]), a[1] + u0 * (b[1] - a[1]))
      p1 = (a[0] + u1 * (b[0] - a[0]), a[1] + u1 * (b[1] - a[1]))
      z = next(h for x, h in levels if (p0[0] + p1[0]) / 2 < x)
      if z is not None:
        pieces.append((p0, p1, z))
  for k, (a, b, z) in enumerate(pieces):   # the route, drawn, not collided
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    if length < 1e-9:
      continue
    model.worldbody.add(
        'geom', name=f'path{k}', type='box', contype=0, conaffinity=0,
        rgba=[0.95, 0.85, 0.2, 0.8],
        pos=[(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, z + 0.002],
        euler=[0, 0, math.atan2(b[1] - a[1], b[0] - a[0])],
        size=[length / 2, 0.04, 0.002])
  goal_z = next(h for x, h in levels if goal[0] < x)
  model.worldbody.add('geom', name='goal', type='cylinder', contype=0,
                      conaffinity=0, rgba=[0.9, 0.2, 0.15, 0.6],
                      pos=[goal[0], goal[1], (goal_z or bottom) + 0.01],
                      size=[goal_radius, 0.01])
  features['path'] = path
  features['goal'] = {'xy': tuple(map(float, goal)), 'radius': goal_radius}
  return Arena(model, features=features)


BUILDERS: Dict[str, Callable[..., Arena]] = {
    'flat': flat,
    'slope': slope,
    'bumpy': bumpy,
    'stairs': stairs,
    'curb': curb,
    'obstacle': obstacle,
    'course': course,
}


def build(cfg: Mapping[str, Any]) -> Arena:
  """Builds the terrain described by a config with a `kind` key.

  Raises:
    ValueError: for an unknown kind or unknown parameters, listing valid ones.
  """
  cfg = dict(config_lib.to_plain(cfg))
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
