# @package _global_
# Balance and steering on flat ground (Table 3, balance-driven): follow a
# random handlebar-angle schedule without falling. The default task.
# Table 4, balance and steering (flat): task_base's torque limits.
defaults:
  - /task_base
  - override /bike: road
  - override /terrain: flat

task:
  name: balance_steer
  states: [handlebar, handlebar_error, roll, roll_rate]
  actions: [steer_rate]
  reward:
    - {term: upright}
    - {term: inverse, state: handlebar_error, weight: 0.2, eps: 0.05}
  episodes: 1            # K initial states per evaluation (new ones every generation)
  initial: {speed: 4.0, speed_noise: 0.5, roll_noise: 0.03, roll_rate_noise: 0.3}
  commands:
    handlebar: {kind: piecewise, value: 0.0, low: -0.2, high: 0.2, hold: [2.0, 4.0], start: 1.0}
  # Success: upright for the whole horizon and a mean |handlebar error| well
  # below the 0.1 rad of a policy that ignores the commands.
  success: {max_mean_abs: {handlebar_error: 0.06}}
