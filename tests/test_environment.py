"""The task under dm_control's `control.Environment`: specs, control period,
time limit and seeding (the same BikeTask the search runs)."""

import numpy as np
import pytest
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework.apps import evaluate
from bikestunts.framework.search import evaluators
from bikestunts.tasks import rollout


def _cfg(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=list(overrides))
  return OmegaConf.to_container(cfg, resolve=True)


def test_environment_specs_period_and_time_limit():
  env = rollout.environment(_cfg('task=endo_balance', 'task.horizon=7'),
                            seed=2, decorate=False)
  spec = env.action_spec()
  assert spec.shape == (2,) and spec.dtype == np.float64
  assert spec.name == 'normalized_actions'
  np.testing.assert_array_equal(spec.minimum, [-1.0, -1.0])
  np.testing.assert_array_equal(spec.maximum, [1.0, 1.0])
  obs = env.reset().observation
  assert list(obs) == ['handlebar', 'roll', 'roll_rate', 'pitch',
                       'pitch_rate', 'pitch_error']
  assert all(v.shape == (1,) for v in obs.values())
  # 0.01 s control period: 5 physics steps of 2 ms per env step.
  assert env.control_timestep() == pytest.approx(0.01)
  t0 = env.physics.data.time
  step = env.step(np.zeros(2))
  assert env.physics.data.time - t0 == pytest.approx(0.01)
  steps = 1
  while not step.last():
    step = env.step(np.zeros(2))
    steps += 1
  # The horizon ends it (0.07 s: too soon to fall), not as a failure.
  assert steps == 7 and step.discount == 1.0


def test_environment_renders_the_decorated_scene_by_default():
  """The Environment is for watching: its default scene carries the visual
  geoms (spokes, rims, the rider's skin) that the search's scene leaves
  out; the collision geoms are the same."""
  cfg = _cfg('task.horizon=3')
  shown = rollout.environment(cfg, seed=0).physics.model
  bare = rollout.environment(cfg, seed=0, decorate=False).physics.model
  assert shown.ngeom > bare.ngeom
  assert (sum(shown.geom_contype != 0) == sum(bare.geom_contype != 0))


def test_environment_seed_gives_the_fast_loops_initial_state():
  cfg = _cfg()
  env = rollout.environment(cfg, seed=11, decorate=False)
  env.reset()
  qpos = env.physics.data.qpos.copy()
  task, physics = rollout.build(cfg)
  task._random = np.random.RandomState(11)
  task.initialize_episode(physics)
  np.testing.assert_array_equal(physics.data.qpos, qpos)


@pytest.mark.parametrize('node,workers,kind,count', [
    ({'_target_': 'bikestunts.framework.search.evaluators.ProcessEvaluator'},
     1, evaluators.SerialEvaluator, None),
    ({'_target_': 'bikestunts.framework.search.evaluators.ProcessEvaluator'},
     3, evaluators.ProcessEvaluator, 3),
    ({'_target_': 'bikestunts.framework.search.evaluators.ProcessEvaluator',
      'workers': 1, 'failed_value': -2.0}, None, evaluators.SerialEvaluator,
     None),
    ({'_target_': 'bikestunts.framework.search.evaluators.SerialEvaluator',
      'failed_value': -3.0}, None, evaluators.SerialEvaluator, None),
])
def test_eval_evaluator_from_workers(node, workers, kind, count):
  """workers=1 runs in this process; N > 1 is a pool of N; failed_value
  is kept either way."""
  evaluator = evaluate.make_evaluator(node, workers)
  assert type(evaluator) is kind  # pylint: disable=unidiomatic-typecheck
  assert evaluator.failed_value == node.get('failed_value', 0.0)
  if count is not None:
    assert evaluator.workers == count
  evaluator.close()


def test_workers_only_for_the_process_evaluator():
  with pytest.raises(ValueError, match='workers=2: sets the processes of '
                     'evaluator=process, not of SerialEvaluator'):
    evaluate.make_evaluator(
        {'_target_': 'bikestunts.framework.search.evaluators.'
                     'SerialEvaluator'}, 2)
  with pytest.raises(ValueError, match='workers=0'):
    evaluate.make_evaluator(
        {'_target_': 'bikestunts.framework.search.evaluators.'
                     'ProcessEvaluator'}, 0)
