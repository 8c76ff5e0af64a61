# bikestunts-robustness policy=<file or zoo:name> [episodes=20] [seed=1] [iterations=6] [keep=0.9] [groups=[...]] [workers=N] [out=<file.json>] [run-config overrides ...]
# The options of bikestunts-robustness; every other key=value changes the
# run's config (run.yaml), as for bikestunts-eval.
policy: ???       # the policy file (…/best.policy) or zoo:<task>
episodes: 20      # episodes per torque setting, the same initial states at every setting
seed: 1           # draws the initial states (bikestunts-eval's seeds; not training's)
iterations: 6     # bisection steps per joint group (resolution: limit / 2^iterations)
keep: 0.9         # a setting works while its success rate is at least keep x the rate at the learning limits
groups: null      # joint groups to lower one by one (null: all eight of Table 4)
workers: null     # processes of evaluator=process (null: all cores; 1: this process)
config: null      # the run's config (null: the run.yaml beside the policy)
out: null         # also write the result as JSON to this file
