# A Tiago-like (PMB2 base) move_base set, as a navigation package ships it; loaded unchanged
# into both ~global_costmap and ~local_costmap by move_base_config.test.
robot_radius: 0.275
footprint_padding: 0.0
robot_base_frame: base_footprint
transform_tolerance: 0.2
map_type: costmap
always_send_full_costmap: false

obstacle_laser_layer:
  enabled: true
  observation_sources: base_scan
  combination_method: 0
  base_scan:
    sensor_frame: base_laser_link
    data_type: LaserScan
    topic: scan
    expected_update_rate: 0.3
    observation_persistence: 0.0
    inf_is_valid: true
    marking: true
    clearing: true
    obstacle_range: 2.2
    raytrace_range: 2.8
    min_obstacle_height: -0.1
    max_obstacle_height: 0.2

inflation_layer:
  enabled: true
  inflation_radius: 0.6
  cost_scaling_factor: 7.0
