# Fixed-topology MLP feedback policy (baseline for CMA-ES): tanh everywhere.
family: mlp
hidden: [16, 16]  # hidden layer sizes
seed: 0           # initial weights (torch default init)
output: tanh      # tanh, or clip: a linear output clipped to [-1, 1] (policy=sb3_mlp)
