// A laser's returns off the robot's own body, removed before a costmap reads the scan: the
// rule move_base_lite applies inside its costmap (Costmap::updateFromScan), as a filter for a
// navigation stack that cannot apply it itself (the real move_base: costmap_2d would mark the
// chassis returns and inflate them over the robot).
#pragma once

#include "assignment1/common/geometry.h"
#include "assignment1/common/scan.h"

namespace assignment1::nav {

struct SelfFilterConfig {
  // move_base_lite never marks a return within robot_radius plus one map cell of the robot's
  // centre: 0.27 + 0.05 m with its defaults and the simulator's 0.05 m map.
  double radius = 0.32;
};

/// Replaces by NaN every valid return (Scan::valid) whose end lies within `radius` (inclusive)
/// of the robot's centre, given the laser's pose in the robot's base frame; every other range
/// is left as it is, bit for bit. NaN, as REP 117 says, is "no valid measurement": the beam
/// was stopped by the robot, so it says nothing of what lies beyond (+inf would say "free up to
/// range_max", and a costmap with inf_is_valid would clear cells the laser never saw).
/// Returns how many ranges it replaced.
int filterSelfReturns(const Pose2D& laser_in_base, double radius, Scan* scan);

}  // namespace assignment1::nav
