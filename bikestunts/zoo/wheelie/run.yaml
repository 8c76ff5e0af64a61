seed: 0
resume: false
time_limit_s: null
validation:
  candidates: 2
  episodes: 20
bike:
  name: bmx
  wheelbase: 0.99
  trail: 0.038
  steer_tilt_deg: 14.5
  steer_range_deg: null
  steer_damping: 0.0
  rear_wheel:
    radius: 0.26
    mass: 2.2
    inertia:
    - 0.0377
    - 0.0742
    tire_width: 0.03
    tire_shape: cylinder
  front_wheel:
    radius: 0.26
    mass: 2.0
    inertia:
    - 0.0373
    - 0.0741
    tire_width: 0.03
    tire_shape: cylinder
  frame:
    mass: 3.6
    com:
    - 0.354
    - 0.455
    inertia:
    - 0.1004
    - 0.328
    - 0.2295
    - -0.0544
  fork:
    mass: 2.45
    com:
    - 0.863
    - 0.68
    inertia:
    - 0.1451
    - 0.1098
    - 0.0554
    - 0.0304
  drive:
    kind: chain
    wheel: rear
    gear_ratio: 2.7778
    crank_length: 0.175
    bottom_bracket:
    - 0.335
    - 0.295
    pedal_offset: 0.1
    crank_mass: 1.35
    crank_inertia: 0.0218
  brake_torque:
    front: 80.0
    rear: 100.0
  seat:
  - 0.16
  - 0.79
  grips:
  - 0.76
  - 0.33
  - 0.95
  frame_color:
  - 0.5
  - 0.15
  - 0.7
  - 1.0
terrain:
  kind: flat
  name: flat
rider:
  kind: adult
  height: 1.75
  mass: 70.0
  torque_limits:
    wrist: 10.0
    elbow: 100.0
    scapula: 100.0
    shoulder: 150.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 60.0
  servo_saturation: 0.25
  damping_ratio: 1.0
  armature: 0.04
  seated: true
task:
  name: wheelie
  states:
  - roll
  - roll_rate
  - pitch
  - pitch_rate
  - pitch_error
  - rear_wheel_speed
  - torso_coronal
  - torso_coronal_rate
  actions:
  - rear_accel
  - torso_coronal_rate
  reward:
  - term: upright
  - term: inverse
    state: pitch_error
    weight: 0.5
    eps: 0.1
  - term: inverse
    state: rear_wheel_speed_error
    weight: 1.0
    eps: 0.5
  - term: inverse
    state: roll
    weight: 0.5
    eps: 0.1
  horizon: 1200
  control_dt: 0.01
  episodes: 3
  initial:
    speed: 3.0
    speed_noise: 0.3
    roll_noise: 0.02
    roll_rate_noise: 0.2
  commands:
    pitch:
      kind: constant
      value: 0.5
    rear_wheel_speed:
      kind: constant
      value: 4.0
  rider:
    seated: true
  termination:
    max_roll: 0.8
    max_pitch: 1.2
    ground_contact: true
  success:
    at_least:
      front_up_s: 10.0
policy:
  family: linear
algo:
  name: cma
  _target_: bikestunts.framework.search.algorithms.cma_search
  _partial_: true
  pop_size: 32
  generations: 60
  sigma0: 0.5
  patience: null
  bounds: null
  initial: null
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
