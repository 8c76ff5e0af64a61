# PPO (Stable-Baselines3; beyond the paper, docs/learning.md): gradient RL on
# the same task, episodes and success rule. One generation is `iterations`
# PPO iterations of n_steps x n_envs control steps; each generation's actor
# is scored on the task's K episodes and the run's validation episodes
# like any candidate (framework/search/ppo.py).
# The app supplies env_cfg (the task), seed and hidden (policy.hidden).
defaults:
  - override /policy@_global_.policy: sb3_mlp

name: ppo              # run-directory label
_target_: bikestunts.framework.search.ppo.PpoSearch
_partial_: true
generations: 100
patience: null
iterations: 1          # PPO iterations per generation
n_envs: 2              # environments stepped together (a setting: results depend on it)
vec_env: subproc       # subproc (a process per environment) or dummy (this process): same result
n_steps: 1024          # control steps per environment per iteration
batch_size: 64
n_epochs: 10
learning_rate: 0.0003
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.0
vf_coef: 0.5
max_grad_norm: 0.5
