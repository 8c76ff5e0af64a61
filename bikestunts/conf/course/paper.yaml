# The paper's video (§8, "Ride it yourself"): a flat run-up, a 0.12 m curb,
# a crosswind gust, a flight of 0.15 m x 0.8 m stairs, and a curvy path to
# a goal marker; the road bike throughout (the zoo's curb lift and stairs
# policies were learned on it). bikestunts-course course=paper seed=N.
name: paper
bike: road
terrain:
  kind: course
  curb_x: 7.0           # the curb face
  curb_height: 0.12
  stairs_x: 26.0        # the first drop
  step_count: 5
  step_height: 0.15
  step_depth: 0.8
  width: 12.0          # the walk and the stairs (a gust pushes the bike ~2 m aside)
  path: [[0, 0], [31, 0], [37, 1.5], [44, -1.0], [51, 1.0], [56, 0], [64, 0]]
  goal: [64, 0]
  goal_radius: 1.5
speed: 3.0              # the curb lift's speeds (2.5-3.5 m/s)
events:
  - {x: 1.0, stunt: curb}            # armed; it lifts 1.2 m before the curb
  - {x: 16.0, gust: 1.0}             # 120 N for 1 s, the seed picks the side
  - {x: 21.0, speed: 4.0, balance: zoo:stairs}
  - {x: 33.0, balance: zoo:balance_steer}
stills: [5.6, 6.85, 16.5, 27.5, 40.0, 61.0]
lookahead_m: 5.0          # pure pursuit: a 5 m look-ahead, handlebar = 0.25 x heading error
steer_gain: 0.25
time_limit_s: 60.0
gust_jitter_m: 2.0
