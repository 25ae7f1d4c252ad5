# Parameters of the `simulator` node (private, ~name), with their defaults. The node's code
# has the same defaults; this file is the one place they are documented.

world: robotics_library     # a name in worlds/ or a path to a world file
real_time_factor: 1.0       # 1 real time, N N times faster, 0 as fast as the machine allows
physics_rate: 100.0         # Hz of sim time; /clock ticks at this rate
odom_rate: 50.0             # Hz of sim time for /odom, /base_pose_ground_truth and tf
seed: 1                     # laser noise: each sweep's noise is drawn from (seed, its start time)

# lockstep (doc/lockstep.md): sim time advances only when every participant has done its turn
lockstep: false             # true: the protocol on lockstep/tick and lockstep/report
lockstep_timeout: 2.0       # wall s a participant may hold sim time up before it is dropped
lockstep_idle_rtf: 1.0      # while no participant asks for time, sim time runs at this real-time
                            #   factor, so that nodes taking no part (a user's server, the seed's)
                            #   see it advance; 0: it stands still (mission.launch: every node that
                            #   acts takes part)
lockstep_wait_for: ""       # space-separated node names: sim time stands still until they joined

# start_x, start_y, start_yaw: override the world file's start pose when set (m, m, rad)

# robot base (Tiago's PMB2)
robot_radius: 0.27          # m, the disc that collides
base_link_height: 0.0985    # m, base_footprint -> base_link
cmd_vel_timeout: 0.5        # s of sim time without cmd_vel before the base stops
contact_skin: 0.001         # m: a blocked motion stops this far short of contact
contact_clearance: 0.01     # m: a contact ends (and the next counts anew) this far from everything
max_vel_x: 1.0              # m/s
min_vel_x: -0.5             # m/s (reverse)
max_vel_theta: 1.5          # rad/s
acc_lim_x: 2.5              # m/s^2, the base's own limit (controllers ask for less)
acc_lim_theta: 3.2          # rad/s^2

# odometry
odom_drift_linear: 0.0      # relative error of the distance odometry reports (0.01 = 1 %)
odom_drift_angular: 0.0     # relative error of the rotation it reports
odom_variance_xy: 1.0e-4    # m^2, on the pose and twist covariance diagonals
odom_variance_yaw: 1.0e-3   # rad^2

# base laser (SICK TiM571)
laser_beams: 666            # beams per scan, angle_min to angle_max
laser_angle_min: -1.9199    # rad
laser_angle_max: 1.9199     # rad
laser_range_min: 0.05       # m
laser_range_max: 25.0       # m
laser_rate: 10.0            # Hz of sim time
laser_x: 0.202              # m ahead of base_link
laser_y: 0.0                # m to its left
laser_height: 0.095         # m above the floor
laser_model: gazebo         # gazebo: as the course's Gazebo publishes TIAGo's laser (no noise, every
                            #   beam cast at once, time_increment and scan_time 0); realistic: the
                            #   real TiM571 (5 mm Gaussian range noise, a rotating mirror: each beam
                            #   cast at its own time, so a turning robot's scan is skewed)
# laser_noise_stddev:       # m, Gaussian range noise; unset: the model's (gazebo 0, realistic 0.005)
chassis_occlusion: true     # the outermost beams see the robot's own body: with laser_model gazebo
                            #   where TIAGo's base meets them (beams 0-18 and 647-665, 0.11-0.125 m
                            #   away), with realistic a 0.27 m disc around base_link
chassis_occluded_beams: 20  # realistic: how many beams at each end see the disc

# map
map_resolution: 0.05        # m per cell of /map
map_margin: 0.5             # m of free space around the world's extent
map_file: ""                # a map_server map file (YAML + PGM, e.g. one made with SLAM) to publish
                            #   on /map instead of the world's in_map entries; "": the world's

# frames
map_frame: map
odom_frame: odom
base_frame: base_footprint
base_link_frame: base_link
laser_frame: base_laser_link
