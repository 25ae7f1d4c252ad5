// server: the mission's action server node (see mission_server.h).
#include <ros/ros.h>

#include <cstdio>
#include <string>

#include "mission_server.h"

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  // Named after the executable: `server`, or the seed's `assignment1_server` (CMakeLists.txt).
  const std::string exe = argv[0];
  const std::string name = exe.substr(exe.find_last_of('/') + 1);
  ros::init(argc, argv, name == "assignment1_server" ? name : "server");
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
