// The simulator node's parameters (config/simulator.yaml, doc/simulator.md): read, checked and
// turned into the world to simulate. The node itself is src/nodes/simulator_ros.*.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "assignment1/ros/param_reader.h"
#include "assignment1/sim/simulation.h"

namespace assignment1 {

struct SimulatorFrames {
  std::string map = "map";
  std::string odom = "odom";
  std::string base_footprint = "base_footprint";
  std::string base_link = "base_link";
  std::string laser = "base_laser_link";
};

struct SimulatorConfig {
  std::string world = "robotics_library";  // a name in worlds/ or a path to a world file
  std::string world_path;                  // the file `world` names
  double real_time_factor = 1.0;           // 0: as fast as possible
  bool lockstep = false;                   // sim time waits for the participants (doc/lockstep.md)
  double lockstep_idle_rtf = 1.0;          // lockstep with no participant asking for time: sim time runs at
                                           //   this real-time factor for the nodes that take no part; 0: stands still
  double lockstep_timeout = 2.0;           // wall s a participant may keep sim time waiting before it is dropped
  std::vector<std::string> lockstep_wait_for;  // sim time stands still until these nodes have joined
  double odom_rate = 50.0;                     // Hz of sim time
  double base_link_height = 0.0985;
  double map_resolution = 0.05, map_margin = 0.5;
  std::string map_file;  // a map_server map file to publish on /map instead of the world's walls
  double variance_xy = 1e-4, variance_yaw = 1e-3;
  SimulatorFrames frames;
  // ~start_x, ~start_y, ~start_yaw: each one given replaces that part of the world's start (NaN: not given)
  double start_x = NAN, start_y = NAN, start_yaw = NAN;
  sim::SimulationConfig sim;
};

/// Every private parameter of the simulator, with its default (config/simulator.yaml lists them).
SimulatorConfig readSimulatorConfig(ParamReader& params);

/// The world file with the ~start_* overrides, simulated; logs what it loaded. Null (and a
/// fatal line logged) when the world cannot be loaded or simulated.
std::unique_ptr<sim::Simulation> loadSimulation(const SimulatorConfig& config);

}  // namespace assignment1
