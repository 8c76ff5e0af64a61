# Linear feedback policy a = tanh(W obs + b); starts at W = 0, b = 0.
family: linear
