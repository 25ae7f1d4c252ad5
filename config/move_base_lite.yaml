# Parameters of `move_base_lite` (private, ~name), with their defaults; the code has the same.
# This is the node's own, flat layout. Names are move_base's (and its planners', costmap_2d's)
# where those exist; so are the defaults, except those marked "move_base: ...", which
# doc/move_base_lite.md ("Defaults that differ from move_base's") explains. A move_base parameter
# set (~global_costmap/..., ~local_costmap/..., ~TrajectoryPlannerROS/... or ~DWAPlannerROS/...)
# loads too and wins over these names: see doc/move_base_lite.md "Two parameter layouts".

controller_frequency: 20.0    # Hz: control loop and feedback
planner_patience: 5.0         # s without a valid plan before the goal is aborted
controller_patience: 15.0     # s without progress before the goal is aborted
progress_distance: 0.05       # m moved, or
progress_angle: 0.1           # rad turned, count as progress
planner_frequency: 0.0        # Hz; 0 plans on a new goal and whenever the path is blocked
global_frame: map             # the map's frame: goals are brought into it, the plan and feedback are in it
robot_base_frame: base_footprint  # move_base: base_link; the simulator's and Tiago's base frame

# goal tolerances (base_local_planner's defaults)
xy_goal_tolerance: 0.10       # m
yaw_goal_tolerance: 0.05      # rad
stopped_vel_x: 0.01           # m/s and
stopped_vel_theta: 0.02       # rad/s: below both (odom) the robot counts as stopped at the goal

# velocity and acceleration limits
max_vel_x: 0.55               # m/s (as in the Tiago navigation configuration; move_base: 0.5)
min_vel_x: 0.05               # m/s while following a path (move_base: 0.1)
max_vel_theta: 1.0            # rad/s
min_in_place_vel_theta: 0.2   # rad/s, the final turn's slowest speed (move_base: 0.4)
acc_lim_x: 1.0                # m/s^2 (move_base: 2.5, the base's own limit in simulator.yaml)
acc_lim_theta: 2.0            # rad/s^2 (move_base: 3.2, likewise)

# path following (pure pursuit)
lookahead: 0.4                # m
slowdown_distance: 0.6        # m: the speed falls linearly within this distance of the goal
rotate_in_place_angle: 0.8    # rad: turn on the spot when the path is further off the heading
arc_check_margin: 0.15        # m: the next command's arc must be clear for the stopping distance plus this
narrow_carrots: 3             # blocked arc: try carrots 2, 4, 8 times nearer (checked as far as
                              #   the carrot), then a turn on the spot towards the nearest, before
                              #   stopping to replan: passages barely wider than the robot (0: none)
blocked_path_lookahead: 2.0   # m of the plan checked against new obstacles every cycle

# costmap
robot_radius: 0.27            # m: cells nearer an obstacle than this are lethal (move_base: 0.46; PMB2's disc)
inflation_radius: 0.55        # m: the cost decays to zero here
cost_scaling_factor: 5.0      # 1/m: how fast it decays (move_base: 10)
cost_factor: 3.0              # the planner pays (1 + cost_factor) per metre through the most inflated cells
start_escape_radius: 0.5      # m: a robot too close to an obstacle may plan from a free cell this near
obstacle_range: 2.5           # m: laser hits nearer than this are marked (what the map lacks)
raytrace_range: 3.0           # m: beams clear the marks they pass up to here,
clear_tolerance: 0.02         # m:   a mark when they pass this near the return that made it
static_refine_range: 1.0      # m: returns on the map's own small obstacles this near the robot are
                              #   marked too, where they are (the map holds them only to a cell);
small_obstacle_cells: 16      #   small: at most this many map cells, 8-connected (a desk's leg, a
                              #   post; not a wall, whose returns' noise would narrow a passage)

# inputs
scan_timeout: 1.0             # s: an older scan is stale; the robot stops until one arrives
lockstep: auto                # take part in the simulator's lockstep (doc/lockstep.md): one turn
                              #   per control cycle while a goal runs; true, false, or auto: when
                              #   the simulator runs in lockstep
sender_check_period: 1.0      # wall s between checks that the node that sent the goal is still in
                              #   the ROS graph (gone: the goal is dropped, the robot stopped); 0: never
map_timeout: 10.0             # s a goal waits for the first map before it is aborted
