# Stairs going down (figure 4): `count` drops of `height`, treads `depth` long,
# after a flat run-up of `run_up` m.
kind: stairs
name: stairs
count: 5
height: 0.15
depth: 0.8
run_up: 5.0
width: 6.0
