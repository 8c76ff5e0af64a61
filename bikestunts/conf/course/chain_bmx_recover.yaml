# course=chain_bmx with the endo lift's learned recovery controller
# (conf/task/endo_lift_recover.yaml) in place of the endo lift's own last
# phase, which rides on with the road bike's balance_steer. Everything else
# as chain_bmx; docs/interactive.md compares the two.
name: chain_bmx_recover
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
  - {x: 21.0, stunt: endo_lift_recover}   # the endo lift, then its learned recovery
  - {x: 30.0, speed: 3.0}            # the curb lift's
  - {x: 31.0, stunt: curb_bmx}       # armed; it lifts 1.2 m before the curb
stills: [8.0, 9.45, 25.2, 41.0, 42.4, 58.0]   # the approach, over the obstacle, the endo, the front then the rear wheel onto the curb, riding on
lookahead_m: 5.0
steer_gain: 0.25
time_limit_s: 50.0
gust_jitter_m: 0.0
