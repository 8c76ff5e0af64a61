# CMA-ES (paper §5.2.3) over a fixed-size parameter vector.
# Instantiate partially; the app supplies x0 (initial parameters) and seed:
#   hydra.utils.instantiate(cfg.algo)(x0=..., seed=...)
name: cma              # run-directory label
_target_: bikestunts.framework.search.CmaSearch
_partial_: true
pop_size: 90
generations: 50
sigma0: 0.5
patience: null
bounds: null
