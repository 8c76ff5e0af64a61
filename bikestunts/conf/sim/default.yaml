# MuJoCo <option> settings of a scene (scene.SimOptions); shared by train,
# play and export. Validated in docs/validation.md: the bike configs' contact
# solref is tuned for this 2 ms timestep.
timestep: 0.002
integrator: implicitfast
cone: elliptic
solver: Newton
iterations: 50
tolerance: 1.0e-08
noslip_iterations: 0
impratio: 1.0
