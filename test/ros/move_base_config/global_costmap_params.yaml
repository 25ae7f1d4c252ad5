global_frame: map
robot_base_frame: base_footprint
update_frequency: 1.0
publish_frequency: 1.0
rolling_window: false
resolution: 0.05

plugins:
  - {name: static_layer,         type: costmap_2d::StaticLayer}
  - {name: obstacle_laser_layer, type: costmap_2d::ObstacleLayer}
  - {name: inflation_layer,      type: costmap_2d::InflationLayer}

static_layer:
  enabled: true
  map_topic: map
  lethal_cost_threshold: 100
  track_unknown_space: false
