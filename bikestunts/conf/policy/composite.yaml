# Feed-forward phase then feedback phase (e.g. lift the wheel, then balance).
# Switch on time ({time: T}) or on one observation ({index, op, threshold});
# once switched it stays switched until the episode resets.
family: composite
first:
  family: spline
  points_per_action: 4
  horizon: 1.0
second:
  family: linear
switch:
  time: 1.0
first_obs: null   # obs indices for the first phase (null: all)
second_obs: null  # obs indices for the second phase (null: all)
