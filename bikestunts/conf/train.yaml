# bikestunts-train task=<name> policy=<name> algo=<name> evaluator=<name> seed=<n>
# Composes a run: the task (states, actions, rewards; it selects its bike and
# terrain and sets the rider's torque limits, Table 4) x policy x search x
# evaluation back-end. Any value can be overridden on the command line.
defaults:
  - bike: road
  - terrain: flat
  - rider: adult
  - task: balance_steer
  - _self_

seed: 0

sim:                # scene.SimOptions
  timestep: 0.002
  integrator: implicitfast
  cone: elliptic
  solver: Newton
  iterations: 50
  tolerance: 1.0e-08
  noslip_iterations: 0
  impratio: 1.0
