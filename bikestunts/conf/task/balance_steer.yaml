# @package _global_
# Balance and steering on flat ground (Table 3, balance-driven): follow a
# random handlebar-angle schedule without falling. The default task.
defaults:
  - override /bike: road
  - override /terrain: flat

rider:
  torque_limits:   # Table 4, balance and steering (flat) (N m)
    wrist: 50.0
    elbow: 150.0
    scapula: 200.0
    shoulder: 550.0
    pelvis: 2000.0
    hip: 500.0
    knee: 500.0
    ankle: 500.0

task:
  name: balance_steer
  states: [handlebar, handlebar_error, roll, roll_rate]
  actions: [steer_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: handlebar_error, weight: 0.2, eps: 0.05}
  horizon: 1000          # control steps of 0.01 s
  control_dt: 0.01
  episodes: 1            # K initial states per evaluation (new ones every generation)
  initial: {speed: 4.0, speed_noise: 0.5, roll_noise: 0.03, roll_rate_noise: 0.3}
  commands:
    handlebar: {kind: piecewise, value: 0.0, low: -0.2, high: 0.2, hold: [2.0, 4.0], start: 1.0}
  rider: {seated: true}
  termination: {max_roll: 0.8, max_pitch: 1.2, ground_contact: true}
  # Success: upright for the whole horizon and a mean |handlebar error| well
  # below the 0.1 rad of a policy that ignores the commands.
  success: {max_mean_abs: {handlebar_error: 0.06}}
