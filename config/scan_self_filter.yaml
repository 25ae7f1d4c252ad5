# Parameters of `scan_self_filter` (private, ~name), with their defaults. The node's code has
# the same defaults. It reads `scan` and publishes `scan_filtered`: every return within
# `radius` of the robot's centre replaced by NaN (REP 117: no valid measurement), the rest as is.

radius: 0.32                  # m from the origin of base_frame: move_base_lite's rule inside its
                              #   costmap (robot_radius 0.27 plus one 0.05 m map cell); the
                              #   simulated chassis returns lie within 0.21 m of the centre
                              #   (laser_model gazebo) or 0.27 m (realistic)
base_frame: base_footprint    # the robot's centre (move_base_lite's robot_base_frame)
