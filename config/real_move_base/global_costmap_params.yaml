# The global costmap (simulation.launch nav:=real loads this into move_base's namespace).
global_costmap:
  global_frame: map           # move_base_lite's global_frame
  robot_base_frame: base_footprint  # move_base_lite's robot_base_frame
  update_frequency: 5.0       # Hz; move_base_lite updates at each scan (10 Hz), 5 is enough to plan on
  publish_frequency: 1.0      # Hz, for RViz
  transform_tolerance: 0.5    # s (default 0.3): paced faster than real time, tf's wall latency
                              #   counts more in sim time
  # The laser layer as well as the map: the tables are not on /map, and a plan through one
  # (navfn on the map alone) makes DWA reject every trajectory. move_base_lite plans on both.
  plugins:
    - {name: static_layer, type: "costmap_2d::StaticLayer"}
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
  static_layer:
    map_topic: map            # the simulator's latched /map
    subscribe_to_updates: false
