from hop_diag3 import *
print(run(0.7, True, verbose=True))
