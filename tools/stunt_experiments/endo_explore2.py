from endo_explore import *
print(run(1.0, 1.0, 1.0, dur=0.2, verbose=True))
print(run(1.0, 1.0, -1.0, dur=0.4, verbose=True))
