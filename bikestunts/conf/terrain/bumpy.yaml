# Random bumps: height field with U(0, max_height) elevations on a grid of
# `resolution` m, drawn with `seed`; level for the first flat_start m, then
# ramping up. 60 m across and 20 m behind the start: a rider following
# balance_steer's commands for 10 s goes up to 28 m sideways and 14 m back
# (50 episodes), so it never leaves the bumps for the plane around them.
kind: bumpy
name: bumpy
seed: 0
resolution: 0.2
max_height: 0.05
length: 60.0
width: 60.0
behind: 20.0
flat_start: 2.0
ramp: 1.0
