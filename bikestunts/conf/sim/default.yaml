# MuJoCo <option> settings of a scene (scene.SimOptions); shared by train,
# play and export. Validated in docs/validation.md: the bike configs' contact
# solref (damping 400) and the rider's armature (0.04) are tuned for this
# 1/300 s timestep, 3 physics steps per 10 ms control step (written in full
# so that 3 steps make the control period; docs/performance.md).
timestep: 0.0033333333333333335
integrator: implicitfast
cone: elliptic
solver: Newton
iterations: 50
tolerance: 1.0e-08
noslip_iterations: 0
impratio: 1.0
