// A laser scan as plain data, in the laser's own frame: what the mission's algorithms read.
#pragma once

#include <cmath>
#include <vector>

#include "assignment1/common/geometry.h"

namespace assignment1::mission {

struct Scan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;

  double bearing(size_t i) const { return angle_min + double(i) * angle_increment; }
  /// A usable return: finite and within [range_min, range_max].
  bool valid(size_t i) const {
    const float r = ranges[i];
    return std::isfinite(r) && r >= range_min && r <= range_max;
  }
  Vec2 point(size_t i) const { return polarToCartesian(ranges[i], bearing(i)); }
};

}  // namespace assignment1::mission
