cmake_minimum_required(VERSION 3.10)
project(assignment1)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
# gold, where the compiler has it, links the ROS executables 5-7x faster than ld.bfd (sim_stack:
# 0.07 s against 0.5 s).
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -fuse-ld=gold -Wl,--version OUTPUT_VARIABLE linker_version ERROR_QUIET)
if(linker_version MATCHES "GNU gold")
  string(APPEND CMAKE_EXE_LINKER_FLAGS " -fuse-ld=gold")
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " -fuse-ld=gold")
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp roslib rospy actionlib actionlib_msgs std_msgs std_srvs geometry_msgs sensor_msgs
  nav_msgs rosgraph_msgs move_base_msgs visualization_msgs tf2 tf2_msgs tf2_ros tf2_geometry_msgs
  cv_bridge message_generation dynamic_reconfigure)
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake carries relative paths; its pkg-config file is right.
pkg_check_modules(BULLET REQUIRED bullet)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# The Python package assignment1 (src/assignment1, setup.py): what the scripts and tests share.
catkin_python_setup()

add_action_files(DIRECTORY action FILES Info.action)
add_message_files(DIRECTORY msg FILES LockstepTick.msg LockstepReport.msg CorridorLawTerms.msg)
add_service_files(DIRECTORY srv FILES SetPose.srv)
generate_messages(DEPENDENCIES actionlib_msgs std_msgs geometry_msgs)
# The server's live parameters (doc/server.md, "Live tuning"): assignment1/ServerTuningConfig.h and .py.
generate_dynamic_reconfigure_options(cfg/ServerTuning.cfg)

# DEPENDS OpenCV: include/assignment1/mission/cluster_plot.h (installed) includes OpenCV.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES assignment1_sim assignment1_nav assignment1_mission assignment1_ros_conversions
    assignment1_ros_mission_conversions
  CATKIN_DEPENDS message_runtime actionlib actionlib_msgs std_msgs std_srvs geometry_msgs
    sensor_msgs nav_msgs rosgraph_msgs move_base_msgs visualization_msgs roscpp rospy
    tf2 tf2_msgs tf2_ros tf2_geometry_msgs cv_bridge dynamic_reconfigure
  DEPENDS OpenCV)

# ---- ROS-free core: no ros:: below this line until the nodes ----
add_library(assignment1_sim
  src/sim/world.cpp src/sim/scene.cpp src/sim/laser.cpp src/sim/unicycle.cpp
  src/sim/simulation.cpp src/sim/occupancy_grid.cpp src/sim/lockstep.cpp src/sim/twist_mux.cpp src/sim/map_file.cpp)
