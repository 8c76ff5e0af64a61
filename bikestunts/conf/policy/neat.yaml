# NEAT feedback policy (§5.2.3): evolves structure and weights; sigmoid units,
# inputs wired straight to outputs at start (Figure 5 Left).
family: neat
# Population size, survival and structural mutation are search settings:
# conf/algo/neat.yaml and neat_fixed.yaml.
node_add_prob: 0.03       # add-neuron mutation (Stanley & Miikkulainen 2002)
conn_add_prob: 0.05       # add-connection mutation
weight_init_stdev: 1.0    # initial weights ~ N(0, stdev)
weight_mutate_rate: 0.8   # chance a weight/bias is perturbed
weight_mutate_power: 0.5  # Gaussian perturbation stdev
bias: false               # the paper's units have no bias (true: it evolves)
