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
  kind: obstacle
  name: obstacle
  distance: 6.0
  height: 0.3
  shape: cylinder
  length: 1.8
rider:
  kind: adult
  height: 1.75
  mass: 70.0
  torque_limits:
    wrist: 20.0
    elbow: 50.0
    scapula: 500.0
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
  name: bunny_hop
  states:
  - time
  - front_tire_height
  - rear_tire_height
  actions:
  - pelvis_up_target
  - pelvis_forward_target
  reward: []
  horizon: 900
  control_dt: 0.01
  episodes: 4
  initial:
    speed: 4.0
    speed_noise: 0.2
    roll_noise: 0.0
    roll_rate_noise: 0.0
  commands: {}
  rider:
    seated: false
  termination:
    max_roll: 0.8
    max_pitch: 1.2
    ground_contact: true
  final_reward:
  - outcome: obstacle_passed
  - outcome: obstacle_touched
    scale: -8.0
  - outcome: after_landing_s
    scale: 3.0
    cap: 2.0
  - outcome: max_clearance_m
    scale: 8.0
    cap: 0.4
  - outcome: max_rear_height_m
    cap: 0.4
  - outcome: max_front_height_m
    cap: 0.4
  - outcome: heading_change_deg
    scale: -0.05
    offset: 10.0
    cap: 90.0
  phases:
  - name: approach
    search: false
    frozen:
    - zoo:balance_steer
    start:
      chain: false
      wheel_speed: null
    end:
      signal: feature_time_s
      below: 0.5
  - name: hop
    hold:
      steer_rate: 0.0
    end:
      signal: after_landing_s
      above: 0.005
      time: 1.2
  - name: land
    search: false
    frozen:
    - zoo:balance_steer
    start:
      pelvis:
      - 0.0
      - 0.0
      - 0.0
    end:
      signal: after_landing_s
      above: 2.05
      time: 3.0
  success:
    upright_steps: 0
    at_least:
      obstacle_passed: 1
      both_up_s: 0.05
      after_landing_s: 2.0
    at_most:
      obstacle_touched: 0
policy:
  family: spline
  points_per_action: 4
  horizon: 1.0
algo:
  name: cma
  _target_: bikestunts.framework.search.algorithms.CmaSearch
  _partial_: true
  pop_size: 16
  generations: 40
  sigma0: 0.4
  patience: 12
  bounds: null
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
seed: 1
resume: false
validation:
  candidates: 2
  episodes: 6
