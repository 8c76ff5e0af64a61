# Default: a persistent pool of local worker processes ('spawn' start).
_target_: bikestunts.framework.search.evaluators.ProcessEvaluator
workers: null  # null = all usable cores
failed_value: 0.0
start_method: spawn
chunks_per_worker: 4
