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
    front: 80.0
    rear: 100.0
  drive:
    bottom_bracket:
    - 0.335
    - 0.295
    crank_inertia: 0.0218
    crank_length: 0.175
    crank_mass: 1.35
    gear_ratio: 2.7778
    kind: chain
    pedal_offset: 0.1
    wheel: rear
  fork:
    com:
    - 0.863
    - 0.68
    inertia:
    - 0.1451
    - 0.1098
    - 0.0554
    - 0.0304
    mass: 2.45
  frame:
    com:
    - 0.354
    - 0.455
    inertia:
    - 0.1004
    - 0.328
    - 0.2295
    - -0.0544
    mass: 3.6
  frame_color:
  - 0.5
  - 0.15
  - 0.7
  - 1.0
  front_wheel:
    inertia:
    - 0.0373
    - 0.0741
    mass: 2.0
    radius: 0.26
    tire_shape: cylinder
    tire_width: 0.03
  grips:
  - 0.76
  - 0.33
  - 0.95
  name: bmx
  rear_wheel:
    inertia:
    - 0.0377
    - 0.0742
    mass: 2.2
    radius: 0.26
    tire_shape: cylinder
    tire_width: 0.03
  seat:
  - 0.16
  - 0.79
  steer_damping: 0.0
  steer_range_deg: null
  steer_tilt_deg: 14.5
  trail: 0.038
  wheelbase: 0.99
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
    elbow: 500.0
    hip: 500.0
    knee: 500.0
    pelvis: 2000.0
    scapula: 500.0
    shoulder: 550.0
    wrist: 250.0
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
  balance: null
  cap: 3.141592653589793
  land_speed: null
  points: 4
  reward: gated
  sit_after: false
  w_after: 1.0
  w_roll: 0.0
task:
  actions:
  - steer_rate
  - front_brake
  - pelvis_up_target
  - pelvis_forward_target
  commands: {}
  control_dt: 0.01
  episodes: 3
  horizon: 601
  initial:
    roll_noise: 0.02
    roll_rate_noise: 0.2
    speed: 3.0
    speed_noise: 0.25
  name: pivot
  reward:
  - above: 0.01
    gate: rear_tire_height
    scale: 1.0
    state: yaw_rate
    term: gated
  - term: upright
  rider:
    seated: true
  states:
  - time
  - yaw_rate
  termination:
    ground_contact: true
    max_pitch: 1.2
    max_roll: 0.8
terrain:
  kind: flat
  name: flat
validation:
  candidates: 2
  episodes: 6
