# @package _global_
# The endo stunt (§6, Fig. 7): the higher endo lift of zoo:endo_lift_high
# (the rear tire thrown to about 0.5 m), then a feedback controller that
# balances the BMX on its front wheel on the 2.5° downhill. Departures
# from Table 3's endo (balance), docs/stunts.md (endo):
#   * a desired pitch of -0.58 rad: there the centre of mass is 4 cm behind
#     the front hub, and the braking that holds the pitch is the slope's
#     pull, so the speed holds (at -0.45 the braking stops the bike in 1 s);
#   * the front wheel's speed as a state, and the wheelie's lateral lever,
#     the torso's lean in the coronal plane, as a state, its rate and an
#     action: steering alone did not hold the roll on the front wheel;
#   * a roll term in the reward (the wheelie's): 10 a step upright.
#   bikestunts-train task=endo algo=cma
defaults:
  - /task/endo_balance

task:
  name: endo
  states: [handlebar, roll, roll_rate, pitch, pitch_rate, pitch_error, front_wheel_speed, torso_coronal, torso_coronal_rate]
  actions: [steer_rate, front_brake, torso_coronal_rate]
  reward:   # eq. 3 while on the front wheel, the pitch and roll regularizers
    - {term: upright}
    - {term: inverse, state: pitch_error, weight: 0.5, eps: 0.1}
    - {term: inverse, state: roll, weight: 1.0, eps: 0.1}
  commands:
    pitch: {kind: constant, value: -0.58}
  phases:
    - {replay: zoo:endo_lift_high, until: lift}
    - name: balance     # the pelvis stays where the lift left it
      end: {signal: rear_tire_height, below: 0.02, time: 10.0}
