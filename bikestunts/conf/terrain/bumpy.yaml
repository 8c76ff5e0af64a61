# Random bumps: height field with U(0, max_height) elevations on a grid of
# `resolution` m; level for the first flat_start m, then ramping up.
kind: bumpy
name: bumpy
seed: 0
resolution: 0.2
max_height: 0.05
length: 60.0
width: 20.0
flat_start: 2.0
ramp: 1.0
