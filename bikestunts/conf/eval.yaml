# bikestunts-eval policy=<file> [episodes=100] [seed=0] [workers=N] [config=<run.yaml>] [record=<file.npz>] [run-config overrides ...]
# The options of bikestunts-eval; every other key=value changes the run's
# config (run.yaml): group=name for bike, terrain, rider, sim, evaluator;
# a.b=value for a value (e.g. task.horizon=2000).
policy: ???       # the policy file bikestunts-train wrote (…/best.policy)
episodes: 100     # episodes, each from a fresh initial state
seed: 0           # draws the initial states (apart from training's seeds)
workers: null     # processes of evaluator=process (null: all cores; 1: this process)
config: null      # the run's config (null: the run.yaml beside the policy)
record: null      # path of an .npz of every episode's trajectory (docs/recording.md)
