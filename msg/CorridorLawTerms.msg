# The corridor law's terms on one scan, as the server computed them (~corridor_law_terms,
# doc/server.md, "Live tuning"): one message per scan the law acts on, stamped with the scan's
# stamp, in its frame (the laser's). They add up as
#   error = heading + centering + z_rot_clockwise + z_rot_counterclockwise
#   angular = proportional + derivative, proportional = kp error, derivative = -kd (error - prev_error)
# (centering mode: angular limited to max_angular_velocity, `saturated` when it was).
Header header
string mode                     # centering | report
bool valid                      # false: the scan had no usable return; the robot is stopped
float64 goal_angle              # rad, the goal's bearing (report mode: the farthest reading's)
bool goal_clear                 # centering mode: the robot can drive straight to it
float64 heading                 # the goal's part of the error (report: goal_angle; centering:
                                #   heading_gain x goal_angle clipped to max_goal_angle)
float64 centering               # centering mode, between walls: centering_gain x the offset share
float64 z_rot_clockwise         # rad/s: the left half's closest point on the collision path (<= 0)
float64 z_rot_counterclockwise  # rad/s: the right half's closest point on the collision path (>= 0)
float64 error
float64 prev_error              # the error the derivative is taken against
float64 proportional            # rad/s
float64 derivative              # rad/s
bool saturated
float64 left                    # m, lateral distance to the left wall (centering mode; inf: none)
float64 right                   # m, to the right wall
float64 linear                  # m/s, the command sent on cmd_vel (v)
float64 angular                 # rad/s (w)
