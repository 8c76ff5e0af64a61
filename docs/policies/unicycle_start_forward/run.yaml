seed: 0
resume: false
time_limit_s: null
validation:
  candidates: 2
  episodes: 6
bike:
  name: unicycle
  wheelbase: 0.0
  trail: 0.0
  steer_range_deg: null
  rear_wheel:
    radius: 0.25
    mass: 2.02
    inertia:
    - 0.0314
    - 0.0619
    tire_width: 0.03
    tire_shape: cylinder
  front_wheel: null
  fork: null
  frame:
    mass: 1.75
    com:
    - 0.0
    - 0.629
    inertia:
    - 0.1112
    - 0.1098
    - 0.0014
    - 0.0
  drive:
    kind: direct
    wheel: rear
    crank_length: 0.114
    pedal_offset: 0.085
    crank_mass: 0.8
    crank_inertia: 0.0069
  brake_torque:
    front: 0.0
    rear: 0.0
  seat:
  - 0.0
  - 0.94
  grips: null
  frame_color:
  - 0.85
  - 0.65
  - 0.1
  - 1.0
terrain:
  kind: flat
  name: flat
rider:
  kind: adult
  height: 1.7
  mass: 65.0
  torque_limits:
    wrist: 10.0
    elbow: 100.0
    scapula: 100.0
    shoulder: 150.0
    pelvis: 2000.0
    hip: 100.0
    knee: 100.0
    ankle: 60.0
  servo_saturation: 0.25
  damping_ratio: 1.0
  armature: 0.04
  seated: true
  skin_color:
  - 0.97
  - 0.95
  - 0.93
  - 1.0
  shirt_color:
  - 0.98
  - 0.8
  - 0.1
  - 1.0
  shorts_color:
  - 0.45
  - 0.2
  - 0.7
  - 1.0
  shoe_color:
  - 0.85
  - 0.1
  - 0.1
  - 1.0
task:
  name: unicycle_start
  states:
  - roll
  - roll_rate
  - pitch
  - pitch_rate
  - rear_wheel_speed
  - rear_wheel_speed_error
  - torso_transverse
  actions:
  - rear_accel
  - torso_transverse_rate
  reward:
  - term: upright
  - term: inverse
    state: rear_wheel_speed_error
    weight: 0.5
    eps: 0.1
  horizon: 1000
  control_dt: 0.01
  episodes: 3
  initial:
    speed: 0.0
    speed_noise: 0.0
    roll_noise: 0.01
    roll_rate_noise: 0.05
  commands:
    rear_wheel_speed:
      kind: ramp
      value: 0.0
      high: 2.0
      start: 0.5
      ramp: 3.0
  rider:
    seated: true
    wheel_speed_min: -1.0
  termination:
    max_roll: 0.8
    max_pitch: 1.2
    ground_contact: true
  success:
    max_mean_abs:
      rear_wheel_speed_error: 0.3
policy:
  family: neat
  node_add_prob: 0.03
  conn_add_prob: 0.05
  weight_init_stdev: 1.0
  weight_mutate_rate: 0.8
  weight_mutate_power: 0.5
  bias: false
algo:
  name: neat
  _target_: bikestunts.framework.search.algorithms.neat_search
  _partial_: true
  pop_size: 90
  generations: 20
  survival_threshold: 0.2
  structural_mutation: true
  patience: null
  freeze: zoo:unicycle
evaluator:
  _target_: bikestunts.framework.search.evaluators.SerialEvaluator
  failed_value: 0.0
sim:
  timestep: 0.0033333333333333335
  integrator: implicitfast
  cone: elliptic
  solver: Newton
  iterations: 50
  tolerance: 1.0e-08
  noslip_iterations: 0
  impratio: 1.0
