from curb_script import *
print(run(0.6, -0.6, 0.35, 1.0, verbose=True))
