"""Test tiers: `pytest -m unit` runs the fast unit tier of the task layer
(states, actions, rewards, BikeTask, the rollout loop, evaluation), which
the mutation tool runs once per mutant (docs/testing.md)."""

import os

import pytest

UNIT = {'test_states.py', 'test_actions.py', 'test_termination.py',
        'test_rewards.py', 'test_success.py', 'test_tasks.py',
        'test_control_step.py', 'test_evaluate.py', 'test_environment.py'}


def pytest_collection_modifyitems(items):
  for item in items:
    if os.path.basename(str(item.fspath)) in UNIT:
      item.add_marker(pytest.mark.unit)