target_include_directories(assignment1_sim PUBLIC include PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(assignment1_sim PUBLIC ${BULLET_LIBRARIES} yaml-cpp)

add_library(assignment1_nav src/nav/costmap.cpp src/nav/planner.cpp src/nav/path_tracker.cpp src/nav/navigator.cpp
  src/nav/move_base_layout.cpp src/nav/self_filter.cpp)
target_include_directories(assignment1_nav PUBLIC include)

add_library(assignment1_mission src/mission/corridor_law.cpp src/mission/table_detector.cpp
  src/mission/table_detector_circle_fit.cpp src/mission/table_detector_report.cpp
  src/mission/table_detector_seed_code.cpp src/mission/cluster_plot.cpp src/mission/mission.cpp)
# OpenCV's include path comes with its imported targets, linked PUBLIC below.
target_include_directories(assignment1_mission PUBLIC include PRIVATE ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(assignment1_mission PUBLIC opencv_core opencv_imgproc)

# The core closed on the simulator core (the mission and the navigator, no ROS), and how a
# mission's tables are scored against the world: for the evaluation, the tests, the benchmarks.
add_library(assignment1_eval src/eval/closed_loop.cpp src/eval/scoring.cpp)
target_include_directories(assignment1_eval PUBLIC include)
target_link_libraries(assignment1_eval PUBLIC assignment1_mission assignment1_nav assignment1_sim)

# ---- nodes: translate messages and parameters ----
include_directories(include ${catkin_INCLUDE_DIRS})

# The one place where core value types become messages and back; the mission's own types
# apart, so that a node without the mission (the simulator) links neither it nor OpenCV.
add_library(assignment1_ros_conversions src/ros/conversions.cpp)
target_link_libraries(assignment1_ros_conversions ${roscpp_LIBRARIES} ${tf2_LIBRARIES})
add_library(assignment1_ros_mission_conversions src/ros/mission_conversions.cpp)
target_link_libraries(assignment1_ros_mission_conversions assignment1_ros_conversions assignment1_mission
  ${cv_bridge_LIBRARIES} opencv_core)
add_dependencies(assignment1_ros_mission_conversions ${PROJECT_NAME}_generate_messages_cpp)

# Each node's ROS side as a library, so that sim_stack can host several in one process. The
# simulator's links only what it uses: its memory is the libraries' it loads, mostly.
add_library(assignment1_simulator_node src/nodes/simulator_ros.cpp src/nodes/simulator_lockstep.cpp
  src/ros/simulator_config.cpp)
target_link_libraries(assignment1_simulator_node assignment1_sim assignment1_ros_conversions ${roscpp_LIBRARIES}
  ${roslib_LIBRARIES})
add_dependencies(assignment1_simulator_node ${PROJECT_NAME}_generate_messages_cpp)

add_library(assignment1_lockstep_participant src/ros/lockstep_participant.cpp)
target_link_libraries(assignment1_lockstep_participant ${catkin_LIBRARIES})
add_dependencies(assignment1_lockstep_participant ${PROJECT_NAME}_generate_messages_cpp)

add_library(assignment1_move_base_lite_node src/nodes/move_base_lite.cpp src/ros/move_base_lite_config.cpp
  src/ros/goal_sender_watch.cpp)
target_link_libraries(assignment1_move_base_lite_node assignment1_lockstep_participant assignment1_nav
  assignment1_ros_conversions ${catkin_LIBRARIES})
add_dependencies(assignment1_move_base_lite_node ${PROJECT_NAME}_generate_messages_cpp)

add_library(assignment1_server_node src/nodes/mission_server.cpp src/nodes/mission_server_pictures.cpp
  src/ros/server_config.cpp src/ros/server_tuning.cpp src/ros/mission_events.cpp)
target_link_libraries(assignment1_server_node assignment1_lockstep_participant assignment1_mission
  assignment1_ros_mission_conversions opencv_imgcodecs ${catkin_LIBRARIES})
add_dependencies(assignment1_server_node ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

add_executable(simulator src/nodes/simulator_node.cpp)
target_link_libraries(simulator assignment1_simulator_node)

add_executable(move_base_lite src/nodes/move_base_lite_node.cpp)
target_link_libraries(move_base_lite assignment1_move_base_lite_node)

# The chassis filter for a navigation stack that reads the raw scan (simulation.launch nav:=real).
add_executable(scan_self_filter src/nodes/scan_self_filter.cpp)
target_link_libraries(scan_self_filter assignment1_nav assignment1_ros_conversions ${catkin_LIBRARIES})

# The server under two names, one compiled main: `server` (server.launch), and the seed's
# `rosrun assignment1 assignment1_server`, whose node is /assignment1_server (the node is named
# after its executable) with the same defaults (config/server.yaml is loaded by server.launch only).
add_library(assignment1_server_main OBJECT src/nodes/server_node.cpp)
add_dependencies(assignment1_server_main ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
add_executable(server $<TARGET_OBJECTS:assignment1_server_main>)
target_link_libraries(server assignment1_server_node)
add_executable(assignment1_server $<TARGET_OBJECTS:assignment1_server_main>)
target_link_libraries(assignment1_server assignment1_server_node)

# The simulator with move_base_lite and the server in one process (doc/sim_stack.md,
# "One process").
add_executable(sim_stack src/nodes/sim_stack_node.cpp)
target_link_libraries(sim_stack assignment1_simulator_node assignment1_move_base_lite_node assignment1_server_node)

catkin_install_python(PROGRAMS scripts/client scripts/assignment1_client scripts/sim_monitor scripts/evaluate scripts/check_nav scripts/run_mission
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS assignment1_sim assignment1_nav assignment1_mission assignment1_ros_conversions
  assignment1_ros_mission_conversions
  assignment1_simulator_node assignment1_lockstep_participant assignment1_move_base_lite_node assignment1_server_node
  simulator move_base_lite server assignment1_server sim_stack scan_self_filter
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/assignment1/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch worlds config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---- benchmarks: figures, never pass/fail ----
find_package(benchmark QUIET)
if(benchmark_FOUND)
  # Developer tools run from the workspace (tools/bench), never installed: catkin_lint skips this block.
  #catkin_lint: skip
  # Out of `all`: tools/bench builds them (the test command need not compile them).
  add_executable(sim_benchmark EXCLUDE_FROM_ALL bench/sim_benchmark.cpp)
  target_link_libraries(sim_benchmark assignment1_sim benchmark::benchmark)
  target_compile_definitions(sim_benchmark PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  add_executable(nav_benchmark EXCLUDE_FROM_ALL bench/nav_benchmark.cpp)
  target_link_libraries(nav_benchmark assignment1_eval benchmark::benchmark)
  target_include_directories(nav_benchmark PRIVATE test)
  target_compile_definitions(nav_benchmark PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  add_executable(mission_benchmark EXCLUDE_FROM_ALL bench/mission_benchmark.cpp)
  target_link_libraries(mission_benchmark assignment1_eval benchmark::benchmark)
  target_include_directories(mission_benchmark PRIVATE test)
  target_compile_definitions(mission_benchmark PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
endif()

# ---- tests ----
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(test_sim_core
    test/unit/test_world.cpp test/unit/test_world_fuzz.cpp test/unit/test_scene.cpp test/unit/test_kinematics.cpp
    test/unit/test_simulation.cpp test/unit/test_nav.cpp test/unit/test_mission.cpp test/unit/test_cluster_plot.cpp
    test/unit/test_mission_stages.cpp test/unit/test_live_tuning.cpp test/unit/test_scan_check.cpp test/unit/test_lockstep.cpp
    test/unit/test_twist_mux.cpp test/unit/test_map_file.cpp test/unit/test_seed_detector.cpp test/unit/main.cpp)
  target_include_directories(test_sim_core PRIVATE test)
  if(NOT TARGET test_sim_core)
    message(FATAL_ERROR "gtest not found: install libgtest-dev (tests would be skipped silently)")
  endif()
  target_link_libraries(test_sim_core assignment1_eval)
  # Its 16 files in batches of 8: each compiles gtest's and the core's headers once a batch.
  set_target_properties(test_sim_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_compile_definitions(test_sim_core PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  catkin_add_gtest(test_move_base_layout test/unit/test_move_base_layout.cpp test/unit/main.cpp)
  target_link_libraries(test_move_base_layout assignment1_nav)
  catkin_add_gtest(test_self_filter test/unit/test_self_filter.cpp test/unit/main.cpp)
  target_link_libraries(test_self_filter assignment1_nav assignment1_sim)
  target_compile_definitions(test_self_filter PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  catkin_add_gtest(test_conversions test/unit/test_conversions.cpp test/unit/test_mission_events.cpp
    test/unit/main.cpp)
  target_link_libraries(test_conversions assignment1_server_node)
  # Live tuning: the .cfg's defaults are the C++ ones (no master needed).
  catkin_add_gtest(test_tuning test/unit/test_tuning.cpp test/unit/main.cpp)
  target_link_libraries(test_tuning assignment1_server_node)
  add_dependencies(test_tuning ${PROJECT_NAME}_gencfg)

  # The Python package on plain data: argument parsing, table scoring, the feedback texts
  # against mission.h, and rospy's transport as bus.sender_of reads it.
  # A test of its own per file, so that ctest runs them side by side.
  file(GLOB python_tests RELATIVE "${PROJECT_SOURCE_DIR}" CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/test/python/test_*.py")
  foreach(python_test ${python_tests})
    catkin_add_nosetests(${python_test})
  endforeach()

  add_rostest(test/ros/simulator.test)
  add_rostest(test/ros/move_base_lite.test)
  add_rostest(test/ros/lockstep_inputs.test)
  add_rostest(test/ros/move_base_lite_paced.test)
  add_rostest(test/ros/mission.test)
  add_rostest(test/ros/server_alone.test)
  add_rostest(test/ros/client.test)
  add_rostest(test/ros/first_feedback.test)
  add_rostest(test/ros/lockstep_protocol.test)
  add_rostest(test/ros/lockstep_mission.test)
  add_rostest(test/ros/mission_launch.test)
  add_rostest(test/ros/defaults.test)
  add_rostest(test/ros/unknown_params.test)
  add_rostest(test/ros/move_base_config.test)
  add_rostest(test/ros/faults.test)
  add_rostest(test/ros/clock_faults.test)
  add_rostest(test/ros/sender_faults.test)
  add_rostest(test/ros/scan_self_filter.test)
  add_rostest(test/ros/nav_real.test)
  add_rostest(test/ros/reconfigure.test)
  add_rostest(test/ros/tiago_code.test)
  add_rostest(test/ros/map_file.test)
  add_rostest(test/ros/server_eval.test)
  # The .cfg's ranges are readServerConfig's: each bound accepted, just past it refused.
  add_rostest_gtest(test_tuning_ranges test/ros/tuning_ranges.test test/ros/test_tuning_ranges.cpp)
  target_include_directories(test_tuning_ranges PRIVATE src/nodes)
  target_link_libraries(test_tuning_ranges assignment1_server_node ${catkin_LIBRARIES})
  add_dependencies(test_tuning_ranges ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  # The documentation (doc/tests.md "The documentation checks"): the tables of doc/ generated from
  # config/*.yaml and launch/*.launch still what those files give, every key in its table, every
  # relative link of README.md and doc/*.md pointing somewhere. Writes its own result file.
  catkin_run_tests_target(docs param_docs docs-param_docs.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/param_docs --check --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/docs-param_docs.xml")
endif()

# ---- world generator: a ROS-free core library, a plain command and its unit test ----
# (doc/worlds.md, "World generator"). Kept in one block; the library is not exported (nothing
# outside this package needs it), and the command is a package executable, so `rosrun` finds it.
add_library(assignment1_worldgen src/worldgen/world_generator.cpp src/worldgen/layout.cpp
  src/worldgen/furniture_and_tables.cpp src/worldgen/checks.cpp)
target_include_directories(assignment1_worldgen PUBLIC include)
target_link_libraries(assignment1_worldgen PUBLIC assignment1_sim assignment1_nav)
add_executable(generate_world src/tools/generate_world.cpp)
target_link_libraries(generate_world assignment1_worldgen)
# The mission over generated worlds, in-process on the code the nodes run (doc/evaluation.md,
# "The evaluate command").
find_package(Threads REQUIRED)
add_executable(evaluate_worlds src/tools/evaluate_worlds.cpp)
target_link_libraries(evaluate_worlds assignment1_eval assignment1_worldgen Threads::Threads)
install(TARGETS assignment1_worldgen assignment1_eval generate_world evaluate_worlds
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_worldgen test/unit/test_world_generator.cpp test/unit/test_scoring.cpp test/unit/main.cpp)
  target_link_libraries(test_worldgen assignment1_worldgen assignment1_eval)
  target_include_directories(test_worldgen PRIVATE test)
  target_compile_definitions(test_worldgen PRIVATE WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  # The corridor law on generated worlds, closed on the simulator core.
  catkin_add_gtest(test_corridor_family test/unit/test_corridor_family.cpp test/unit/main.cpp)
  target_include_directories(test_corridor_family PRIVATE test)
  target_link_libraries(test_corridor_family assignment1_worldgen assignment1_eval)
  # The whole mission on 20 generated worlds it was not tuned on (doc/evaluation.md).
  catkin_add_gtest(test_mission_worlds test/unit/test_mission_worlds.cpp test/unit/main.cpp)
  target_include_directories(test_mission_worlds PRIVATE test)
  target_link_libraries(test_mission_worlds assignment1_eval assignment1_worldgen assignment1_mission)
  # The table detector on generated worlds: a regression test and its figures
  # (doc/server.md, "Detector figures").
  catkin_add_gtest(test_detector_worlds test/unit/test_detector_worlds.cpp test/unit/main.cpp)
  target_include_directories(test_detector_worlds PRIVATE test)
  target_link_libraries(test_detector_worlds assignment1_worldgen assignment1_eval)

  # tools/test runs the tests in parallel through ctest (doc/tests.md, "What tools/test does"):
  # each with a ROS_HOME of its own (its logs, the server's picture, rospack's cache), and the
  # longest first: COST is a test's seconds alone on an idle 2-core machine, for a first run;
  # ctest keeps what it measures for the next ones.
  set(TEST_SECONDS rostest_test_ros_server_eval.test 75 rostest_test_ros_client.test 60
    rostest_test_ros_lockstep_mission.test 50 rostest_test_ros_first_feedback.test 45
    rostest_test_ros_mission_launch.test 44 gtest_test_sim_core 35 nosetests_test.python.test_dask_cluster.py 60
    rostest_test_ros_server_alone.test 29 rostest_test_ros_clock_faults.test 25 rostest_test_ros_simulator.test 24
    rostest_test_ros_mission.test 22 rostest_test_ros_move_base_lite.test 15 rostest_test_ros_tiago_code.test 12
    gtest_test_corridor_family 10 rostest_test_ros_sender_faults.test 9)
  get_property(all_tests DIRECTORY PROPERTY TESTS)
  foreach(test ${all_tests})
    string(REGEX REPLACE "^_ctest_${PROJECT_NAME}_" "" name "${test}")
    set(home "${CMAKE_CURRENT_BINARY_DIR}/test_homes/${name}")
    file(MAKE_DIRECTORY "${home}")
    list(FIND TEST_SECONDS "${name}" at)
    set(cost 5)
    if(at GREATER -1)
      math(EXPR at "${at} + 1")
      list(GET TEST_SECONDS ${at} cost)
    endif()
    set_tests_properties(${test} PROPERTIES COST ${cost} ENVIRONMENT "ROS_HOME=${home};ROS_LOG_DIR=${home}/log")
  endforeach()

  # A developer tool run from the workspace, never installed: catkin_lint skips the rest.
  #catkin_lint: skip
  add_executable(detector_eval EXCLUDE_FROM_ALL bench/detector_eval.cpp)  # built by tools/bench
  target_include_directories(detector_eval PRIVATE test)
  target_link_libraries(detector_eval assignment1_worldgen assignment1_eval)
endif()

# ---- the ROS side's optimisation ----
# In Release the nodes, their ROS helpers and the tests compile at -O2, the core libraries at
# CMake's -O3: -O3 spends 1.5x the compile time on ROS's templates (mission_server.cpp: 29 s of
# CPU against 19 s) in code that only translates messages, and the core's results are the same
# bits at either level (no -ffast-math: the compiler may not reorder floating-point sums).
set(ROS_SIDE_TARGETS assignment1_ros_conversions assignment1_ros_mission_conversions assignment1_simulator_node
  assignment1_lockstep_participant assignment1_move_base_lite_node assignment1_server_node assignment1_server_main
  simulator move_base_lite scan_self_filter server assignment1_server sim_stack)
if(CATKIN_ENABLE_TESTING)
  list(APPEND ROS_SIDE_TARGETS test_sim_core test_move_base_layout test_self_filter test_conversions test_tuning
    test_tuning_ranges test_worldgen test_corridor_family test_mission_worlds test_detector_worlds)
endif()
foreach(target ${ROS_SIDE_TARGETS})
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O2>)
endforeach()
