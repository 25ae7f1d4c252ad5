# The reference environment of the mission (the robotics_library Gazebo world), map frame:
# the robot starts at the origin, x along the corridor. Metres, radians.
name: robotics_library

walls:  # centre lines of 0.15 m thick, 2.5 m high boxes
  - {from: [0.79, 0.52], to: [0.79, 1.72]}      # 1  start room
  - {from: [0.86, 1.70], to: [-0.93, 1.66]}     # 2
  - {from: [-0.83, 1.73], to: [-0.77, -1.95]}   # 3
  - {from: [-0.87, -1.88], to: [0.91, -1.88]}   # 4
  - {from: [0.83, -1.91], to: [0.81, -0.55]}    # 5
  - {from: [0.74, -0.63], to: [6.38, -0.58]}    # 6  corridor, right side
  - {from: [6.29, -0.52], to: [6.39, -4.91]}    # 7  main room
  - {from: [6.31, -4.92], to: [14.06, -4.92]}   # 8
  - {from: [13.99, -5.00], to: [13.99, 0.25]}   # 9
  - {from: [14.02, 0.11], to: [13.40, 1.20]}    # 10
  - {from: [13.44, 1.06], to: [13.44, 2.26]}    # 11
  - {from: [13.51, 2.18], to: [10.01, 2.18]}    # 12
  - {from: [10.09, 2.26], to: [10.09, 1.31]}    # 13
  - {from: [10.16, 1.38], to: [5.91, 1.38]}     # 14
  - {from: [6.00, 1.40], to: [5.55, 0.62]}      # 15
  - {from: [5.64, 0.65], to: [0.71, 0.59]}      # 16 corridor, left side
  - {from: [9.69, 0.00], to: [9.69, -3.50]}     # 17 partition

boxes:
  - {center: [9.66, 0.61], size: [0.9, 0.4], height: 0.8}     # low bookshelf
  # the desk (1.4 x 0.7 at (9.16, -1.58)): the laser plane passes under its top and sees
  # only its four legs
  - {center: [8.485, -1.255], size: [0.05, 0.05], height: 0.75}
  - {center: [9.835, -1.255], size: [0.05, 0.05], height: 0.75}
  - {center: [8.485, -1.905], size: [0.05, 0.05], height: 0.75}
  - {center: [9.835, -1.905], size: [0.05, 0.05], height: 0.75}
  - {center: [7.82, -4.67], size: [1.8, 0.4], height: 2.0}    # tall bookshelf A
  - {center: [10.50, -4.67], size: [1.8, 0.4], height: 2.0}   # tall bookshelf B
  - {center: [13.73, -3.50], size: [0.4, 1.8], height: 2.0}   # tall bookshelf C
  - {center: [11.70, 1.93], size: [1.8, 0.4], height: 2.0}    # tall bookshelf D

cylinders:  # the tables to detect; not on /map, as in the original map
  - {center: [11.455, -3.794], radius: 0.1831}
  - {center: [12.740, -2.717], radius: 0.1831}
  - {center: [12.391, -0.607], radius: 0.1831}
  - {center: [10.736, -1.665], radius: 0.1831}

robot:
  start: [0.0, 0.0, 0.0]
