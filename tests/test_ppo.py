"""algo=ppo: Stable-Baselines3's PPO as a search of generations. Its actor
is our mlp policy exactly, the environments' back-end
does not change the result, bikestunts-eval, -play and -plot take its runs,
and bad settings are config errors (its exact resume: test_resume.py)."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from hydra import compose, initialize_config_module

from bikestunts import policies
from bikestunts.framework.apps import plot
from bikestunts.framework.search import objective as objective_lib

BIN = os.path.dirname(sys.executable)
TINY = ['algo=ppo', 'algo.n_steps=64', 'algo.batch_size=32',
        'algo.n_epochs=2', 'policy.hidden=[8,8]', 'task.horizon=80',
        'evaluator=serial', 'validation.episodes=1']


def _cfg(*overrides):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    return compose('train', overrides=TINY + list(overrides))


def _search(*overrides):
  cfg = _cfg(*overrides)
  return objective_lib.make_search(cfg, len(cfg.task.states),
                                   len(cfg.task.actions))


def test_the_actor_is_the_mlp_policy_that_eval_runs():
  search, objective = _search('algo.vec_env=dummy')
  try:
    search.tell([0.0])                    # one PPO iteration: new weights
    import torch  # pylint: disable=import-outside-toplevel
    with torch.no_grad():                 # (SB3 starts the mean near 0)
      search.model.policy.action_net.weight *= 300.0
    theta = search.actor_params()
    policy = objective.policy(theta)
    assert isinstance(policy, policies.MLPPolicy) and policy.output == 'clip'
    obs = np.random.RandomState(0).randn(20, policy.num_obs) * 2
    expected, _ = search.model.predict(obs, deterministic=True)
    ours = np.array([policy.act(0.0, o) for o in obs])
    np.testing.assert_allclose(ours, expected, atol=1e-6)  # float32 in SB3
    assert (np.abs(ours) == 1).any()      # the clip, not a tanh
  finally:
    search.close()


def test_subprocess_and_in_process_environments_give_the_same_result():
  thetas = {}
  for vec_env in ('dummy', 'subproc'):
    search, _ = _search(f'algo.vec_env={vec_env}', 'seed=4')
    try:
      for value in (1.0, 2.0):
        search.ask()
        search.tell([value])
      thetas[vec_env] = search.ask()[0]
    finally:
      search.close()
  np.testing.assert_array_equal(thetas['dummy'], thetas['subproc'])


def test_a_ppo_run_is_scored_by_eval_and_drawn_by_plot(tmp_path):
  study = tmp_path / 'study'
  for algo, extra in (('ppo', TINY), ('cma', ['algo=cma', 'algo.pop_size=4',
                                              'task.horizon=80',
                                              'evaluator=serial',
                                              'validation.episodes=1'])):
    subprocess.run([os.path.join(BIN, 'bikestunts-train'), *extra,
                    'algo.generations=2',
                    f'hydra.run.dir={study}/{algo}/seed_0'],
                   capture_output=True, text=True, check=True)
  run = study / 'ppo' / 'seed_0'
  evaluation = subprocess.run(
      [os.path.join(BIN, 'bikestunts-eval'), f'policy={run}/best.policy',
       'episodes=3', 'workers=1'], capture_output=True, text=True,
      check=True)
  summary = json.loads(evaluation.stdout.strip().splitlines()[-1])
  assert summary['episodes'] == 3 and summary['task'] == 'balance_steer'
  play = subprocess.run(
      [os.path.join(BIN, 'bikestunts-play'), f'policy={run}/best.policy'],
      capture_output=True, text=True, check=True)
  assert json.loads(play.stdout.strip().splitlines()[-1])['upright_s'] > 0
  # Simulated steps: the generation's episodes and validation episode (at
  # most 80 steps each) and PPO's 64 x 2 steps a generation.
  steps = plot.read_scalars(str(run), 'perf/sim_steps')
  assert sorted(steps) == [0, 1]
  assert 128 < steps[0] <= 128 + 160 and steps[1] - steps[0] > 128
  curves = plot.load_curves(str(study), 'value/best_ever', x='wall_time')
  assert set(curves) == {'ppo', 'cma'}
  assert (np.diff(curves['ppo'].x[0]) > 0).all()
  out = tmp_path / 'time.png'
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-plot'), f'root={study}', f'out={out}',
       'x=sim_steps', 'tag=value/best_ever'], capture_output=True, text=True)
  assert proc.returncode == 0, proc.stderr
  assert out.stat().st_size > 10_000


@pytest.mark.parametrize('override, message', [
    ('algo.batch_size=500', 'algo.batch_size=500: must be at most algo.'
                            'n_steps x algo.n_envs = 128'),
    ('algo.vec_env=threads', "algo.vec_env='threads': valid: ['subproc', "
                             "'dummy']"),
    ('algo.learning_rate=0', 'algo.learning_rate=0: must be a number > 0'),
    ('algo.gamma=1.5', 'algo.gamma=1.5: must be in [0, 1]'),
    ('algo.n_envs=0', 'algo.n_envs'),
    ('algo.ent_coef=-0.1', 'algo.ent_coef=-0.1: must be a number >= 0'),
    ('algo.gae_lambda=-0.5', 'algo.gae_lambda=-0.5: must be in [0, 1]'),
    ('+algo.n_stepz=3', "unknown key(s) ['n_stepz']"),
    ('policy=mlp', 'use policy=sb3_mlp'),
])
def test_bad_ppo_settings_fail_at_config_time(tmp_path, override, message):
  proc = subprocess.run(
      [os.path.join(BIN, 'bikestunts-train'), *TINY, override,
       f'hydra.run.dir={tmp_path}/bad'], capture_output=True, text=True)
  assert proc.returncode == 2, proc.stderr
  assert message in proc.stderr
  assert not (tmp_path / 'bad').exists()
