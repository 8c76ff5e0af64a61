# Ray cluster back-end; needs `pip install bikestunts[ray]`.
_target_: bikestunts.framework.search.evaluators.RayEvaluator
address: null  # null = start/reuse a local cluster; e.g. auto or ray://head:10001
failed_value: 0.0
chunks: null  # null = one task per cluster CPU
