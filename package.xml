<?xml version="1.0"?>
<package format="3">
  <name>assignment1</name>
  <version>0.1.0</version>
  <description>
    Tiago's corridor-and-tables mission (drive through a narrow corridor, reach Pose_B with
    move_base, detect the cylindrical tables with the laser) reproduced without Gazebo:
    a Bullet-backed stage-like 2D simulator, the mission's action server and client.
  </description>
  <maintainer email="assignment1@example.org">assignment1 maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- the C++ compiler and make: Debian's catkin brings cmake, not them -->
  <buildtool_depend>build-essential</buildtool_depend>
  <!-- setup.py (catkin_python_setup): the Python package assignment1 in src/assignment1 -->
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_depend>pkg-config</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>cv_bridge</depend>
  <!-- the server's live tuning (cfg/ServerTuning.cfg); its tests' client is the Python one -->
  <depend>dynamic_reconfigure</depend>
  <!-- ros/package.h, in the nodes (simulator, src/nodes/param_reader.h) only: no installed header -->
  <build_depend>roslib</build_depend>
  <exec_depend>roslib</exec_depend>
  <!-- the client: rosgraph.is_master_online() -->
  <exec_depend>rosgraph</exec_depend>
  <!-- run_mission: mission.launch through roslaunch's Python API -->
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <!-- the client, sim_monitor and the tests: yaw <-> quaternion through KDL -->
  <exec_depend>python3-pykdl</exec_depend>
  <!-- evaluate: its options files and YAML worlds; its plot (evaluation.png) -->
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- evaluate on a Dask cluster (its workers and scheduler options): Dask distributed and the serializer of its tasks
       (keys of this package's rosdep.yaml: rosdistro has none) -->
  <exec_depend>python3-distributed</exec_depend>
  <exec_depend>python3-cloudpickle</exec_depend>
  <!-- evaluate with its server option, and its tests, start nodes with rosrun -->
  <exec_depend>rosbash</exec_depend>
  <!-- simulation.launch and start_simulation.launch rviz:=true (tools/install_deps skips it
       unless asked, with its rviz option) -->
  <exec_depend>rviz</exec_depend>
  <!-- system keys (rosdistro's rosdep/base.yaml names), mapped to Debian's in rosdep.yaml -->
  <depend>bullet</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <!-- bench/: Google Benchmark; CMakeLists.txt builds the benchmarks when it is found -->
  <build_depend>benchmark</build_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <!-- test/python: the Python package's unit tests (catkin_add_nosetests) -->
  <test_depend>python3-nose</test_depend>
  <!-- tools/test's checks before the build: the build metadata and the C++ style -->
  <test_depend>python3-catkin-lint</test_depend>
  <test_depend>clang-format</test_depend>
</package>
