"""Shared helpers for the stunt experiments (not part of the repository)."""
import json, math, time, functools, os
import numpy as np
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf
from bikestunts.tasks import rollout, rewards, states as states_lib
from bikestunts import policies

def compose_cfg(task, overrides=()):
  with initialize_config_module('bikestunts.conf', version_base=None):
    cfg = compose('train', overrides=[f'task={task}', 'algo=cma', 'policy=spline', *overrides])
  return OmegaConf.to_container(cfg, resolve=True)

def scene_part(cfg):
  return {k: cfg[k] for k in ('task', 'bike', 'terrain', 'rider', 'sim')}

@functools.lru_cache(maxsize=4)
def built(cfg_json):
  return rollout.build(json.loads(cfg_json))

BALANCE_PATH = '/work/main/bikestunts/zoo/balance_steer/best.policy'

class Balance:
  """The frozen balance_steer NEAT policy (road bike, seated), fed from physics.

  obs = [handlebar/0.2, handlebar_error/0.1, roll/0.1, roll_rate/0.5]
  (handlebar command 0: error = angle); returns normalized steer_rate.
  """
  def __init__(self, path=BALANCE_PATH):
    self.policy = policies.load(path)
  def reset(self):
    if hasattr(self.policy, 'reset'): self.policy.reset()
  def __call__(self, physics, t=0.0, desired=0.0):
    s = physics.steer_angle()
    obs = np.array([s / 0.2, (s - desired) / 0.1, physics.roll() / 0.1, physics.roll_rate() / 0.5])
    return float(self.policy.act(t, obs)[0])

def tire_geoms(physics):
  m = physics.model
  return {w: m.name2id('bike/' + w + '_tire', 'geom') for w in ('rear_wheel', 'front_wheel')}

def contacts_with(physics, geom_a, geom_b):
  d = physics.data.ptr
  for g1, g2 in d.contact.geom[:d.ncon].tolist():
    if (g1 == geom_a and g2 == geom_b) or (g1 == geom_b and g2 == geom_a):
      return True
  return False

def start_episode(task, physics, seed):
  task._random = np.random.RandomState(seed)
  task.initialize_episode(physics)

def step(task, physics, action):
  task.before_step(action, physics)
  task.control.advance()
  task.after_step(physics)
  return task.get_reward(physics)
