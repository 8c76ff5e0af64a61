# bikestunts-bench [steps=20000] [rider_steps=2000] [sections=[bicycles,rider,rollout]] [out=docs/performance.md] ...
# The options of bikestunts-bench (simulation speed, written into
# docs/performance.md); any other key is an error.
steps: 20000              # timed steps per bike
segment: 1000             # steps between resets to the rolling start
speed: 4.0                # m/s
repeats: 3                # timed runs per bike; the median is reported
bikes: null               # bike config names, e.g. [road,bmx] (null: all in conf/bike)
rider_steps: 2000         # timed control steps per bike with a rider (0: skip the rider section)
rider_segment: 100        # control steps between resets to the rolling start
rollout_steps: 1000       # episode length of the framework vs bare loop section (0: skip it)
rollout_seeds: 3          # episodes (seeds 0..n-1) per repeat
rollout_check: 300        # control steps over which the two loops must follow the same trajectory
batch_candidates: 16      # candidates of the mujoco.batch vs process pool generation (0: skip it)
batch_steps: 300          # control steps of each candidate episode
batch_workers: 2          # threads (batch) and processes (pool)
sections: [bicycles, rider, rollout]  # sections to run and rewrite
baseline: null            # a git ref (e.g. a commit) to time this code against, interleaved (section bench:baseline)
baseline_rounds: 20       # timed segments per case and version in the baseline comparison
out: null                 # markdown file whose bench sections are rewritten (null: the repo's docs/performance.md)
