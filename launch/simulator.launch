<!-- The stage-like simulator alone: owns /clock; TIAGo's base (mobile_base_controller/cmd_vel behind
     its twist_mux), laser (scan_raw, scan), odometry, localisation (robot_pose, amcl_pose), /map, tf. -->
<launch>
  <arg name="world" default="robotics_library" doc="a name in worlds/ or a path to a world file"/>
  <arg name="rtf" default="1.0" doc="real-time factor: 1 real time, N faster, 0 as fast as possible"/>
  <arg name="lockstep" default="false" doc="sim time runs only while a lockstep participant needs it, and waits for it at every instant (doc/lockstep.md)"/>
  <arg name="lockstep_wait_for" default=" " doc="in lockstep, sim time stands still until these nodes (space-separated; blank: none) have joined"/>
  <arg name="start_x" default="world" doc="the robot's start x in map (m); world: the world file's"/>
  <arg name="start_y" default="world" doc="the robot's start y in map (m); world: the world file's"/>
  <arg name="start_yaw_deg" default="world" doc="the robot's start yaw in map (degrees); world: the world file's"/>
  <arg name="output" default="screen" doc="where the node's log lines go: screen or log"/>
  <arg name="laser_model" default="gazebo" doc="gazebo: the laser as the course's Gazebo publishes TIAGo's (no noise, all beams at once); realistic: the real TiM571's 5 mm noise and rotating mirror"/>
  <arg name="map_file" default="" doc="a map_server map file (YAML + PGM) to publish on /map instead of the world's walls"/>
  <arg name="chassis" default="true" doc="the laser sees the robot's own body in its outermost beams, as TIAGo's does"/>
  <arg name="lockstep_idle_rtf" default="1.0" doc="in lockstep, while no participant asks for time, sim time runs at this real-time factor for the nodes that take no part; 0: it stands still"/>
  <arg name="host_move_base" default="" doc="run move_base_lite, named so (e.g. move_base), in the simulator's process (sim_stack: doc/sim_stack.md, &quot;One process&quot;); its parameters must be set in that namespace"/>
  <arg name="host_server" default="" doc="run the mission server, named so (e.g. server), in the simulator's process, likewise"/>

  <param name="use_sim_time" value="true"/>
  <node pkg="assignment1" type="$(eval 'sim_stack' if arg('host_move_base') or arg('host_server') else 'simulator')"
        name="simulator" required="true" output="$(arg output)">
    <param name="host_move_base" value="$(arg host_move_base)" if="$(eval bool(arg('host_move_base') or arg('host_server')))"/>
    <param name="host_server" value="$(arg host_server)" if="$(eval bool(arg('host_move_base') or arg('host_server')))"/>
    <rosparam file="$(find assignment1)/config/simulator.yaml" command="load"/>
    <param name="world" value="$(arg world)"/>
    <param name="real_time_factor" value="$(arg rtf)"/>
    <param name="lockstep" value="$(arg lockstep)" type="bool"/>
    <param name="lockstep_wait_for" value="$(arg lockstep_wait_for)"/>
    <param name="lockstep_idle_rtf" value="$(arg lockstep_idle_rtf)" type="double"/>
    <param name="laser_model" value="$(arg laser_model)"/>
    <param name="chassis_occlusion" value="$(arg chassis)" type="bool"/>
    <param name="map_file" value="$(arg map_file)"/>
    <param name="start_x" value="$(arg start_x)" type="double" if="$(eval arg('start_x') != 'world')"/>
    <param name="start_y" value="$(arg start_y)" type="double" if="$(eval arg('start_y') != 'world')"/>
    <!-- the node's ~start_yaw is in radians, as every ROS angle -->
    <param name="start_yaw" value="$(eval float(arg('start_yaw_deg')) * 3.141592653589793 / 180.0)" type="double"
           if="$(eval arg('start_yaw_deg') != 'world')"/>
  </node>
</launch>
