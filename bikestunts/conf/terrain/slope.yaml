# Uniform incline; angle in degrees, > 0 downhill along +x (the endo's 2.5).
kind: slope
name: slope
angle: 2.5
