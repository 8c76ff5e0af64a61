"""Resuming a run restores every counter, and refuses another config."""

import json
import os
import pickle

import numpy as np
import pytest
from hydra import compose, initialize_config_module

from bikestunts.framework import config as config_lib
from bikestunts.framework.apps import train
from bikestunts.framework.search import checkpoint

TINY = ['algo.pop_size=6', 'task.horizon=40', 'evaluator=serial',
        'validation.episodes=2', 'algo.patience=null']


def _cfg(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    return compose('train', overrides=TINY + list(overrides))


def _state(out):
  state = checkpoint.load(os.path.join(out, 'checkpoint.pkl'))
  state['extra'].pop('wall_time')
  return state


@pytest.mark.parametrize('algo', ['neat', 'cma'])
def test_resumed_run_restores_every_counter(tmp_path, algo):
  """2 generations, then resumed to 3 (algo.generations may change), ends
  with the same checkpoint as 3 generations in one go: the search's
  generation, best value and candidate, patience counter, history and
  library state (population or CMA state, random generators), and the
  evaluator's failure and evaluation counters."""
  whole, split = str(tmp_path / 'whole'), str(tmp_path / 'split')
  a = train.train(_cfg(f'algo={algo}', 'algo.generations=3'), whole)
  train.train(_cfg(f'algo={algo}', 'algo.generations=2'), split)
  assert _state(split)['search']['generation'] == 2
  b = train.train(_cfg(f'algo={algo}', 'algo.generations=3', 'resume=true'),
                  split)
  one, two = _state(whole), _state(split)
  assert one['evaluator'] == two['evaluator']
  assert one['evaluator']['evaluations'] == 3 * (6 + 2)  # + validation
  for key in one['search']:
    if key in ('algo', 'best_candidate', 'asked'):
      continue  # pickled objects: compared by what they hold below
    assert one['search'][key] == two['search'][key], key
  assert one['search']['generation'] == 3
  assert len(one['search']['history']) == 3
  if algo == 'cma':
    es1 = pickle.loads(one['search']['algo']['es'])
    es2 = pickle.loads(two['search']['algo']['es'])
    assert (es1.mean == es2.mean).all() and es1.sigma == es2.sigma
    assert es1.countiter == es2.countiter == 3
  else:
    assert one['search']['algo']['random'] == two['search']['algo']['random']
  _assert_same_result(a, b, whole, split)


def _assert_same_result(a, b, whole, split):
  """The two runs' result.json (but the wall time) and best.policy agree."""
  for r in (a, b):
    r.pop('wall_time_s'), r.pop('policy')
  assert a == b
  with open(os.path.join(whole, 'best.policy'), 'rb') as f1, open(
      os.path.join(split, 'best.policy'), 'rb') as f2:
    assert f1.read() == f2.read()


PPO = ['algo=ppo', 'algo.n_steps=64', 'algo.batch_size=32', 'algo.n_epochs=2',
       'policy.hidden=[8,8]', 'task.horizon=80', 'evaluator=serial',
       'validation.episodes=1']


def test_a_resumed_ppo_run_ends_as_an_uninterrupted_one(tmp_path):
  """PPO (framework/search/ppo.py): the weights, Adam's state, the step
  counters and the run's simulated steps."""
  def cfg(*overrides):
    with initialize_config_module(config_module='bikestunts.conf',
                                  version_base=None):
      return compose('train', overrides=PPO + list(overrides))

  whole, split = str(tmp_path / 'whole'), str(tmp_path / 'split')
  a = train.train(cfg('algo.generations=3'), whole)
  train.train(cfg('algo.generations=2'), split)
  b = train.train(cfg('algo.generations=3', 'resume=true'), split)
  one, two = _state(whole), _state(split)
  params = [s['search']['algo'].pop('parameters') for s in (one, two)]
  for part in ('policy', 'policy.optimizer'):
    flat = [json.dumps({k: np.asarray(v).tolist() for k, v in p[part].items()
                        if hasattr(v, 'shape')}, sort_keys=True)
            for p in params]
    assert flat[0] == flat[1], part
  assert one['search']['algo'] == two['search']['algo']  # step counters
  assert one['search']['algo']['num_timesteps'] == 3 * 64 * 2
  assert one['extra'] == two['extra']     # simulated steps, eval and PPO's
  _assert_same_result(a, b, whole, split)


def test_resume_refuses_another_config(tmp_path):
  out = str(tmp_path / 'run')
  train.train(_cfg('algo.generations=1'), out)
  before = open(os.path.join(out, 'checkpoint.pkl'), 'rb').read()
  for change, shown in (('task.horizon=41', 'task.horizon: 40 -> 41'),
                        ('seed=3', 'seed: 0 -> 3'),
                        ('policy.weight_mutate_power=0.9',
                         'policy.weight_mutate_power')):
    with pytest.raises(config_lib.ConfigError) as e:
      train.train(_cfg('algo.generations=2', 'resume=true', change), out)
    assert shown in str(e.value) and 'another config' in str(e.value)
  assert open(os.path.join(out, 'checkpoint.pkl'), 'rb').read() == before
  # The evaluator and the generation limit may change.
  result = train.train(_cfg('algo.generations=2', 'resume=true',
                            'evaluator=process', 'evaluator.workers=2'), out)
  assert result['generations'] == 2
  assert json.load(open(os.path.join(out, 'result.json')))['generations'] == 2
