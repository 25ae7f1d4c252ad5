# move_base itself (simulation.launch nav:=real loads this into its namespace). Numbers from
# config/move_base_lite.yaml, which has move_base's names and defaults where they exist.
base_global_planner: navfn/NavfnROS
base_local_planner: dwa_local_planner/DWAPlannerROS

controller_frequency: 20.0    # Hz, move_base_lite's
planner_patience: 5.0         # s, move_base_lite's (move_base's default)
controller_patience: 15.0     # s, move_base_lite's (move_base's default)
planner_frequency: 0.0        # Hz, move_base_lite's: plan on a new goal and when the path is blocked
shutdown_costmaps: false

# move_base's default recoveries (conservative_reset, rotate_recovery, aggressive_reset, with
# its reset distances), with clear_costmap_recovery's layer_names set to the obstacle layer's
# name (costmap_common_params.yaml): its default ["obstacles"] names no layer here, and a reset
# would clear nothing. (No recovery_behaviors list: one would drop the default distances.)
conservative_reset:
  layer_names: [obstacle_layer]
aggressive_reset:
  layer_names: [obstacle_layer]
