# Also loaded, as a set that switches planners keeps both: move_base_params.yaml selects DWA,
# so these are not used.
TrajectoryPlannerROS:
  max_vel_x: 0.45
  min_vel_x: 0.1
  max_vel_theta: 1.0
  min_in_place_vel_theta: 0.4
  acc_lim_x: 2.5
  acc_lim_theta: 3.2
  xy_goal_tolerance: 0.10
  yaw_goal_tolerance: 0.05
  holonomic_robot: false
  meter_scoring: true
  sim_time: 1.0
