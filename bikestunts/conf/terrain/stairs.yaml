# Stairs going down (figure 4): `count` drops of `height`, treads `depth` long,
# after a flat run-up of run_up ± run_up_jitter m, the offset drawn from U(-1, 1)
# with `seed` (terrain.stairs_run_up; seed 0: 5.137 m, 7: 5.125 m, 3: 4.586 m,
# 4: 5.443 m). Train on one seed, evaluate on another (terrain.seed=N).
kind: stairs
name: stairs
seed: 0
count: 5
height: 0.15
depth: 0.8
run_up: 5.0
run_up_jitter: 0.5
width: 6.0
