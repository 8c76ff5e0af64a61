"""The README's set-up is what CI runs."""

import os
import re

ROOT = os.path.join(os.path.dirname(__file__), '..')


def test_ci_runs_exactly_the_readme_test_command():
  readme = open(os.path.join(ROOT, 'README.md'), encoding='utf-8').read()
  blocks = re.findall(r'```bash\n(.*?)\n```', readme, re.S)
  test_command = [b for b in blocks if b.endswith('.venv/bin/pytest')]
  assert len(test_command) == 1, blocks
  ci = open(os.path.join(ROOT, '.ci', 'run'), encoding='utf-8').read()
  commands = [line for line in ci.splitlines()
              if line and not line.startswith('#') and 'pytest' in line]
  assert commands == test_command
  assert test_command[0].startswith('tools/system-packages.sh && ')
  assert os.access(os.path.join(ROOT, 'tools', 'system-packages.sh'),
                   os.X_OK)


def test_system_packages_script_installs_what_is_missing(tmp_path):
  """With dpkg reporting the packages missing, the script runs apt-get
  update and install of exactly the EGL/Mesa set (sudo when not root)."""
  import subprocess  # pylint: disable=import-outside-toplevel
  log = tmp_path / 'calls'
  for name, body in (('dpkg', 'exit 1'),
                     ('apt-get', f'echo "apt-get $*" >> {log}'),
                     ('sudo', f'echo "sudo" >> {log}; "$@"'),
                     ('id', 'echo 1000')):
    tool = tmp_path / name
    tool.write_text(f'#!/bin/sh\n{body}\n')
    tool.chmod(0o755)
  env = dict(os.environ, PATH=f'{tmp_path}:{os.environ["PATH"]}')
  script = os.path.join(ROOT, 'tools', 'system-packages.sh')
  result = subprocess.run([script], env=env, capture_output=True, text=True,
                          timeout=30)
  assert result.returncode == 0, result.stderr
  assert log.read_text().splitlines() == [
      'sudo', 'apt-get update -qq', 'sudo',
      'apt-get install -y -qq libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 '
      'libglx-mesa0 xvfb xdotool']
