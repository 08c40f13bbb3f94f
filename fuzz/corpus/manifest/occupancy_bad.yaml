image: w.pgm
resolution: 0
origin: [0, 0]
negate: 2
mode: fancy
free_thresh: 0.9
