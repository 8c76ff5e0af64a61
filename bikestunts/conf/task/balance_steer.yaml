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
  # Success: upright for the whole horizon, a mean |handlebar error| of at
  # most 0.06 rad, and tracking: that error at most 0.75 of the mean
  # |commanded angle|. A rider that balances but ignores the commands has a
  # ratio of about 1.0 (0.9998-1.024 on 100 episodes; the mean error alone
  # let it pass 19 of them); the trained default policy has 0.11-0.62.
  success:
    max_mean_abs: {handlebar_error: 0.06}
    tracking: {handlebar: 0.75}
