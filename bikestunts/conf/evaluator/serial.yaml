# Evaluate candidates one after the other in the main process (debugging).
_target_: bikestunts.framework.search.evaluators.SerialEvaluator
failed_value: 0.0
