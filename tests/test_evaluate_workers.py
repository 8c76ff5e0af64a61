"""bikestunts-eval gives the same results for any worker count. It starts
process pools, so it stays out of the fast unit tier (conftest.py)."""

import json

import numpy as np
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf

from bikestunts.framework.apps import evaluate
from bikestunts.policies import LinearPolicy

WEIGHT = np.array([[-1.0, 0.0, -2.0, -0.5]])  # steers toward the fall


def _config(horizon=40):
  with initialize_config_module(config_module='bikestunts.conf',
                                version_base=None):
    cfg = compose('train', overrides=[f'task.horizon={horizon}'])
  return OmegaConf.to_container(cfg, resolve=True)


def test_results_are_the_same_for_any_worker_count(tmp_path, capsys):
  (tmp_path / 'run.yaml').write_text(OmegaConf.to_yaml(_config(60)))
  LinearPolicy(4, 1, weight=WEIGHT, bias=np.zeros(1)).save(
      tmp_path / 'best.policy')
  lines = []
  for extra in (['workers=1'], ['workers=2'], ['evaluator=serial']):
    evaluate.main([f'policy={tmp_path}/best.policy', 'episodes=5', 'seed=4',
                   *extra])
    lines.append(json.loads(capsys.readouterr().out.strip().splitlines()[-1]))
  assert lines[0] == lines[1] == lines[2]
  assert lines[0]['failures'] == 0 and lines[0]['episodes'] == 5
  for key in ('success_rate', 'mean_return', 'mean_upright_s', 'fell',
              'diverged', 'mean_abs_handlebar_error'):
    assert key in lines[0]
