bike:
  name: high_wheeler
  wheelbase: 0.85
  trail: 0.0569
  steer_tilt_deg: 5.0
  steer_range_deg: 70.0
  steer_damping: 0.0
  rear_wheel:
    radius: 0.2
    mass: 1.4
    inertia:
    - 0.0159
    - 0.0315
    tire_width: 0.015
    tire_shape: cylinder
  front_wheel:
    radius: 0.65
    mass: 6.2
    inertia:
    - 0.8052
    - 1.6048
    tire_width: 0.015
    tire_shape: cylinder
  frame:
    mass: 5.3
    com:
    - 0.405
    - 1.003
    inertia:
    - 0.8634
    - 1.1809
    - 0.3194
    - -0.5136
  fork:
    mass: 4.2
    com:
    - 0.799
    - 1.208
    inertia:
    - 0.2669
    - 0.2408
    - 0.0329
    - 0.0187
  drive:
    kind: direct
    wheel: front
    crank_length: 0.13
    pedal_offset: 0.13
    crank_mass: 1.5
    crank_inertia: 0.0163
  brake_torque:
    front: 40.0
    rear: 0.0
  seat:
  - 0.62
  - 1.35
  grips:
  - 0.8
  - 0.25
  - 1.45
  frame_color:
  - 0.08
  - 0.2
  - 0.12
  - 1.0
terrain:
  kind: flat
  name: flat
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
  name: high_wheeler
  states:
  - pitch
  - pitch_rate
  - pitch_error
  - front_wheel_speed_error
  actions:
  - front_accel
  reward:
  - term: upright
  - term: inverse
    state: pitch_error
    weight: 0.05
    eps: 0.1
  horizon: 1000
  control_dt: 0.01
  episodes: 3
  initial:
    speed: 2.0
    speed_noise: 0.2
    roll_noise: 0.0
    roll_rate_noise: 0.1
  commands:
    pitch:
      kind: piecewise
      value: -0.15
      start: 4.0
      low: 0.0
      high: 0.0
      hold:
      - 10.0
      - 10.0
    front_wheel_speed:
      kind: piecewise
      value: 0.0
      start: 4.0
      low: 2.0
      high: 2.0
      hold:
      - 10.0
      - 10.0
  rider:
    seated: true
  termination:
    max_roll: 0.8
    max_pitch: 1.2
    ground_contact: true
  final_reward:
  - outcome: rear_up_s
    scale: 200.0
    cap: 3.5
  - outcome: after_landing_s
    scale: 200.0
    cap: 3.0
  phases:
  - name: ride
    search: false
    frozen:
    - zoo:balance_steer
    end:
      time: 1.0
  - name: stunt
    frozen:
    - zoo:balance_steer
    end:
      time: 3.0
  - name: ride_on
    frozen:
    - zoo:balance_steer
  success:
    at_least:
      rear_up_s: 3.0
      after_landing_s: 2.0
policy:
  family: linear
algo:
  name: cma
  _target_: bikestunts.framework.search.algorithms.CmaSearch
  _partial_: true
  pop_size: 16
  generations: 10
  sigma0: 0.5
  patience: null
  bounds: null
evaluator:
  _target_: bikestunts.framework.search.evaluators.ProcessEvaluator
  workers: 1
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
seed: 0
resume: false
validation:
  candidates: 2
  episodes: 6
