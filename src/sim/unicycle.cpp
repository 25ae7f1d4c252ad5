#include "assignment1/sim/unicycle.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace assignment1::sim {

std::string validate(const UnicycleLimits& l) {
  if (!(l.max_vel_x >= 0.0 && l.min_vel_x <= 0.0)) return "need min_vel_x <= 0 <= max_vel_x";
  if (!(l.max_vel_theta >= 0.0)) return "max_vel_theta must be >= 0";
  if (!(l.acc_lim_x > 0.0 && l.acc_lim_theta > 0.0)) return "acceleration limits must be > 0";
  return "";
}

namespace {
double approach(double target, double current, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

Twist applyLimits(const Twist& command, const Twist& current, const UnicycleLimits& l, double dt) {
  const double v = std::clamp(command.v, l.min_vel_x, l.max_vel_x);
  const double w = std::clamp(command.w, -l.max_vel_theta, l.max_vel_theta);
  return {approach(v, current.v, l.acc_lim_x * dt), approach(w, current.w, l.acc_lim_theta * dt)};
}

Pose2D integrate(const Pose2D& p, const Twist& t, double dt) {
  const double dth = t.w * dt;
  if (std::abs(dth) < 1e-9) {
    const double mid = p.yaw + 0.5 * dth;
    return {p.x + t.v * dt * std::cos(mid), p.y + t.v * dt * std::sin(mid), normalizeAngle(p.yaw + dth)};
  }
  const double r = t.v / t.w;
  return {p.x + r * (std::sin(p.yaw + dth) - std::sin(p.yaw)), p.y - r * (std::cos(p.yaw + dth) - std::cos(p.yaw)),
          normalizeAngle(p.yaw + dth)};
}

}  // namespace assignment1::sim
