base_global_planner: global_planner/GlobalPlanner
base_local_planner: dwa_local_planner/DWAPlannerROS

controller_frequency: 10.0
planner_frequency: 0.5
controller_patience: 12.0
planner_patience: 4.0
max_planning_retries: -1
shutdown_costmaps: false
oscillation_timeout: 10.0
oscillation_distance: 0.2
conservative_reset_dist: 3.0
clearing_rotation_allowed: false
recovery_behavior_enabled: true
recovery_behaviors:
  - {name: super_conservative_reset, type: clear_costmap_recovery/ClearCostmapRecovery}
  - {name: aggressive_reset,         type: clear_costmap_recovery/ClearCostmapRecovery}
super_conservative_reset:
  reset_distance: 3.0
aggressive_reset:
  reset_distance: 0.5

GlobalPlanner:
  allow_unknown: true
  default_tolerance: 0.0
  use_dijkstra: true
  use_grid_path: false
  cost_factor: 0.55
  neutral_cost: 66
  lethal_cost: 253
