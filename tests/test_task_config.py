"""What a task config may ask of a cycle, and the messages that say no.

Unit tier: these checks run at config time, before any simulation, so each
message must name the key (or the task and state) and what is valid.
"""

import dataclasses

import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework import config as config_lib
from bikestunts.framework.sim import bicycle
from bikestunts.tasks import actions as actions_lib
from bikestunts.tasks import base
from bikestunts.tasks import rollout


def _cfg(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=list(overrides))
  return OmegaConf.to_container(cfg, resolve=True)


def _bike(name):
  return bicycle.BicycleSpec.from_config(_cfg(f'bike={name}')['bike'])


def _needs(bike):
  """The actions check_bike lets this bike have."""
  ok = []
  for action in actions_lib.ACTIONS.values():
    try:
      actions_lib.check_bike([action], bike, 't')
      ok.append(action.name)
    except ValueError:
      pass
  return set(ok)


ALWAYS = {n for n, a in actions_lib.ACTIONS.items() if a.needs is None}


def test_what_each_cycle_can_do():
  assert _needs(_bike('road')) == ALWAYS | {'steer_rate', 'rear_accel',
                                            'front_brake'}
  assert _needs(_bike('bmx')) == ALWAYS | {'steer_rate', 'rear_accel',
                                           'front_brake'}
  assert _needs(_bike('high_wheeler')) - ALWAYS == {'steer_rate',
                                                    'front_accel',
                                                    'front_brake'}
  assert _needs(_bike('unicycle')) == ALWAYS | {'rear_accel'}


def test_no_drive_and_no_front_brake():
  """A cycle without a drive cannot accelerate either wheel; one whose front
  brake has no torque has no front brake (0 is not > 0)."""
  road = _bike('road')
  coaster = dataclasses.replace(
      road, drive=dataclasses.replace(road.drive, kind='none'),
      brake_torque={'front': 0.0, 'rear': 10.0})
  assert _needs(coaster) == ALWAYS | {'steer_rate'}
  no_entry = dataclasses.replace(road, brake_torque={'rear': 10.0})
  assert 'front_brake' not in _needs(no_entry)
  weak = dataclasses.replace(road, brake_torque={'front': 0.5, 'rear': 10.0})
  assert 'front_brake' in _needs(weak)


def test_the_message_names_the_need_and_what_the_bike_supports():
  with pytest.raises(ValueError) as e:
    actions_lib.check_bike([actions_lib.ACTIONS['front_brake']],
                           _bike('unicycle'), 'endo')
  message = str(e.value)
  assert message.startswith("task 'endo': action 'front_brake' needs a "
                            "cycle with front brake, which bike 'unicycle' "
                            'lacks; actions this bike supports: [')
  assert "'rear_accel'" in message and "'steer_rate'" not in message


@pytest.mark.parametrize('state,what', [('handlebar', 'handlebar'),
                                        ('front_wheel_speed', 'front wheel')])
def test_a_state_the_unicycle_lacks(state, what):
  cfg = _cfg('task=unicycle')
  cfg['task']['states'] = list(cfg['task']['states']) + [state]
  with pytest.raises(ValueError, match=(
      f"task 'unicycle': state '{state}' needs a {what}, which bike "
      "'unicycle' lacks")):
    rollout.build(cfg)


def test_a_task_without_a_rider():
  with pytest.raises(ValueError, match=r"task 'balance_steer' needs a rider "
                     r'\(rider=adult\)'):
    rollout.build(_cfg('rider=none'))


@pytest.mark.parametrize('key,value,message', [
    ('control_dt', 0, 'task.control_dt=0: must be'),
    ('episodes', 0, 'task.episodes=0: must be'),
    ('horizon', 0, 'task.horizon=0: must be'),
    ('states', 'pitch', r"task.states='pitch': must be a non-empty list of "
     r'names, e.g. task.states=\[a,b\]'),
    ('states', [], r'task.states=\[\]: must be a non-empty list'),
    ('actions', [], r'task.actions=\[\]: must be a non-empty list'),
    ('states', ['pitch', 'lean'],
     r"unknown state\(s\) \['lean'\] in task 'balance_steer'.states"),
    ('success', {'max_mean_abs': {'lean': 0.1}},
     r"unknown state\(s\) \['lean'\] in task 'balance_steer'.success"),
    ('colour', 'red', r"task 'balance_steer'.*colour"),
])
def test_bad_task_values_name_the_key(key, value, message):
  cfg = _cfg()['task']
  cfg[key] = value
  with pytest.raises((config_lib.ConfigError, ValueError), match=message):
    base.TaskSpec.from_config(cfg)


def test_the_sim_node_sets_the_physics_steps_per_control_step():
  task, physics = rollout.build(_cfg('sim.timestep=0.001'))
  assert physics.timestep() == 0.001
  task.initialize_episode(physics)
  assert task.control.substeps == rollout.substeps(physics, task) == 10
