// move_base_lite: a minimal stand-in for move_base (see move_base_lite.h).
#include <ros/ros.h>

#include <cstdio>

#include "move_base_lite.h"

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "move_base");
  assignment1::ParamReader params(ros::NodeHandle("~"));
  const assignment1::MoveBaseLiteConfig config = assignment1::readMoveBaseLiteConfig(params);
  if (params.failed()) return 1;
  assignment1::MoveBaseLite node(config);
  ros::spin();
  return 0;
}
