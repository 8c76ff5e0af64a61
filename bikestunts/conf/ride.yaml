# bikestunts-ride [bike=road] [terrain=flat] [seed=0] [duration=null] [realtime=true] [log=null]
# The options of bikestunts-ride; any other key is an error.
bike: road        # a conf/bike config: road, bmx, high_wheeler (zoo stunts of that cycle are offered)
terrain: flat     # a conf/terrain config: flat, curb, obstacle, slope, stairs, bumpy
seed: 0           # draws the start (speed, lean), as the balance task does
duration: null    # s of simulated time, then close (null: until the window closes)
realtime: true    # pace the simulation to the wall clock (false: as fast as it runs)
log: null         # write every key event and the final state to this JSON file
