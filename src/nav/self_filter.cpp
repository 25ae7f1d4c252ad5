#include "assignment1/nav/self_filter.h"

#include <limits>

namespace assignment1::nav {

int filterSelfReturns(const Pose2D& laser_in_base, double radius, Scan* scan) {
  int replaced = 0;
  for (size_t i = 0; i < scan->ranges.size(); ++i) {
    // Only a return has an end point; +inf, -inf and NaN say nothing about the body.
    if (!scan->valid(i) || norm(laser_in_base.transform(scan->point(i))) > radius) continue;
    scan->ranges[i] = std::numeric_limits<float>::quiet_NaN();
    ++replaced;
  }
  return replaced;
}

}  // namespace assignment1::nav
