# bikestunts-play controller=<name> bike=<name> [video=<file.mp4>] [still=<file.png>] ...
# Rides one episode with a hand-written controller and prints a JSON summary.
# With policy=<file> (a trained policy, not a key of this config) it rides
# the policy's task instead; seed, video, still and video_* still apply.
defaults:
  - bike: road
  - terrain: flat
  - rider: adult
  - controller: balance_pd
  - sim: default
  - _self_

seed: 0               # initial state of a policy's episode
duration: 30.0        # s of simulated time
speed: 4.0           # initial (and balance_pd target) forward speed, m/s
kick_roll_rate: 0.2   # initial roll rate, rad/s (a push to recover from)
control_dt: 0.01      # s, the paper's control period
fall_roll: 0.8        # rad: beyond this lean the ride has failed
video: null           # path of an MP4 to render (headless, follow camera)
still: null           # path of a PNG of the last frame (follow camera)
record: null          # policy rides: path of an .npz of the trajectory (docs/recording.md)
video_fps: 30
video_width: 640
video_height: 480
