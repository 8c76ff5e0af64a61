# CMA-ES (paper §5.2.3) over a fixed-size parameter vector.
# Instantiate partially; the app supplies x0 (initial parameters) and seed:
#   hydra.utils.instantiate(cfg.algo)(x0=..., seed=...)
# CMA cannot optimize the default NEAT policy: algo=cma selects the linear
# feedback policy (a network with direct input -> output connections only,
# the fixed parametrization of Figure 12 Left). A `policy=` on the command
# line still wins (mlp, spline, composite).
# (This group's package is `algo`, hence the explicit @_global_.policy;
# task_algo cannot do this: Hydra forbids overrides under an interpolated
# defaults entry such as `optional task_algo: ${task}_${algo}`.)
defaults:
  - override /policy@_global_.policy: linear

name: cma              # run-directory label
_target_: bikestunts.framework.search.algorithms.cma_search
_partial_: true
pop_size: 90
generations: 50
sigma0: 0.5
patience: 3              # stop after 3 generations without a new best (paper §5.2.3)
bounds: null
initial: null           # a policy file or zoo:<task> to start from (warm start)
