// A laser scan as plain data, in the laser's own frame: what the simulator's laser produces
// and what the navigation and mission algorithms read. No ROS: the nodes convert.
#pragma once

#include <cmath>
#include <vector>

#include "assignment1/common/geometry.h"

namespace assignment1 {

struct Scan {
  double stamp = 0.0;            // s, time of the first beam
  double angle_min = 0.0;        // rad, bearing of beam 0
  double angle_increment = 0.0;  // rad between beams
  double range_min = 0.0;        // m
  double range_max = 0.0;        // m
  std::vector<float> ranges;     // REP 117: +inf no return, -inf closer than range_min, NaN unknown

  double bearing(size_t i) const { return angle_min + double(i) * angle_increment; }
  /// A usable return: finite and within [range_min, range_max].
  bool valid(size_t i) const {
    const float r = ranges[i];
    return std::isfinite(r) && r >= range_min && r <= range_max;
  }
  Vec2 point(size_t i) const { return polarToCartesian(ranges[i], bearing(i)); }
};

}  // namespace assignment1
