seed: 0
resume: false
time_limit_s: null
validation:
  candidates: 2
  episodes: 100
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
    wrist: 250.0
    elbow: 500.0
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
  name: pivot
  states:
  - time
  actions:
  - front_brake
  - pelvis_up_target
  - pelvis_forward_target
  - pelvis_left_target
  reward: []
  horizon: 600
  control_dt: 0.01
  episodes: 6
  initial:
    speed: 2.5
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
  - outcome: rear_up_turn_deg
    scale: 0.0222
    cap: 180
  - outcome: after_landing_s
    cap: 2.0
    scale: 2.0
  - outcome: rear_up_turn_deg
    offset: 145.0
    cap: 5.0
    scale: 0.8
  - outcome: after_landing_s
    offset: 1.9
    cap: 0.1
    scale: 40.0
  phases:
  - name: approach
    search: false
    frozen:
    - zoo:pivot_parts/approach
    hold:
      front_brake: -1.0
    end:
      time: 1.0
  - name: lean
    search: false
    frozen:
    - zoo:pivot_parts/lean
    hold:
      front_brake: -1.0
    end:
      time: 0.2566
  - name: pivot
    frozen:
    - zoo:pivot_parts/pivot
    start:
      chain: false
    end:
      time: 0.2486
  - name: spin
    search: false
    frozen:
    - zoo:pivot_parts/spin
    start:
      wheel_speed: 1.0201
      chain: true
    hold:
      front_brake: -1.0
      pelvis_up_target: 0.0
      pelvis_forward_target: 0.0
      pelvis_left_target: 0.0
    end:
      signal: after_landing_s
      above: 0.0
      time: 3.0
  - name: turn
    search: false
    frozen:
    - zoo:pivot_parts/land
    start:
      wheel_speed: 1.4
    hold:
      front_brake: -1.0
      pelvis_up_target: 0.0
      pelvis_forward_target: 0.0
      pelvis_left_target: 0.0
    end:
      signal: rear_up_turn_deg
      above: 120.0
      time: 1.0
  - name: brake
    search: false
    frozen:
    - zoo:pivot_parts/brake
    end:
      signal: rear_tire_height
      below: 0.005
      time: 1.5
  - name: land
    search: false
    frozen:
    - zoo:pivot_parts/spin
    start:
      wheel_speed: 0.5
    hold:
      front_brake: -1.0
      pelvis_up_target: 0.0
      pelvis_forward_target: 0.0
      pelvis_left_target: 0.0
    end:
      time: 0.4
  - name: ride
    search: false
    frozen:
    - zoo:pivot_parts/spin
    start:
      wheel_speed: 1.0
    hold:
      front_brake: -1.0
      pelvis_up_target: 0.0
      pelvis_forward_target: 0.0
      pelvis_left_target: 0.0
  success:
    upright_steps: 0
    at_least:
      rear_up_turn_deg: 150.0
      after_landing_s: 2.0
    at_most:
      rear_up_s: 3.0
policy:
  family: spline
  points_per_action: 4
  horizon: 0.3
algo:
  name: cma
  _target_: bikestunts.framework.search.algorithms.cma_search
  _partial_: true
  pop_size: 16
  generations: 20
  sigma0: 0.01
  patience: null
  bounds: null
  initial: zoo:pivot_parts/turn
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
