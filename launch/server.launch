<!-- The mission's action server, at /info (the seed's action name), with its parameters from config/. -->
<launch>
  <arg name="result_frame" default="base_link" doc="base_link (the robot's frame) or map"/>
  <arg name="control_law_mode" default="centering" doc="centering or report"/>
  <arg name="detector_mode" default="circle_fit" doc="circle_fit, report (the report's text) or seed_code (as the seed's server code runs)"/>
  <arg name="lockstep" default="auto" doc="take part in the simulator's lockstep (doc/lockstep.md): true, false, or auto (when the simulator runs in lockstep)"/>
  <arg name="output" default="screen" doc="where the node's log lines go: screen or log"/>
  <arg name="hosted" default="false" doc="only set the parameters of /server: the server runs in the simulator's process (simulation.launch host_server:=true)"/>
  <node unless="$(arg hosted)" pkg="assignment1" type="server" name="server" output="$(arg output)">
    <rosparam file="$(find assignment1)/config/server.yaml" command="load"/>
    <param name="result_frame" value="$(arg result_frame)"/>
    <param name="control_law_mode" value="$(arg control_law_mode)"/>
    <param name="detector_mode" value="$(arg detector_mode)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
  <group if="$(arg hosted)" ns="server">
    <rosparam file="$(find assignment1)/config/server.yaml" command="load"/>
    <param name="result_frame" value="$(arg result_frame)"/>
    <param name="control_law_mode" value="$(arg control_law_mode)"/>
    <param name="detector_mode" value="$(arg detector_mode)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </group>
</launch>
