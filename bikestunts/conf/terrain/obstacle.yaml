# Bunny hop (figure 9): a clown-sized lying cylinder across the path.
kind: obstacle
name: obstacle
distance: 6.0
height: 0.3
shape: cylinder
length: 1.8
