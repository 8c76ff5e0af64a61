# The paper's stunt course (course=paper; framework/sim/terrain.py course):
# a flat run-up, a 0.12 m curb up onto a 12 m wide walk, 5 stairs of
# 0.15 m x 0.8 m down, then a field with a curvy route (drawn) to a goal
# disc. bikestunts-ride terrain=course rides it by hand.
kind: course
name: course
curb_x: 7.0           # the curb face
curb_height: 0.12
stairs_x: 26.0        # the first drop
step_count: 5
step_height: 0.15
step_depth: 0.8
width: 12.0          # the walk and the stairs (a gust pushes the bike ~2 m aside)
path: [[0, 0], [31, 0], [37, 1.5], [44, -1.0], [51, 1.0], [56, 0], [64, 0]]
goal: [64, 0]
goal_radius: 1.5
