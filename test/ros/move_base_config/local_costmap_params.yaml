global_frame: odom
update_frequency: 5.0
publish_frequency: 2.0
rolling_window: true
width: 4.0
height: 4.0
resolution: 0.025

plugins:
  - {name: obstacle_laser_layer, type: costmap_2d::ObstacleLayer}
  - {name: inflation_layer,      type: costmap_2d::InflationLayer}

inflation_layer:
  inflation_radius: 0.55   # tighter locally than the common 0.6
