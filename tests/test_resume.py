"""Resuming a run restores every counter, and refuses another config."""

import json
import os
import pickle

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
  for r in (a, b):
    r.pop('wall_time_s'), r.pop('policy')
  assert a == b
  with open(os.path.join(whole, 'best.policy'), 'rb') as f1, open(
      os.path.join(split, 'best.policy'), 'rb') as f2:
    assert f1.read() == f2.read()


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
