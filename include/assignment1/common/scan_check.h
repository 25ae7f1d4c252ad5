// Whether a laser scan's geometry can be trusted, before any algorithm reads it: a scan
// whose ranges do not fit its angles would put every return at a wrong bearing.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "assignment1/common/format.h"
#include "assignment1/common/geometry.h"

namespace assignment1 {

/// Why a scan with this geometry must be dropped ("" when it is usable). The package's
/// algorithms read bearings counter-clockwise, as REP 103 and every common driver give them:
/// angle_increment > 0 and angle_max > angle_min; `count` ranges must cover angle_min ..
/// angle_max (one beam of slack either way, as drivers round the last one).
inline std::string scanGeometryProblem(double angle_min, double angle_max, double angle_increment, double range_min,
                                       double range_max, size_t count) {
  if (!std::isfinite(angle_min) || !std::isfinite(angle_max) || !std::isfinite(angle_increment))
    return "non-finite angles";
  if (!std::isfinite(range_min) || !std::isfinite(range_max)) return "non-finite range limits";
  if (!(angle_increment > 0.0)) return "angle_increment " + fixed(angle_increment, 6) + " is not positive";
  if (!(angle_max > angle_min)) return "angle_max is not above angle_min";
  if (angle_max - angle_min > 2.0 * kPi + angle_increment) return "the angles span more than a turn";
  if (!(range_min >= 0.0 && range_min < range_max)) return "range_min is not in [0, range_max)";
  if (count == 0) return "no ranges";
  const double beams = (angle_max - angle_min) / angle_increment + 1.0;
  if (std::abs(double(count) - beams) > 1.0 + 1e-6)
    return std::to_string(count) + " ranges for " + std::to_string(long(std::lround(beams))) + " angles";
  return "";
}

/// Why a scan's ranges must be dropped ("" when usable): all NaN (REP 117: no valid
/// measurement at all) says nothing, not "nothing here".
template <typename Ranges>
std::string scanRangesProblem(const Ranges& ranges) {
  for (const float r : ranges)
    if (!std::isnan(r)) return "";
  return "every range is NaN";
}

}  // namespace assignment1
