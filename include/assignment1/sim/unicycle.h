// Differential-drive (unicycle) kinematics with velocity and acceleration limits.
#pragma once

#include <string>

#include "assignment1/common/geometry.h"
#include "assignment1/common/twist.h"

namespace assignment1::sim {

struct UnicycleLimits {
  double max_vel_x = 1.0;      // m/s forward
  double min_vel_x = -0.5;     // m/s (negative: reverse allowed)
  double max_vel_theta = 1.5;  // rad/s, either direction
  double acc_lim_x = 2.5;      // m/s^2: the base's own limits; controllers ask for less
  double acc_lim_theta = 3.2;  // rad/s^2
};

/// Empty when usable, else the reason.
std::string validate(const UnicycleLimits& l);

/// The twist reached after `dt` when `command` is asked from `current` under `limits`.
Twist applyLimits(const Twist& command, const Twist& current, const UnicycleLimits& limits, double dt);

/// Exact integration of a constant twist over dt (a circular arc, or a line when w = 0).
Pose2D integrate(const Pose2D& pose, const Twist& twist, double dt);

}  // namespace assignment1::sim
