# DWA, the local planner (simulation.launch nav:=real loads this into move_base's namespace).
# Limits and tolerances from config/move_base_lite.yaml; everything not set is DWA's default.
DWAPlannerROS:
  # velocity and acceleration limits (Tiago's navigation configuration, as move_base_lite)
  max_vel_trans: 0.55         # m/s, move_base_lite's max_vel_x
  min_vel_trans: 0.05         # m/s, move_base_lite's min_vel_x while following a path
  max_vel_x: 0.55             # m/s
  min_vel_x: 0.0              # m/s: never backwards (move_base_lite never reverses)
  max_vel_y: 0.0              # a differential drive
  min_vel_y: 0.0
  max_vel_theta: 1.0          # rad/s, move_base_lite's
  min_vel_theta: 0.2          # rad/s, move_base_lite's min_in_place_vel_theta; one of the four
                              #   settings the server needed against move_base 1.17.3 on the
                              #   default world (DWA's default is 0.4)
  acc_lim_x: 1.0              # m/s^2, move_base_lite's
  acc_lim_y: 0.0
  acc_lim_trans: 1.0          # m/s^2, move_base_lite's acc_lim_x
  acc_lim_theta: 2.0          # rad/s^2, move_base_lite's

  # trajectory sampling and scoring: with DWA's defaults (vx_samples 3, vth_samples 20, biases
  # 32/24, occdist_scale 0.01) the robot turned in place at the partition's south end until the
  # server's limit; these made the default mission succeed against move_base 1.17.3
  vx_samples: 10              # DWA's default 3
  vth_samples: 20             # DWA's default, written out
  path_distance_bias: 32.0    # DWA's default, written out
  goal_distance_bias: 20.0    # DWA's default 24
  occdist_scale: 0.02         # DWA's default 0.01

  # goal tolerances: base_local_planner's defaults, as move_base_lite's
  xy_goal_tolerance: 0.10     # m
  yaw_goal_tolerance: 0.05    # rad
  # trans_stopped_vel / theta_stopped_vel stay DWA's 0.1: move_base_lite's "stopped" thresholds
  # (0.01 m/s, 0.02 rad/s) are its own, not move_base's.
