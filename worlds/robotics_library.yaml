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

boxes:  # the furniture as the laser plane (0.095 m) meets it, from the course's world file with
        # its <state> applied and the AWS meshes cut at that plane; not on /map: the course's map
        # (made by SLAM) holds the walls only, and move_base sees the furniture by laser
  - {center: [9.658, 0.609], size: [0.856, 0.867], yaw: 0.0, height: 0.758, in_map: false}      # low bookshelf
  - {center: [7.819, -4.666], size: [2.668, 0.333], yaw: -0.0052, height: 2.041, in_map: false} # tall bookshelf A
  - {center: [10.499, -4.666], size: [2.668, 0.333], yaw: -0.0052, height: 2.041, in_map: false} # tall bookshelf B
  - {center: [13.729, -3.497], size: [2.668, 0.333], yaw: 1.5861, height: 2.041, in_map: false} # tall bookshelf C
  - {center: [11.700, 1.933], size: [2.668, 0.333], yaw: -3.1383, height: 2.041, in_map: false} # tall bookshelf D
  # the desk (DeskA_01 at scale 0.8), its long side along map y, west of the partition: at the
  # laser plane two end panels and two thin long panels
  - {center: [9.166, -0.231], size: [0.062, 0.606], yaw: -1.5769, height: 0.832, in_map: false} # end panel
  - {center: [8.974, -1.590], size: [2.696, 0.010], yaw: -1.5769, height: 0.832, in_map: false} # long panel
  - {center: [9.350, -1.593], size: [2.696, 0.010], yaw: -1.5769, height: 0.832, in_map: false} # long panel
  - {center: [9.149, -2.957], size: [0.062, 0.606], yaw: -1.5769, height: 0.832, in_map: false} # end panel
cylinders:  # the tables to detect; not on /map, as in the original map
  - {center: [11.455, -3.794], radius: 0.1831}
  - {center: [12.740, -2.717], radius: 0.1831}
  - {center: [12.391, -0.607], radius: 0.1831}
  - {center: [10.736, -1.665], radius: 0.1831}

robot:
  start: [0.0, 0.0, 0.0]
