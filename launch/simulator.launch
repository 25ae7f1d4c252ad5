<!-- The stage-like simulator alone: owns /clock, serves /scan, /odom, /map and tf. -->
<launch>
  <arg name="world" default="robotics_library" doc="a name in worlds/ or a path to a world file"/>
  <arg name="rtf" default="1.0" doc="real-time factor: 1 real time, N faster, 0 as fast as possible"/>
  <arg name="lockstep" default="false" doc="sim time runs only while a lockstep participant needs it, and waits for it at every instant (README &quot;Lockstep&quot;)"/>
  <arg name="lockstep_wait_for" default="" doc="in lockstep, sim time stands still until these nodes (space-separated) have joined"/>
  <arg name="start_x" default="" doc="override the world's start pose (m)"/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default="" doc="(rad)"/>
  <arg name="output" default="screen" doc="where the node's log lines go: screen or log"/>

  <param name="use_sim_time" value="true"/>
  <node pkg="assignment1" type="simulator" name="simulator" required="true" output="$(arg output)">
    <rosparam file="$(find assignment1)/config/simulator.yaml" command="load"/>
    <param name="world" value="$(arg world)"/>
    <param name="real_time_factor" value="$(arg rtf)"/>
    <param name="lockstep" value="$(arg lockstep)" type="bool"/>
    <param name="lockstep_wait_for" value="$(arg lockstep_wait_for)"/>
    <param name="start_x" value="$(arg start_x)" type="double" if="$(eval arg('start_x') != '')"/>
    <param name="start_y" value="$(arg start_y)" type="double" if="$(eval arg('start_y') != '')"/>
    <param name="start_yaw" value="$(arg start_yaw)" type="double" if="$(eval arg('start_yaw') != '')"/>
  </node>
</launch>
