<!-- The whole mission in one command: the simulation, the server and the client, which sends
     Pose_B and prints the feedback and the tables. Ends by itself when the client ends.
       roslaunch assignment1 mission.launch x:=11 y:=0 yaw:=-45
     Quietly (no parameter summary, no roslaunch lines, no banner at the end; the exit code is
     the client's): rosrun assignment1 run_mission x:=11 y:=0 yaw:=-45 -->
<launch>
  <arg name="x" default="11.0" doc="Pose_B x in map (m)"/>
  <arg name="y" default="0.0" doc="Pose_B y in map (m)"/>
  <arg name="yaw" default="-45.0" doc="Pose_B yaw (degrees)"/>
  <arg name="control_law" default="true" doc="drive the corridor with the motion control law first"/>
  <arg name="result_frame" default="base_link" doc="frame of the reported positions: base_link or map"/>
  <arg name="json" default="false" doc="the client prints one JSON object instead of lines"/>
  <arg name="control_law_mode" default="centering" doc="centering or report"/>
  <arg name="laser_model" default="gazebo" doc="gazebo (the course's Gazebo laser: no noise, all beams at once) or realistic (5 mm noise, a rotating mirror)"/>
  <arg name="detector_mode" default="circle_fit" doc="circle_fit, report (the report's text) or seed_code (as the seed's server code runs)"/>
  <arg name="timeout" default="30.0" doc="seconds the client waits for the server"/>
  <!-- the simulation's -->
  <arg name="world" default="robotics_library" doc="a name in worlds/ or a path to a world file"/>
  <arg name="rtf" default="1.0" doc="real-time factor: 1 real time, N faster, 0 as fast as possible (in lockstep)"/>
  <arg name="nav" default="lite" doc="lite: move_base_lite; real: the navigation stack's move_base (not in Debian: doc/real_move_base.md)"/>
  <arg name="lockstep" default="$(eval float(arg('rtf')) == 0 and arg('nav') == 'lite')" doc="sim time waits for the server and move_base_lite at every instant: the same answer on every run, as fast as the machine allows (doc/lockstep.md); on by default at rtf 0 with nav:=lite (the real move_base does not take part)"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/mission.rviz (Debian's rviz package: tools/install_deps --rviz); the mission's nodes then stay up after the result, the tables and the cluster picture in RViz, until RViz is closed (or Ctrl-C)"/>
  <arg name="start_x" default="world" doc="the robot's start x in map (m); world: the world file's"/>
  <arg name="start_y" default="world" doc="the robot's start y in map (m); world: the world file's"/>
  <arg name="start_yaw_deg" default="world" doc="the robot's start yaw in map (degrees); world: the world file's"/>
  <arg name="output" default="log" doc="where the other nodes' log lines go: log or screen (their warnings and errors reach the terminal either way)"/>
  <arg name="one_process" default="$(arg lockstep)" doc="with nav:=lite, move_base_lite and the server run in the simulator's process (sim_stack): the same nodes and topics, handed over in memory, several times faster in lockstep (doc/sim_stack.md, &quot;One process&quot;); on by default with lockstep"/>
  <arg name="end_with_client" default="$(eval not arg('rviz'))" doc="roslaunch ends when the client ends: the client stops it as Ctrl-C would (no 'REQUIRED process has died' banner); rosrun assignment1 run_mission sets false and ends the run itself; off with rviz, whose end ends the launch"/>

  <!-- First: roslaunch starts nodes in this order, and the client (a Python node) is the slowest
       to start. (One eval for the whole attribute: roslaunch allows no other text beside an eval.) -->
  <node pkg="assignment1" type="client" name="client" output="screen"
        args="$(eval '%s %s 0 0 %s --timeout %s' % (arg('x'), arg('y'), arg('yaw'), arg('timeout'))
                     + ('' if arg('control_law') else ' --no-control-law') + (' --json' if arg('json') else '')
                     + (' --end-launch' if arg('end_with_client') else ''))"/>

  <include file="$(find assignment1)/launch/simulation.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="nav" value="$(arg nav)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_wait_for" value="$(eval 'move_base server' if arg('nav') == 'lite' else 'server')"/>
    <arg name="rviz" value="false"/>  <!-- RViz is this file's: it is what ends the launch -->
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw_deg" value="$(arg start_yaw_deg)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="one_process" value="$(arg one_process)"/>
    <arg name="laser_model" value="$(arg laser_model)"/>
    <!-- every node that acts takes part (the client only sends the goal): time nobody asks for
         stands still; with RViz it runs at real time, so that RViz shows the robot and its scan live -->
    <arg name="lockstep_idle_rtf" value="$(eval 1.0 if arg('rviz') else 0.0)"/>
    <arg name="host_server" value="$(eval arg('one_process') and arg('nav') == 'lite')"/>
  </include>
  <!-- Required: closing RViz ends the mission's nodes, which stay up after the result so that
       RViz still shows the tables (latched) and the cluster picture. -->
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" required="true" args="-d $(find assignment1)/rviz/mission.rviz"/>
  <include file="$(find assignment1)/launch/server.launch">
    <arg name="hosted" value="$(eval arg('one_process') and arg('nav') == 'lite')"/>
    <arg name="result_frame" value="$(arg result_frame)"/>
    <arg name="control_law_mode" value="$(arg control_law_mode)"/>
    <arg name="detector_mode" value="$(arg detector_mode)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
