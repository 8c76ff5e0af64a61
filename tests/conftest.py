"""Test tiers: `pytest -m unit` runs the fast unit tier of the task layer
(states, actions, rewards, BikeTask, the rollout loop, evaluation), which
the mutation tool runs once per mutant (docs/testing.md)."""

import os

import pytest

UNIT = {'test_states.py', 'test_actions.py', 'test_termination.py',
        'test_rewards.py', 'test_success.py', 'test_tasks.py',
        'test_control_step.py', 'test_evaluate.py', 'test_environment.py',
        'test_schedules.py', 'test_episode_start.py', 'test_outcomes.py',
        'test_phases.py', 'test_task_config.py', 'test_record.py'}
# Files with only some tests in the tier: those whose names start so.
UNIT_TESTS = {'test_cli.py': ('test_eval_good_input', 'test_eval_bad_input',
                             'test_eval_reads_sys_argv',
                             'test_train_bad_input')}


def pytest_collection_modifyitems(items):
  for item in items:
    name = os.path.basename(str(item.fspath))
    if name in UNIT or item.name.startswith(UNIT_TESTS.get(name, ('\0',))):
      item.add_marker(pytest.mark.unit)
