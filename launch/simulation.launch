<!-- The simulated robot and its navigation: the simulator and move_base_lite (the node is
     named move_base, so the action is /move_base as with the real navigation stack), or with
     nav:=real the real move_base (config/real_move_base/) reading scan_self_filter's scan. -->
<launch>
  <arg name="world" default="robotics_library" doc="a name in worlds/ or a path to a world file"/>
  <arg name="rtf" default="1.0" doc="real-time factor: 1 real time, N faster, 0 as fast as possible"/>
  <arg name="nav" default="lite" doc="lite: move_base_lite; real: the navigation stack's move_base with config/real_move_base/ and scan_self_filter, where it is installed (it is not in Debian: doc/real_move_base.md); roslaunch stops with one line saying so where it is not"/>
  <arg name="lockstep" default="$(eval float(arg('rtf')) == 0 and arg('nav') == 'lite')" doc="sim time waits for move_base_lite and the server (if started with lockstep:=true) at every instant: the same answer on every run, as fast as the machine allows (doc/lockstep.md); on by default at rtf 0 with nav:=lite (the real move_base does not take part)"/>
  <arg name="lockstep_wait_for" default="move_base" doc="in lockstep, sim time stands still until these nodes (space-separated) have joined"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/mission.rviz (Debian's rviz package: tools/install_deps --rviz)"/>
  <arg name="start_x" default="world" doc="the robot's start x in map (m); world: the world file's"/>
  <arg name="start_y" default="world" doc="the robot's start y in map (m); world: the world file's"/>
  <arg name="start_yaw_deg" default="world" doc="the robot's start yaw in map (degrees); world: the world file's"/>
  <arg name="output" default="screen" doc="where the nodes' log lines go: screen or log"/>
  <arg name="one_process" default="$(arg lockstep)" doc="with nav:=lite, move_base_lite runs in the simulator's process (sim_stack): the same nodes and topics, handed over in memory, several times faster in lockstep (doc/sim_stack.md, &quot;One process&quot;); on by default with lockstep"/>
  <arg name="host_server" default="false" doc="with one_process, the mission server runs in that process too (server.launch hosted:=true sets its parameters)"/>
  <arg name="laser_model" default="gazebo" doc="gazebo (the course's Gazebo laser: no noise) or realistic (5 mm noise, a rotating mirror)"/>
  <arg name="map_file" default="" doc="a map_server map file (YAML + PGM) to publish on /map instead of the world's walls"/>
  <arg name="chassis" default="true" doc="the laser sees the robot's own body in its outermost beams, as TIAGo's does"/>
  <arg name="lockstep_idle_rtf" default="1.0" doc="in lockstep, while no participant asks for time, sim time runs at this real-time factor for nodes that take no part (a server of your own); 0: it stands still"/>
  <arg name="hosting" value="$(eval arg('one_process') and arg('nav') == 'lite')"/>

  <include file="$(find assignment1)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_wait_for" value="$(arg lockstep_wait_for)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw_deg" value="$(arg start_yaw_deg)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="laser_model" value="$(arg laser_model)"/>
    <arg name="chassis" value="$(arg chassis)"/>
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="lockstep_idle_rtf" value="$(arg lockstep_idle_rtf)"/>
    <arg name="host_move_base" value="$(eval 'move_base' if arg('hosting') else '')"/>
    <arg name="host_server" value="$(eval 'server' if arg('hosting') and arg('host_server') else '')"/>
  </include>
  <include file="$(find assignment1)/launch/navigation.launch">
    <arg name="nav" value="$(arg nav)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="hosted" value="$(arg hosting)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find assignment1)/rviz/mission.rviz"/>
</launch>
