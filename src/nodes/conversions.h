// Planar poses to and from ROS messages, shared by the nodes.
#pragma once

#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>

#include <cmath>

#include "assignment1/common/geometry.h"

namespace assignment1 {

inline geometry_msgs::Quaternion toQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

/// The rotation about z of a quaternion (its yaw, REP 103).
inline double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

inline Pose2D toPose2D(const geometry_msgs::Transform& t) {
  return {t.translation.x, t.translation.y, yawOf(t.rotation)};
}

}  // namespace assignment1
