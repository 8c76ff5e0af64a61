# bikestunts-course [course=paper] [seed=0] [seeds=null] [video=null] [strip=null]
# The options of bikestunts-course; any other key is an error.
course: paper     # a conf/course config: paper (the paper's video: curb, gust, stairs, a curvy path to a goal)
seed: 0           # draws the start (speed, lean), the gust's side and place
seeds: null       # N: run seeds 0..N-1 (no video) and print the share that reached the goal without a fall
video: null       # an MP4 of the run (the follow camera)
strip: null       # a PNG strip of stills where the bike passes the course's `stills` x positions
