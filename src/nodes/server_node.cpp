// server: the mission's action server node (see mission_server.h).
#include <ros/ros.h>

#include <cstdio>

#include "mission_server.h"

#ifndef SERVER_NODE_NAME
#define SERVER_NODE_NAME "server"  // assignment1_server: the seed's name (CMakeLists.txt)
#endif

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, SERVER_NODE_NAME);
  assignment1::ParamReader params(ros::NodeHandle("~"));
  const assignment1::ServerConfig config = assignment1::readServerConfig(params);
  if (params.failed()) return 1;
  assignment1::MissionServer server(config);
  // One thread: lockstep counts a message as handled once the callbacks before it have run.
  ros::AsyncSpinner spinner(1);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
