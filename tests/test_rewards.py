"""Reward terms: a registry of functions, checked at config time, summed per
term over an episode and logged as `reward/<label>`."""

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework.apps import plot
from bikestunts.framework.search import algorithms
from bikestunts.framework.search import tensorboard as tb_lib
from bikestunts.tasks import rewards as rewards_lib
from bikestunts.tasks import rollout


def _cfg(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    return compose('train', overrides=list(overrides))


def test_a_new_term_is_one_function(monkeypatch):
  """A registered function becomes a term a task config can name, with its
  keyword parameters as the entry's keys and StateName ones measured; it
  returns the step function."""

  def pitch_squared(*, state: rewards_lib.StateName, weight: float = 1.0):
    return lambda values, dt: -weight * values[state] ** 2

  monkeypatch.setitem(rewards_lib.REGISTRY, 'pitch_squared', pitch_squared)
  terms = rewards_lib.parse([{'term': 'pitch_squared', 'state': 'pitch',
                              'weight': 2.0}], 'mine')
  assert terms[0].states == ('pitch',)
  assert rewards_lib.evaluate(terms, {'pitch': 0.3}, 0.01) == pytest.approx(
      -2.0 * 0.09)
  cfg = _cfg('task.reward=[{term: upright}, {term: pitch_squared, '
             'state: pitch, weight: 2.0}]', 'task.horizon=30')
  task, physics = rollout.build(OmegaConf.to_container(cfg, resolve=True))
  assert 'pitch' in [s.name for s in task._needed]  # measured although unseen

  class Zero:
    def act(self, t, obs):
      return np.zeros(1)

  episode = rollout.run_episode(task, physics, Zero(), seed=1)
  assert set(episode.reward_terms) == {'upright', 'pitch_squared'}
  assert episode.reward_terms['upright'] == episode.steps - episode.fallen
  assert episode.reward_terms['pitch_squared'] < 0


@pytest.mark.parametrize('entry,message', [
    ({'term': 'uprite'}, "unknown term 'uprite'; valid terms: ['gated', "
                         "'inverse', 'product', 'state', 'upright']"),
    ({'term': 'state', 'state': 'pitch', 'weight': 1.0},
     "unknown key(s) ['weight'] for term 'state'"),
    ({'term': 'gated', 'state': 'yaw_rate'}, "term 'gated' needs ['gate']"),
    ({'term': 'inverse', 'state': 'pich'}, 'pich'),
    ({'term': 'product', 'states': ['pitch', 'rol']}, 'rol'),
])
def test_bad_term_entries_name_what_is_wrong(entry, message):
  with pytest.raises(ValueError) as e:
    rewards_lib.parse([entry], 'bad')
  assert message in str(e.value)
  assert "task 'bad' reward[0]" in str(e.value)


def test_labels_number_repeated_terms_and_must_be_unique():
  terms = rewards_lib.parse([
      {'term': 'upright'},
      {'term': 'state', 'state': 'pitch'},
      {'term': 'state', 'state': 'roll', 'label': 'lean'},
      {'term': 'state', 'state': 'yaw'}], 'labels')
  assert [t.label for t in terms] == ['upright', 'state_1', 'lean', 'state_3']
  with pytest.raises(ValueError, match='repeated'):
    rewards_lib.parse([{'term': 'upright', 'label': 'x'},
                       {'term': 'state', 'state': 'pitch', 'label': 'x'}], 't')


def test_term_sums_add_up_to_the_return():
  """balance_steer: the episode sums of upright and inverse are its return,
  and upright's is the number of steps the cycle was up."""
  task, physics = rollout.build(OmegaConf.to_container(
      _cfg('task.horizon=200'), resolve=True))

  class Wobble:
    def act(self, t, obs):
      return np.array([np.sin(7 * t)])

  episode = rollout.run_episode(task, physics, Wobble(), seed=4)
  terms = episode.reward_terms
  assert set(terms) == {'upright', 'inverse'}
  assert terms['upright'] == episode.steps - episode.fallen
  assert terms['upright'] + terms['inverse'] == pytest.approx(episode.ret,
                                                              rel=1e-12)
  # inverse: 0.2 / (|error| + 0.05) per step lies in (0, 4].
  assert 0 < terms['inverse'] <= 4.0 * terms['upright']


def test_reward_terms_are_logged_per_generation(tmp_path):
  writer = tb_lib.RunWriter(str(tmp_path), _cfg())
  for g, rewards in enumerate([[{'upright': 10.0, 'inverse': 2.0},
                                {'upright': 20.0, 'inverse': 4.0}, None],
                               [{'upright': 30.0, 'inverse': 1.0}]]):
    stats = algorithms.GenerationStats(
        generation=g, best=1.0, mean=1.0, median=1.0, std=0.0, min=1.0,
        max=1.0, best_ever=1.0)
    writer.generation(stats, [1.0], eval_time=1.0, steps=1, diverged=0,
                      failures=0, rewards=rewards)
  writer.close()
  assert plot.read_scalars(str(tmp_path), 'reward/upright') == {0: 15.0,
                                                                 1: 30.0}
  assert plot.read_scalars(str(tmp_path), 'reward/inverse') == {0: 3.0,
                                                                 1: 1.0}
