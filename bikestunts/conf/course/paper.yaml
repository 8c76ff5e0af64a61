# The paper's video (§8, "Ride it yourself"): a flat run-up, a 0.12 m curb,
# a crosswind gust, a flight of 0.15 m x 0.8 m stairs, and a curvy path to
# a goal marker; the road bike throughout (the zoo's curb lift and stairs
# policies were learned on it). bikestunts-course course=paper seed=N.
name: paper
bike: road
terrain: course         # conf/terrain/course.yaml: the run-up, curb, walk, stairs, route and goal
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
