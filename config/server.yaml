# Parameters of the mission `server` (private, ~name), with their defaults. The report's
# numbers are the defaults; the code has the same ones.
# Live (dynamic_reconfigure at /server, doc/server.md "Live tuning"): the corridor law's and the
# detector's parameters below, except ignored_beams, laser_offset, side_sector_*, the end of
# the corridor's corridor_* and detection_scans; a law change takes effect at the next scan, a
# detector change at the next detection. The others are read once, at start.

# --- corridor control law (report, 1.4) ---
control_law_mode: centering  # centering (default) | report (the report's law exactly)
linear_velocity: 0.1         # m/s, constant (report)
kp: 1.0                      # report
kd: 0.66                     # report
ignored_beams: 20            # at each end of the scan: they see the chassis (report)
collision_x: 0.7             # m: a closest point with |x| < collision_x and
collision_y: 0.2             # m:   |y| < collision_y is on the collision path (report)
avoidance_gain: 1.0          # rad/s * m: such a point turns the robot by gain / distance
# centering mode only
centering_gain: 0.8          # rad/s at a wall: times the offset from the corridor's middle as a
                             #   share of its half-width, (left - right) / (left + right)
heading_gain: 1.0            # rad/s per rad of the (clipped) goal angle
path_length: 1.2             # m: the goal is the bearing nearest the farthest reading's along
                             #   which the robot could drive straight this far without meeting
                             #   a return (none such: the farthest reading's, as in the report)
path_half_width: 0.3         # m: the half-width of that straight path (robot radius 0.27 + margin)
laser_offset: 0.202          # m: the laser ahead of the robot's centre (base_link): the paths
                             #   start at the centre, which the robot turns about
max_goal_angle: 0.6          # rad: the goal angle is clipped to this
max_angular_velocity: 1.0    # rad/s
side_sector_min: 1.0         # rad: side walls are looked for at bearings between these,
side_sector_max: 1.8         #   on either side
# end of the corridor, from the laser alone
corridor_max_width: 2.0      # m: side walls nearer than this in sum (the corridor's measured
                             #   width, whatever the robot's offset): in the corridor; the
                             #   law centres only there
corridor_far: 1.0            # m: then both farther than this: the end (at least
                             #   corridor_max_width / 2: no pose inside a corridor passes this)
corridor_enter_scans: 30     # scans in a row between two walls: in the corridor (more than
                             #   the posts of a doorway take to pass at 0.1 m/s)
corridor_exit_scans: 3       # scans in a row with both walls far after that: the end
corridor_exit_width: 2.5     # m: or both sides farther than this in sum (a robot turned at the
                             #   mouth keeps the entry wall's corner in view on one side),
corridor_exit_wide_scans: 15 #   for this many scans in a row: the end too (an angled robot
                             #   measures a wide corridor that wide up to 10 cm before its end)

# --- table detection (report, 1.3) ---
detector_mode: circle_fit    # circle_fit (default) | report (DBSCAN, variance, centroid, as the
                             #   report says) | seed_code (as the seed's server code runs: the
                             #   middle third of the beams, variances near the smallest one)
detection_scans: 100         # scans at standstill, averaged beam by beam (10 s at 10 Hz; 5 scans
                             #   leave 0.6 % of the tables in view of generated worlds > 2 cm off,
                             #   20 put them within 3 mm, 100 within 1.4 mm)
# report mode
eps: 0.5                     # m, DBSCAN neighbourhood (report)
min_points: 1                # DBSCAN core size; 1 links any two points closer than eps
variance_threshold: 0.012    # m^2 (report)
# seed_code mode (eps as above)
seed_variance_margin: 0.012  # m^2: clusters whose variance is this close to the scan's smallest
                             #   one (and above 0) are tables, as the seed's code decides
# circle-fit mode
jump_distance: 0.1           # m: neighbouring returns farther apart than this, and
jump_ratio: 4.0              #   than this many beam spacings at their range, split a segment
                             #   (at most 0.139 m within 6 m: a table 0.15 m from a wall is cut off it)
