// move_base_lite's parameters (config/move_base_lite.yaml, doc/move_base_lite.md), in its own
// flat layout or in move_base's (doc/move_base_lite.md "Two parameter layouts"). The node
// itself is src/nodes/move_base_lite.*.
#pragma once

#include <string>

#include "assignment1/nav/costmap.h"
#include "assignment1/nav/navigator.h"
#include "assignment1/ros/lockstep_participant.h"
#include "assignment1/ros/param_reader.h"

namespace assignment1 {

struct MoveBaseLiteConfig {
  double controller_frequency = 20.0;
  double scan_timeout = 1.0;         // s: an older scan is stale, the robot stops
  double sender_check_period = 1.0;  // wall s between checks that the goal's sender is still in the graph; 0: never
  double map_timeout = 10.0;         // s: how long a goal waits for the first map
  std::string global_frame = "map", robot_base_frame = "base_footprint";
  LockstepMode lockstep_mode = LockstepMode::kFollow;  // ~lockstep: true, false, auto (doc/lockstep.md, "Parameters")
  bool lockstep = false;                               // taking part (lockstep_mode resolved when the node starts)
  nav::CostmapConfig costmap;
  nav::NavigatorConfig navigator;
};

/// Every private parameter of move_base_lite, with its default (config/move_base_lite.yaml lists them).
MoveBaseLiteConfig readMoveBaseLiteConfig(ParamReader& params);

}  // namespace assignment1
