seed: 0
resume: false
time_limit_s: null
validation:
  candidates: 2
  episodes: 10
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
  kind: slope
  name: slope
  angle: 2.5
rider:
  kind: adult
  height: 1.75
  mass: 70.0
  torque_limits:
    wrist: 50.0
    elbow: 100.0
    scapula: 100.0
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
  name: endo
  states:
  - handlebar
  - roll
  - roll_rate
  - pitch
  - pitch_rate
  - pitch_error
  - front_wheel_speed
  - torso_coronal
  - torso_coronal_rate
  actions:
  - steer_rate
  - front_brake
  - torso_coronal_rate
  reward:
  - term: upright
  - term: inverse
    state: pitch_error
    weight: 0.5
    eps: 0.1
  - term: inverse
    state: roll
    weight: 1.0
    eps: 0.1
  horizon: 1200
  control_dt: 0.01
  episodes: 3
  initial:
    speed: 3.0
    speed_noise: 0.25
    roll_noise: 0.02
    roll_rate_noise: 0.2
  commands:
    pitch:
      kind: constant
      value: -0.58
  rider:
    seated: true
  termination:
    max_roll: 0.8
    max_pitch: 1.2
    ground_contact: true
  final_reward: []
  phases:
  - replay: zoo:endo_lift_high
    until: lift
  - name: balance
    end:
      signal: rear_tire_height
      below: 0.02
      time: 10.0
  success:
    upright_steps: 0
    at_least:
      max_rear_height_m: 0.2
      phases_completed: 2
      rear_up_s: 5.5
    at_most:
      max_front_height_m: 0.05
policy:
  family: linear
algo:
  name: cma
  _target_: bikestunts.framework.search.algorithms.cma_search
  _partial_: true
  pop_size: 32
  generations: 40
  sigma0: 0.15
  patience: null
  bounds: null
  initial: zoo:endo_parts/start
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
