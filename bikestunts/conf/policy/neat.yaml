# NEAT feedback policy (§5.2.3): evolves structure and weights; sigmoid units,
# inputs wired straight to outputs at start (Figure 5 Left).
family: neat
pop_size: 90              # candidates per generation (paper: 90)
survival_threshold: 0.2   # top 20% of each species reproduce
structural_mutation: true # false: fixed topology ("without augmenting topology")
node_add_prob: 0.03       # add-neuron mutation (Stanley & Miikkulainen 2002)
conn_add_prob: 0.05       # add-connection mutation
weight_mutate_rate: 0.8   # chance a weight/bias is perturbed
weight_mutate_power: 0.5  # Gaussian perturbation stdev
