seed: 0
resume: false
time_limit_s: null
validation:
  candidates: 2
  episodes: 20
bike:
  name: road
  wheelbase: 0.989
  trail: 0.062
  steer_tilt_deg: 15.8
  steer_range_deg: 60.0
  steer_damping: 0.0
  rear_wheel:
    radius: 0.332
    mass: 1.4
    inertia:
    - 0.0552
    - 0.0764
    tire_width: 0.015
    tire_shape: cylinder
  front_wheel:
    radius: 0.334
    mass: 1.6
    inertia:
    - 0.0553
    - 0.1062
    tire_width: 0.015
    tire_shape: cylinder
  frame:
    mass: 3.7
    com:
    - 0.381
    - 0.52
    inertia:
    - 0.2511
    - 0.4368
    - 0.2493
    - -0.0518
  fork:
    mass: 2.3
    com:
    - 0.906
    - 0.733
    inertia:
    - 0.098
    - 0.0692
    - 0.0396
    - 0.0044
  drive:
    kind: chain
    wheel: rear
    gear_ratio: 2.8235
    crank_length: 0.1725
    bottom_bracket:
    - 0.391
    - 0.277
    pedal_offset: 0.09
    crank_mass: 0.8
    crank_inertia: 0.0138
  brake_torque:
    front: 150.0
    rear: 120.0
  seat:
  - 0.2
  - 0.966
  grips:
  - 0.93
  - 0.2
  - 0.93
  frame_color:
  - 0.45
  - 0.78
  - 0.72
  - 1.0
terrain:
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
rider:
  kind: adult
  height: 1.75
  mass: 70.0
  torque_limits:
    wrist: 50.0
    elbow: 150.0
    scapula: 200.0
    shoulder: 550.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 500.0
  servo_saturation: 0.25
  damping_ratio: 1.0
  armature: 0.04
  seated: true
task:
  name: balance_steer_bumpy
  states:
  - handlebar
  - handlebar_error
  - roll
  - roll_rate
  actions:
  - steer_rate
  reward:
  - term: upright
  - term: inverse
    state: handlebar_error
    weight: 0.2
    eps: 0.05
  horizon: 1000
  control_dt: 0.01
  episodes: 6
  initial:
    speed: 4.0
    speed_noise: 0.5
    roll_noise: 0.03
    roll_rate_noise: 0.3
  commands:
    handlebar:
      kind: piecewise
      value: 0.0
      low: -0.2
      high: 0.2
      hold:
      - 2.0
      - 4.0
      start: 1.0
  rider:
    seated: true
  termination:
    max_roll: 0.8
    max_pitch: 1.2
    ground_contact: true
  success:
    max_mean_abs:
      handlebar_error: 0.08
policy:
  family: neat
  node_add_prob: 0.03
  conn_add_prob: 0.05
  weight_init_stdev: 1.0
  weight_mutate_rate: 0.8
  weight_mutate_power: 0.2
  bias: false
algo:
  name: neat
  _target_: bikestunts.framework.search.algorithms.neat_search
  _partial_: true
  pop_size: 90
  generations: 2
  survival_threshold: 0.2
  structural_mutation: true
  patience: null
  freeze: null
  initial: zoo:balance_steer_bumpy_step1
evaluator:
  _target_: bikestunts.framework.search.evaluators.ProcessEvaluator
  workers: null
  failed_value: 0.0
  start_method: spawn
  chunks_per_worker: 4
sim:
  timestep: 0.0033333333333333335
  integrator: implicitfast
  cone: elliptic
  solver: Newton
  iterations: 50
  tolerance: 1.0e-08
  noslip_iterations: 0
  impratio: 1.0