min_segment_points: 6        # fewer returns in a segment are too few to fit a circle to
min_table_radius: 0.10       # m: the tables' radii lie in [min_table_radius, max_table_radius]
max_table_radius: 0.40       # m
table_radius: 0.0            # m, a known radius instead of the range (0: none); the centre is
                             #   then refitted at that radius
radius_tolerance: 0.02       # m: a free fit this far outside the range (or off table_radius) counts
max_residual: 0.003          # m, RMS of the circle fit (about 2.5 x the laser's range noise /
                             #   sqrt(detection_scans): raise it with fewer scans or more noise)
min_arc_angle: 0.3           # rad: the arc seen, from its first to its last return, at the centre
corner_ratio: 0.9            # the circle's RMS must be below this x that of the best fit by one
                             #   or two lines (a box's or a wall end's corner)
max_detection_range: 6.0     # m
# results and pictures
result_frame: base_link      # base_link (the report's robot frame) or map (through tf)
global_frame: map            # Pose_B's frame
# plot_path: $ROS_HOME/assignment1_clusters.png by default
plot_view: map               # map: in global_frame over the occupancy map (the `map` topic), with
                             #   the path, the robot, Pose_B, the tables, axes and a legend;
                             #   robot: the report's square view in the laser's frame
base_frame: base_link        # the robot's frame: its path and disc in the map view, the robot
                             #   view's label coordinates
plot_width: 1000             # px, the map view's width (its height follows, metres-true)
plot_margin: 1.0             # m of the map view around the path, Pose_B, the robot and the tables
plot_map_context: 3.0        # m: the map's known area this far beyond them is shown too
plot_path_spacing: 0.05      # m between two poses of the path kept for the map view
plot_size: 500               # px, the robot view (report)
plot_range: 6.0              # m from the laser to the robot view's top edge (the laser sits at 70 %
                             #   of its height: 2.6 m behind it, 4.3 m to each side)
plot_robot_radius: 0.27      # m, the robot's disc in the picture
plot_table_radius: 0.1831    # m, the picture's circle and the marker of a table with no fitted
                             #   radius (report mode): the report's tables

# --- limits ---
scan_timeout: 2.0            # s without a scan: abort
move_base_timeout: 10.0      # s to wait for the move_base action server
corridor_time_limit: 200.0   # s for the corridor stage
navigation_time_limit: 300.0 # s for move_base to reach Pose_B
detection_time_limit: 20.0   # s for the detection
progress_period: 1.0         # s between "Distance to Pose_B" lines (at least 1)
corridor_progress_period: 5.0  # s between "In the corridor: N m driven in T s" lines; 0: none
move_base_lost_patience: 1.0 # s without a move_base action server while it drives: stop, abort
time_jump_tolerance: 0.5     # s: sim time going back by more than this (a simulator
                             #   restart) aborts the goal
clock_stall_timeout: 5.0     # wall s of sim time standing still during a goal (a dead or hung
                             #   simulator): stop the robot, abort; 0: never
feedback_grace: 0.2          # wall s from the last feedback line to the result: clients drop
                             #   feedback that arrives after the result
action_name: info            # where the Info action is served (the seed's client looks for
                             #   `info`); its goal's pose_B_yaw is in degrees, motion_control_law
                             #   0 or 1; result_frame, cluster_image, tables_topic are set beside it
move_base_action: move_base  # the move_base action Pose_B is sent to
plan_topic: move_base/plan move_base/NavfnROS/plan move_base/GlobalPlanner/plan
                             # move_base's global plan (nav_msgs/Path), for "Distance to Pose_B"
                             #   along it, on whichever of these topics (space-separated) the
                             #   running move_base publishes: move_base_lite's ~plan, the real
                             #   one's navfn or global_planner plan; "": none (the straight line)
lockstep: auto               # take part in the simulator's lockstep (doc/lockstep.md): true,
                             #   false, or auto: when the simulator runs in lockstep
lockstep_period: 0.25        # sim s between its turns while a goal runs, besides one per scan in
                             #   the corridor and at detection, and one at move_base's result;
                             #   also the wall s a turn waits for move_base's action server to
                             #   connect, while the mission waits for it
