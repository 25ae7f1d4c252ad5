<!-- The whole mission in one command: the simulation, the server and the client, which sends
     Pose_B and prints the feedback and the tables. Ends by itself when the client ends.
       roslaunch assignment1 mission.launch x:=11 y:=0 yaw:=-45 -->
<launch>
  <arg name="x" default="11.0" doc="Pose_B x in map (m)"/>
  <arg name="y" default="0.0" doc="Pose_B y in map (m)"/>
  <arg name="yaw" default="-45.0" doc="Pose_B yaw (degrees)"/>
  <arg name="control_law" default="true" doc="drive the corridor with the motion control law first"/>
  <arg name="result_frame" default="base_link" doc="frame of the reported positions: base_link or map"/>
  <arg name="json" default="false" doc="the client prints one JSON object instead of lines"/>
  <arg name="control_law_mode" default="centering" doc="centering or report"/>
  <arg name="detector_mode" default="circle_fit" doc="circle_fit or report"/>
  <arg name="timeout" default="30.0" doc="seconds the client waits for the server"/>
  <!-- the simulation's -->
  <arg name="world" default="robotics_library"/>
  <arg name="rtf" default="1.0"/>
  <arg name="lockstep" default="$(eval float(arg('rtf')) == 0)" doc="sim time waits for the server and move_base_lite at every instant: the same answer on every run, as fast as the machine allows (README &quot;Lockstep&quot;); on by default at rtf 0"/>
  <arg name="rviz" default="false"/>
  <arg name="start_x" default=""/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default=""/>
  <arg name="output" default="log" doc="where the other nodes' log lines go: log or screen"/>

  <include file="$(find assignment1)/launch/simulation.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_wait_for" value="move_base server"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include file="$(find assignment1)/launch/server.launch">
    <arg name="result_frame" value="$(arg result_frame)"/>
    <arg name="control_law_mode" value="$(arg control_law_mode)"/>
    <arg name="detector_mode" value="$(arg detector_mode)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <arg name="law_flag" value="$(eval '' if arg('control_law') else '--no-control-law')"/>
  <arg name="json_flag" value="$(eval '--json' if arg('json') else '')"/>
  <node pkg="assignment1" type="client" name="client" required="true" output="screen"
        args="$(arg x) $(arg y) 0 0 $(arg yaw) --timeout $(arg timeout) $(arg law_flag) $(arg json_flag)"/>
</launch>
