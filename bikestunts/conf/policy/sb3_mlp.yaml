# The actor of Stable-Baselines3's PPO MlpPolicy (algo=ppo): tanh hidden
# layers and a linear mean action, clipped to [-1, 1] as PPO acts
# deterministically. `hidden` is the actor's (and the critic's) net_arch.
family: mlp
hidden: [64, 64]  # SB3's default net_arch for PPO
seed: 0           # unused by PPO (SB3 initializes from the run seed)
output: clip
