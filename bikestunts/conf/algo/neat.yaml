# NEAT (paper §5.2.3): topology and weights evolve together.
# Instantiate partially; the app supplies num_inputs, num_outputs and seed:
#   hydra.utils.instantiate(cfg.algo)(num_inputs=..., num_outputs=..., seed=...)
name: neat              # run-directory label
_target_: bikestunts.framework.search.algorithms.neat_search
_partial_: true
pop_size: 90
generations: 50
survival_threshold: 0.2
structural_mutation: true
patience: 3              # stop after 3 generations without a new best (paper §5.2.3)
freeze: null             # two-step learning: a first step's NEAT policy (zoo:<task> or its best.policy, run.yaml beside it) kept frozen in every genome (docs/learning.md)
initial: null            # warm start: a NEAT policy (zoo:<task> or its best.policy, run.yaml beside it) that every genome of the first generation starts from, mutated; nothing stays frozen (docs/learning.md)
