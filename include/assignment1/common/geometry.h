// Plain 2D geometry shared by every core library: poses, angles, polar <-> Cartesian.
// No ROS in here, so the algorithms that use it are testable on plain data.
#pragma once

#include <cmath>

namespace assignment1 {

constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to (-pi, pi].
inline double normalizeAngle(double a) {
  a = std::remainder(a, 2.0 * kPi);  // result in [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }  // metres: no overflow to fear

/// A planar pose: position in metres, heading in radians (REP 103: x forward, CCW positive).
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Vec2 position() const { return {x, y}; }
  /// Maps a point given in this pose's frame into the parent frame.
  Vec2 transform(Vec2 p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * p.x - s * p.y, y + s * p.x + c * p.y};
  }
  /// Composition: this * other (other expressed in this pose's frame).
  Pose2D compose(const Pose2D& o) const {
    const Vec2 p = transform({o.x, o.y});
    return {p.x, p.y, normalizeAngle(yaw + o.yaw)};
  }
  Pose2D inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {-c * x - s * y, s * x - c * y, normalizeAngle(-yaw)};
  }
};

/// A range reading at a bearing, in the sensor's frame.
inline Vec2 polarToCartesian(double range, double bearing) {
  return {range * std::cos(bearing), range * std::sin(bearing)};
}

inline bool isFinite(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

}  // namespace assignment1
