# Fixed-topology MLP feedback policy (baseline for CMA-ES): tanh everywhere.
family: mlp
hidden: [16, 16]  # hidden layer sizes
seed: 0           # initial weights (torch default init)
