# bikestunts-export bike=<name> terrain=<name> rider=<none|adult> out=<file.xml>
# Writes the composed scene as one standalone MJCF file.
defaults:
  - bike: road
  - terrain: flat
  - rider: none
  - _self_
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

out: ???            # output path; relative paths resolve against your cwd

sim:                # scene.SimOptions
  timestep: 0.002
  integrator: implicitfast
  cone: elliptic
  solver: Newton
  iterations: 50
  tolerance: 1.0e-08
  noslip_iterations: 0
  impratio: 1.0

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    chdir: false
