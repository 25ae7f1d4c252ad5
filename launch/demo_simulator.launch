<!-- Headless demo of the simulator: runs it faster than real time and prints, once per
     simulated second, what it publishes; ends by itself after `duration` sim seconds. -->
<launch>
  <arg name="world" default="robotics_library" doc="a name in worlds/ or a path to a world file"/>
  <arg name="rtf" default="5.0" doc="real-time factor: 1 real time, N faster, 0 as fast as possible"/>
  <arg name="duration" default="10.0" doc="sim seconds before the demo ends"/>
  <arg name="lockstep" default="false" doc="passed to the simulator; sim_monitor does not take part, so sim time would stand still"/>
  <include file="$(find assignment1)/launch/simulator.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
  </include>
  <node pkg="assignment1" type="sim_monitor" name="sim_monitor" required="true" output="screen">
    <param name="duration" value="$(arg duration)"/>
  </node>
</launch>
