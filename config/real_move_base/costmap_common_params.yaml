# The real move_base's costmaps, what both share (simulation.launch nav:=real loads this file
# into global_costmap/ and local_costmap/). Numbers from config/move_base_lite.yaml, whose
# costmap this reproduces; names are costmap_2d's (navigation 1.17).

robot_radius: 0.27            # move_base_lite's robot_radius: Tiago's base, the simulator's disc
footprint_padding: 0.0        # move_base_lite pads nothing (costmap_2d's default is 0.01)

# The laser layer. Its scan must be the self-filtered one (the launch file remaps scan to
# scan_filtered): on the raw scan the chassis returns, 0.23-0.27 m from the laser, are marked
# and inflated over the robot, and every goal aborts "Failed to find a valid control".
obstacle_layer:
  observation_sources: scan
  scan:
    topic: scan
    data_type: LaserScan
    marking: true
    clearing: true
    inf_is_valid: true        # REP 117's +inf (nothing in range) clears, as in move_base_lite;
                              #   the filter's NaN (the body) says nothing and is skipped
    obstacle_range: 2.5       # m, move_base_lite's obstacle_range
    raytrace_range: 3.0       # m, move_base_lite's raytrace_range
  track_unknown_space: false  # move_base_lite counts unknown cells as free
  footprint_clearing_enabled: true  # move_base_lite clears the robot's disc too

inflation_layer:
  inflation_radius: 0.55      # m, move_base_lite's: the radius plus a 0.28 m margin
  cost_scaling_factor: 5.0    # 1/m, move_base_lite's cost_scaling_factor
