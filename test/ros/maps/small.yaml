# A map_server map file for map_file.test: 8 x 4 cells of 0.1 m, a wall along the top row,
# an unknown cell, the rest free.
image: small.pgm
resolution: 0.1
origin: [-0.4, -0.2, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
