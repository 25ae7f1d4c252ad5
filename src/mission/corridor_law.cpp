#include "assignment1/mission/corridor_law.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace assignment1::mission {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The report's ingredients, shared by both modes: the angle of the farthest reading and the
// turns away from the closest point on each half when it is on the collision path.
void reportTerms(const Scan& scan, const CorridorLawConfig& c, CorridorCommand* out) {
  const int n = int(scan.ranges.size());
  const int lo = std::min(c.ignored_beams, n), hi = std::max(lo, n - c.ignored_beams), median = n / 2;
  double farthest = -1.0;
  for (int i = lo; i < hi; ++i)
    if (scan.valid(size_t(i)) && scan.ranges[size_t(i)] > farthest) {
      farthest = scan.ranges[size_t(i)];
      out->goal_angle = scan.bearing(size_t(i));
    }
  out->valid = farthest > 0.0;
  // Closest point of each half: right = beams lo .. median (y < 0), left = median .. hi.
  auto closest = [&](int from, int to, double* range, Vec2* point) {
    *range = kInf;
    for (int i = from; i < to; ++i)
      if (scan.valid(size_t(i)) && scan.ranges[size_t(i)] < *range) {
        *range = scan.ranges[size_t(i)];
        *point = scan.point(size_t(i));
      }
  };
  double right_range, left_range;
  Vec2 right_point, left_point;
  closest(lo, median, &right_range, &right_point);
  closest(median, hi, &left_range, &left_point);
  auto on_path = [&](const Vec2& p) { return std::abs(p.x) < c.collision_x && std::abs(p.y) < c.collision_y; };
  out->z_rot_counterclockwise = std::isfinite(right_range) && on_path(right_point) ? c.avoidance_gain / right_range : 0.0;
  out->z_rot_clockwise = std::isfinite(left_range) && on_path(left_point) ? -c.avoidance_gain / left_range : 0.0;
}
}  // namespace

void sideDistances(const Scan& scan, int ignored_beams, double sector_min, double sector_max, double* left,
                   double* right) {
  *left = *right = kInf;
  const int n = int(scan.ranges.size());
  for (int i = ignored_beams; i < n - ignored_beams; ++i) {
    if (!scan.valid(size_t(i))) continue;
    const double b = scan.bearing(size_t(i)), lateral = scan.ranges[size_t(i)] * std::abs(std::sin(b));
    if (b >= sector_min && b <= sector_max) *left = std::min(*left, lateral);
    if (-b >= sector_min && -b <= sector_max) *right = std::min(*right, lateral);
  }
}

CorridorCommand CorridorLaw::update(const Scan& scan) {
  CorridorCommand out = config_.mode == CorridorLawConfig::Mode::kReport ? report(scan) : centering(scan);
  if (!out.valid) {
    out.linear = out.angular = 0.0;  // nothing seen: do not drive blind
    return out;
  }
  // angular_z = kp * error - kd * (error - prev_error), the report's equation (3).
  out.angular = config_.kp * out.error - config_.kd * (out.error - prev_error_);
  if (config_.mode == CorridorLawConfig::Mode::kCentering)
    out.angular = std::clamp(out.angular, -config_.max_angular_velocity, config_.max_angular_velocity);
  out.linear = config_.linear_velocity;
  prev_error_ = out.error;
  return out;
}

CorridorCommand CorridorLaw::report(const Scan& scan) {
  CorridorCommand out;
  reportTerms(scan, config_, &out);
  // error = goal_angle + z_rot_clockwise + z_rot_counterclockwise, the report's equation (2).
  out.error = out.goal_angle + out.z_rot_clockwise + out.z_rot_counterclockwise;
  return out;
}

CorridorCommand CorridorLaw::centering(const Scan& scan) {
  CorridorCommand out;
  reportTerms(scan, config_, &out);
  sideDistances(scan, config_.ignored_beams, config_.side_sector_min, config_.side_sector_max, &out.left, &out.right);
  // Head for the far end, but no more sharply than max_goal_angle: a far reading seen at a
  // steep angle through a doorway would otherwise turn the robot into the door's edge.
  const double heading = config_.heading_gain * std::clamp(out.goal_angle, -config_.max_goal_angle, config_.max_goal_angle);
  // Between two walls, steer to the middle: half the difference of the side distances.
  const bool between_walls = std::isfinite(out.left) && std::isfinite(out.right) && out.left + out.right < 2.5;
  const double centering = between_walls ? config_.centering_gain * 0.5 * (out.left - out.right) : 0.0;
  out.error = heading + centering + out.z_rot_clockwise + out.z_rot_counterclockwise;
  return out;
}

bool CorridorEndDetector::update(const Scan& scan) {
  if (done_) return true;
  double left, right;
  sideDistances(scan, config_.ignored_beams, config_.side_sector_min, config_.side_sector_max, &left, &right);
  const bool near = left < config_.near && right < config_.near;
  const bool far = left > config_.far && right > config_.far;
  near_count_ = near ? near_count_ + 1 : 0;
  far_count_ = far ? far_count_ + 1 : 0;
  if (near_count_ >= config_.enter_scans) in_corridor_ = true;
  if (in_corridor_ && far_count_ >= config_.exit_scans) done_ = true;
  return done_;
}

}  // namespace assignment1::mission
