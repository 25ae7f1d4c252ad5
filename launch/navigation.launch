<!-- The robot's navigation, as the course's navigation.launch brings up TIAGo's: move_base (here
     move_base_lite, the node named move_base, so the action is /move_base; or with nav:=real the
     navigation stack's, reading scan_self_filter's scan), its velocity through twist_mux's
     navigation input nav_vel. Localisation (robot_pose, amcl_pose, map -> odom) comes from the
     simulator. The seed's second step: roslaunch assignment1 navigation.launch -->
<launch>
  <arg name="nav" default="lite" doc="lite: move_base_lite; real: the navigation stack's move_base with config/real_move_base/ and scan_self_filter, where it is installed (it is not in Debian: doc/real_move_base.md); roslaunch stops with one line saying so where it is not"/>
  <arg name="lockstep" default="auto" doc="move_base_lite takes part in the simulator's lockstep: true, false, or auto (when the simulator runs in lockstep)"/>
  <arg name="output" default="screen" doc="where the nodes' log lines go: screen or log"/>
  <arg name="hosted" default="false" doc="only set move_base_lite's parameters: it runs in the simulator's process (simulation.launch one_process)"/>

  <param name="use_sim_time" value="true"/>
  <node if="$(eval arg('nav') == 'lite' and not arg('hosted'))" pkg="assignment1" type="move_base_lite" name="move_base"
        output="$(arg output)">
    <rosparam file="$(find assignment1)/config/move_base_lite.yaml" command="load"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <remap from="collisions" to="simulator/collisions"/>
    <!-- as TIAGo's move_base: through twist_mux's navigation input (priority 10) to the base -->
    <remap from="cmd_vel" to="nav_vel"/>
  </node>
  <group if="$(eval arg('nav') == 'lite' and arg('hosted'))" ns="move_base">
    <rosparam file="$(find assignment1)/config/move_base_lite.yaml" command="load"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </group>
  <group unless="$(eval arg('nav') == 'lite')">
    <!-- Run while roslaunch parses, before anything starts: where move_base is not installed
         (or nav is neither lite nor real) it prints one line and fails, and roslaunch exits 1. -->
    <param name="real_move_base" command="$(find assignment1)/scripts/check_nav $(arg nav)"/>
    <!-- costmap_2d would mark the laser's chassis returns and inflate them over the robot -->
    <node pkg="assignment1" type="scan_self_filter" name="scan_self_filter" output="$(arg output)">
      <rosparam file="$(find assignment1)/config/scan_self_filter.yaml" command="load"/>
    </node>
    <node pkg="move_base" type="move_base" name="move_base" output="$(arg output)">
      <rosparam file="$(find assignment1)/config/real_move_base/costmap_common_params.yaml" command="load" ns="global_costmap"/>
      <rosparam file="$(find assignment1)/config/real_move_base/costmap_common_params.yaml" command="load" ns="local_costmap"/>
      <rosparam file="$(find assignment1)/config/real_move_base/global_costmap_params.yaml" command="load"/>
      <rosparam file="$(find assignment1)/config/real_move_base/local_costmap_params.yaml" command="load"/>
      <rosparam file="$(find assignment1)/config/real_move_base/move_base_params.yaml" command="load"/>
      <rosparam file="$(find assignment1)/config/real_move_base/dwa_local_planner_params.yaml" command="load"/>
      <remap from="scan" to="scan_filtered"/>
      <remap from="cmd_vel" to="nav_vel"/>
    </node>
  </group>
</launch>
