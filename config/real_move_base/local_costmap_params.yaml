# The local costmap: DWA's view, a window that rolls with the robot in odom.
local_costmap:
  global_frame: odom          # smooth for the controller; the global costmap is in map
  robot_base_frame: base_footprint  # move_base_lite's robot_base_frame
  update_frequency: 10.0      # Hz: every scan (the laser's 10 Hz), as move_base_lite
  publish_frequency: 2.0      # Hz, for RViz
  transform_tolerance: 0.5    # s, as the global costmap's
  rolling_window: true
  width: 4.0                  # m: 2 m each way, well past a DWA roll-out (sim_time 1.7 s at
  height: 4.0                 #   0.55 m/s is under 1 m); the global costmap sees the rest
  resolution: 0.05            # m, the simulator's map_resolution
  plugins:
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
