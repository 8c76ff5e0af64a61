# Three different stunts chained on the BMX (beyond the paper, issue 14):
# a bunny hop over a lying 0.3 m obstacle, an endo lift, a curb lift onto
# a 0.12 m curb, the zoo's balance_steer riding between them and setting
# the next stunt's speed. bikestunts-course course=chain_bmx seeds=20.
name: chain_bmx
bike: bmx
terrain:
  kind: course
  obstacle_x: 10.0        # the bunny hop's obstacle
  obstacle_height: 0.3
  curb_x: 42.0           # the curb lift's curb
  curb_height: 0.12
  stairs_x: 80.0
  step_count: 0          # no stairs
  width: 20.0           # the walk: a wide plaza (after the curb lift some riders veer 10 m aside)
  path: [[0, 0], [72, 0]]
  goal: [70, 0]
  goal_radius: 1.5
speed: 4.0               # the bunny hop's speed
events:
  - {x: 1.0, stunt: bunny_hop}       # armed; it hops 0.5 s before the obstacle
  - {x: 16.0, speed: 3.0}            # the endo lift's speed (2.5-3.5 m/s)
  - {x: 21.0, stunt: endo_lift}
  - {x: 30.0, speed: 3.0}            # the curb lift's
  - {x: 31.0, stunt: curb_bmx}       # armed; it lifts 1.2 m before the curb
stills: [8.0, 9.45, 25.2, 41.0, 42.4, 58.0]   # the approach, over the obstacle, the endo, the front then the rear wheel onto the curb, riding on
lookahead_m: 5.0
steer_gain: 0.25
time_limit_s: 50.0
gust_jitter_m: 0.0
