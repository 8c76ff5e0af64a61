# Feed-forward spline policy (§5.2.1): per action, control points (time, value)
# joined by cubic Hermite segments with zero tangents; actions depend on t only.
family: spline
points_per_action: 4  # control points per action
horizon: 1.0          # seconds; control-point times lie in [0, horizon)
