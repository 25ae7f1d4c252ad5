<!-- The course's first step, with the package name swapped: roslaunch assignment1
     start_simulation.launch world_name:=robotics_library. Where the course starts Gazebo with the
     world and TIAGo (its base controller on mobile_base_controller/cmd_vel behind twist_mux, its
     laser on scan_raw), this starts the simulator with the same interface; then
     `roslaunch assignment1 navigation.launch` brings up move_base. -->
<launch>
  <arg name="world_name" default="robotics_library" doc="a world in worlds/ (the course's: robotics_library) or a path to a world file"/>
  <arg name="rtf" default="1.0" doc="real-time factor: 1 real time (as Gazebo), N faster, 0 as fast as possible (lockstep)"/>
  <arg name="lockstep" default="$(eval float(arg('rtf')) == 0)" doc="sim time waits for the nodes that take part (move_base_lite, this package's server) at every instant; on by default at rtf 0 (doc/lockstep.md)"/>
  <arg name="laser_model" default="gazebo" doc="gazebo (the course's Gazebo laser: no noise) or realistic (5 mm noise, a rotating mirror)"/>
  <arg name="map_file" default="" doc="a map_server map file (YAML + PGM) to publish on /map instead of the world's walls"/>
  <arg name="output" default="screen" doc="where the node's log lines go: screen or log"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/mission.rviz (Debian's rviz package: tools/install_deps --rviz)"/>

  <include file="$(find assignment1)/launch/simulator.launch">
    <arg name="world" value="$(arg world_name)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="laser_model" value="$(arg laser_model)"/>
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find assignment1)/rviz/mission.rviz"/>
</launch>
