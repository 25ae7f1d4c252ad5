// Global planning: A* over the costmap, 8-connected, paying for inflated cells so paths keep
// to the middle of corridors and doorways.
#pragma once

#include <string>
#include <vector>

#include "assignment1/nav/costmap.h"

namespace assignment1::nav {

struct PlannerConfig {
  double cost_factor = 3.0;          // a cell at kMaxInflated costs (1 + cost_factor) times its length
  double start_escape_radius = 0.5;  // m: a start inside the lethal zone may step out this far
};

struct PlanResult {
  enum class Status { kOk, kStartOutsideMap, kGoalOutsideMap, kGoalBlocked, kNoPath };
  Status status = Status::kNoPath;
  std::vector<Vec2> path;  // from start to goal, map frame; first = start, last = goal
  std::string reason;      // why, when status != kOk
};

/// Checks the goal alone (used before planning): inside the map and not lethal.
PlanResult checkGoal(const Costmap& costmap, Vec2 goal);

PlanResult plan(const Costmap& costmap, Vec2 start, Vec2 goal, const PlannerConfig& config = {});

}  // namespace assignment1::nav
