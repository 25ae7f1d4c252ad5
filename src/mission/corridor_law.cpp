#include "assignment1/mission/corridor_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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
  out->z_rot_counterclockwise =
      std::isfinite(right_range) && on_path(right_point) ? c.avoidance_gain / right_range : 0.0;
  out->z_rot_clockwise = std::isfinite(left_range) && on_path(left_point) ? -c.avoidance_gain / left_range : 0.0;
}
}  // namespace

const char* modeName(CorridorLawConfig::Mode mode) {
  return mode == CorridorLawConfig::Mode::kReport ? "report" : "centering";
}

bool parseMode(const std::string& name, CorridorLawConfig::Mode* mode) {
  for (const auto m : {CorridorLawConfig::Mode::kCentering, CorridorLawConfig::Mode::kReport})
    if (name == modeName(m)) return *mode = m, true;
  return false;
}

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
  if (restart_derivative_) prev_error_ = out.error;
  restart_derivative_ = false;
  out.prev_error = prev_error_;
  out.proportional = config_.kp * out.error;
  out.derivative = -config_.kd * (out.error - prev_error_);
  out.angular = out.proportional + out.derivative;
  if (config_.mode == CorridorLawConfig::Mode::kCentering) {
    const double limited = std::clamp(out.angular, -config_.max_angular_velocity, config_.max_angular_velocity);
    out.saturated = limited != out.angular;
    out.angular = limited;
  }
  out.linear = config_.linear_velocity;
  prev_error_ = out.error;
  return out;
}

void CorridorLaw::setConfig(const CorridorLawConfig& c) {
  const CorridorLawConfig& o = config_;
  // Only kp, kd, linear_velocity and max_angular_velocity act after the error is formed.
  const bool same_error = c.mode == o.mode && c.ignored_beams == o.ignored_beams && c.collision_x == o.collision_x &&
                          c.collision_y == o.collision_y && c.avoidance_gain == o.avoidance_gain &&
                          c.centering_gain == o.centering_gain && c.centering_max_width == o.centering_max_width &&
                          c.path_length == o.path_length && c.path_half_width == o.path_half_width &&
                          c.laser_offset == o.laser_offset && c.heading_gain == o.heading_gain &&
                          c.side_sector_min == o.side_sector_min && c.side_sector_max == o.side_sector_max &&
                          c.max_goal_angle == o.max_goal_angle;
  if (!same_error) restart_derivative_ = true;
  config_ = c;
}

CorridorCommand CorridorLaw::report(const Scan& scan) {
  CorridorCommand out;
  reportTerms(scan, config_, &out);
  // error = goal_angle + z_rot_clockwise + z_rot_counterclockwise, the report's equation (2).
  out.heading = out.goal_angle;
  out.error = out.heading + out.z_rot_clockwise + out.z_rot_counterclockwise;
  return out;
}

// The goal the robot can drive straight to: of the bearings (from the robot's centre, which
// it turns about) along which its disc, driving straight, would meet no return within
// path_length - the report's collision path, swept along that bearing -, the one nearest to
// the farthest reading's. The report's farthest reading, seen at a steep angle through a
// doorway or past the end of a corridor wall, is not reachable while the edge is in the way;
// this one leads past the edge instead. When no bearing is clear: the farthest reading.
double clearGoalAngle(const Scan& scan, const CorridorLawConfig& c, double farthest, bool* clear) {
  const int n = int(scan.ranges.size());
  const int lo = std::min(c.ignored_beams, n), hi = std::max(lo, n - c.ignored_beams);
  std::vector<Vec2> points;     // the returns, in the robot's frame (the laser is laser_offset ahead)
  std::vector<int> candidates;  // beams that reach at least path_length
  for (int i = lo; i < hi; ++i) {
    if (!scan.valid(size_t(i))) continue;
    points.push_back(scan.point(size_t(i)) + Vec2{c.laser_offset, 0.0});
    if (scan.ranges[size_t(i)] >= c.path_length) candidates.push_back(int(points.size()) - 1);
  }
  const Vec2 goal = polarToCartesian(1.0, farthest) + Vec2{c.laser_offset, 0.0};
  const double goal_bearing = std::atan2(goal.y, goal.x);
  std::vector<std::pair<double, double>> order;  // (how far off the goal, bearing)
  for (const int k : candidates) {
    const double b = std::atan2(points[size_t(k)].y, points[size_t(k)].x);
    order.emplace_back(std::abs(b - goal_bearing), b);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [off, b] : order) {
    const double cb = std::cos(b), sb = std::sin(b);
    bool blocked = false;
    for (const Vec2& p : points) {
      const double along = p.x * cb + p.y * sb;
      if (along > 0.0 && along <= c.path_length && std::abs(p.y * cb - p.x * sb) < c.path_half_width) {
        blocked = true;
        break;
      }
    }
    if (!blocked) {
      *clear = true;
      return b;
    }
  }
  *clear = false;
  return farthest;
}

CorridorCommand CorridorLaw::centering(const Scan& scan) {
  CorridorCommand out;
  reportTerms(scan, config_, &out);
  sideDistances(scan, config_.ignored_beams, config_.side_sector_min, config_.side_sector_max, &out.left, &out.right);
  // Head for the farthest return the robot can drive straight to, no more sharply than
  // max_goal_angle.
  out.goal_angle = clearGoalAngle(scan, config_, out.goal_angle, &out.goal_clear);
  out.heading = config_.heading_gain * std::clamp(out.goal_angle, -config_.max_goal_angle, config_.max_goal_angle);
  // Between two walls, steer to the middle: the offset from it as a share of the half-width
  // (-1 at the right wall, +1 at the left), so the gain means the same in any corridor.
  const bool between_walls =
      std::isfinite(out.left) && std::isfinite(out.right) && out.left + out.right < config_.centering_max_width;
  out.centering = between_walls ? config_.centering_gain * (out.left - out.right) / (out.left + out.right) : 0.0;
  out.error = out.heading + out.centering + out.z_rot_clockwise + out.z_rot_counterclockwise;
  return out;
}

bool CorridorEndDetector::update(const Scan& scan) {
  if (done_) return true;
  double left, right;
  sideDistances(scan, config_.ignored_beams, config_.side_sector_min, config_.side_sector_max, &left, &right);
  // The measured width, not each side: a robot off the middle of a wide corridor is in it too.
  const bool near = left + right < config_.max_width;
  const bool far = left > config_.far && right > config_.far;
  // One side open and the other near: a robot that turned at the mouth towards the open side
  // keeps the entry wall's corner in view; wide enough for long enough is the end too.
  const bool wide = left + right > config_.exit_width;
  near_count_ = near ? near_count_ + 1 : 0;
  far_count_ = far ? far_count_ + 1 : 0;
  wide_count_ = wide ? wide_count_ + 1 : 0;
  if (near_count_ >= config_.enter_scans) in_corridor_ = true;
  if (in_corridor_ && (far_count_ >= config_.exit_scans || wide_count_ >= config_.exit_wide_scans)) done_ = true;
  return done_;
}

}  // namespace assignment1::mission
