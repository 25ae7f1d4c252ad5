// simulator: the stage-like simulator node (see simulator_ros.h).
#include <ros/ros.h>

#include <csignal>
#include <cstdio>

#include "simulator_ros.h"

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);  // log lines appear as they happen, also under roslaunch
  ros::init(assignment1::simulatorRemappings(argc, argv), "simulator", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, [](int) { assignment1::SimulatorNode::requestStop(); });
  assignment1::ParamReader params(ros::NodeHandle("~"));
  const assignment1::SimulatorConfig config = assignment1::readSimulatorConfig(params);
  if (params.failed()) return 1;
  std::unique_ptr<assignment1::sim::Simulation> sim = assignment1::loadSimulation(config);
  if (!sim) return 1;
  assignment1::SimulatorNode node(config, std::move(sim));
  return node.run();
}
