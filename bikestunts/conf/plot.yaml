# bikestunts-plot root=<study folder> [out=fig12.png] [tag=value/best] [spread=minmax] [x=generation] [title="..."]
# The options of bikestunts-plot; any other key is an error.
root: ???           # study folder holding <algo>/seed_<n>/ runs
out: fig12.png      # PNG to write
tag: value/best     # scalar tag: value/best, value/validation (the same episodes every generation), value/best_ever, value/mean, ...
spread: minmax      # shaded band across seeds: minmax or std
x: generation       # x axis: generation (a panel per algorithm), wall_time or sim_steps (all algorithms on one axis)
title: null         # figure title (quote it if it has spaces or commas: 'title="a, b"')
