# Flat run-up, then a 0.12 m step up at x = distance (figure 6).
kind: curb
name: curb
distance: 5.0
height: 0.12
