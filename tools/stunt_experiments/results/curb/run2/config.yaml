algo:
  _partial_: true
  _target_: bikestunts.framework.search.algorithms.CmaSearch
  bounds: null
  generations: 50
  name: cma
  patience: 3
  pop_size: 90
  sigma0: 0.5
bike:
  brake_torque:
    front: 150.0
    rear: 120.0
  drive:
    bottom_bracket:
    - 0.391
    - 0.277
    crank_inertia: 0.0138
    crank_length: 0.1725
    crank_mass: 0.8
    gear_ratio: 2.8235
    kind: chain
    pedal_offset: 0.09
    wheel: rear
  fork:
    com:
    - 0.906
    - 0.733
    inertia:
    - 0.098
    - 0.0692
    - 0.0396
    - 0.0044
    mass: 2.3
  frame:
    com:
    - 0.381
    - 0.52
    inertia:
    - 0.2511
    - 0.4368
    - 0.2493
    - -0.0518
    mass: 3.7
  frame_color:
  - 0.45
  - 0.78
  - 0.72
  - 1.0
  front_wheel:
    inertia:
    - 0.0553
    - 0.1062
    mass: 1.6
    radius: 0.334
    tire_shape: cylinder
    tire_width: 0.015
  grips:
  - 0.93
  - 0.2
  - 0.93
  name: road
  rear_wheel:
    inertia:
    - 0.0552
    - 0.0764
    mass: 1.4
    radius: 0.332
    tire_shape: cylinder
    tire_width: 0.015
  seat:
  - 0.2
  - 0.966
  steer_damping: 0.0
  steer_range_deg: 60.0
  steer_tilt_deg: 15.8
  trail: 0.062
  wheelbase: 0.989
evaluator:
  _target_: bikestunts.framework.search.evaluators.ProcessEvaluator
  chunks_per_worker: 4
  failed_value: 0.0
  start_method: spawn
  workers: null
policy:
  family: spline
  horizon: 1.0
  points_per_action: 4
resume: false
rider:
  armature: 0.01
  damping_ratio: 1.0
  height: 1.75
  kind: adult
  mass: 70.0
  seated: true
  servo_saturation: 0.25
  torque_limits:
    ankle: 500.0
    elbow: 150.0
    hip: 500.0
    knee: 500.0
    pelvis: 2000.0
    scapula: 200.0
    shoulder: 550.0
    wrist: 50.0
seed: 0
sim:
  cone: elliptic
  impratio: 1.0
  integrator: implicitfast
  iterations: 50
  noslip_iterations: 0
  solver: Newton
  timestep: 0.002
  tolerance: 1.0e-08
stunt:
  hold_initial_speed: false
task:
  actions:
  - steer_rate
  - rear_accel
  - torso_sagittal_target
  commands: {}
  control_dt: 0.01
  episodes: 3
  horizon: 800
  initial:
    roll_noise: 0.02
    roll_rate_noise: 0.2
    speed: 3.0
    speed_noise: 0.25
  name: curb
  reward:
  - scale: 1.0
    state: pitch
    term: state
  rider:
    seated: true
  states:
  - time
  - pitch
  termination:
    ground_contact: true
    max_pitch: 1.2
    max_roll: 0.8
terrain:
  distance: 5.0
  height: 0.12
  kind: curb
  name: curb
validation:
  candidates: 2
  episodes: 6
