# Malformed on purpose (map_file.test): free_thresh above occupied_thresh.
image: small.pgm
resolution: 0.1
origin: [-0.4, -0.2, 0.0]
occupied_thresh: 0.3
free_thresh: 0.6
