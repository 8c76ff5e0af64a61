# @package _global_
# High wheeler stunt (balance-driven, §6, figure 10): the rider stops the
# high wheeler to start a forward rotation (the small rear wheel lifts),
# holds the pitch on the big front wheel by changing the pedalling speed,
# then accelerates back into normal riding. One learned feedback policy on
# Table 3's states (β, β̇, Δβ, Δv_f) drives v̇_f throughout the stunt; the
# commands say what to do: pitch -0.15 rad and front wheel speed 0 (stop)
# until t = 4 s, then pitch 0 and 2 m/s (ride on); the learned policy
# (zoo:high_wheeler, CMA, linear) tracks neither exactly: it rides forward
# on the big wheel at 1.2-2.5 m/s, pitch -0.24 to -0.33 rad, and rides on
# at about 3 m/s (docs/stunts.md). The frozen road-bike
# balance_steer steers for lateral balance throughout (with no handlebar
# command it rides the high wheeler at 1.5-4 m/s, 10/10 episodes up 10 s;
# without steering the cycle falls sideways 2.4-3.7 s after the lift).
# Departures from the paper and why: docs/stunts.md, high wheeler.
# Table 4, high wheeler: task_base's torque limits.
defaults:
  - /task_base
  - override /bike: high_wheeler
  - override /terrain: flat

task:
  name: high_wheeler
  states: [pitch, pitch_rate, pitch_error, front_wheel_speed_error]
  actions: [front_accel]
  reward:
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.05, eps: 0.1}
  final_reward:             # paid once, at the episode's end
    - {outcome: rear_up_s, scale: 200.0, cap: 3.5}
    - {outcome: after_landing_s, scale: 200.0, cap: 3.0}
  phases:
    - name: ride            # seated riding at 2 m/s, the searched policy off
      search: false
      frozen: [zoo:balance_steer]
      end: {time: 1.0}
    - name: stunt           # the searched policy on front_accel: stop, lift,
      frozen: [zoo:balance_steer]   # hold the pitch, until the commands switch
      end: {time: 3.0}
    - name: ride_on         # the same policy, pitch 0 and 2 m/s commanded
      frozen: [zoo:balance_steer]
  horizon: 1000             # 10 s
  initial: {speed: 2.0, speed_noise: 0.2, roll_noise: 0.0, roll_rate_noise: 0.1}
  commands:                 # piecewise with low = high: one switch at 4 s
    pitch: {kind: piecewise, value: -0.15, start: 4.0, low: 0.0, high: 0.0, hold: [10.0, 10.0]}
    front_wheel_speed: {kind: piecewise, value: 0.0, start: 4.0, low: 2.0, high: 2.0, hold: [10.0, 10.0]}
  success:                  # rear wheel up 3 s, then down and upright to 10 s
    at_least: {rear_up_s: 3.0, after_landing_s: 2.0}
