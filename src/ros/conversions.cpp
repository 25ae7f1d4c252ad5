#include "assignment1/ros/conversions.h"

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace assignment1::ros_conversions {

geometry_msgs::Quaternion toQuaternionMsg(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  return tf2::toMsg(q);
}

double yawOf(const geometry_msgs::Quaternion& q) { return tf2::getYaw(q); }

Pose2D toPose2D(const geometry_msgs::Transform& t) { return {t.translation.x, t.translation.y, yawOf(t.rotation)}; }

Pose2D toPose2D(const geometry_msgs::Pose& p) { return {p.position.x, p.position.y, yawOf(p.orientation)}; }

geometry_msgs::Pose toPoseMsg(const Pose2D& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.orientation = toQuaternionMsg(p.yaw);
  return m;
}

geometry_msgs::Transform toTransformMsg(const Pose2D& p) {
  geometry_msgs::Transform m;
  m.translation.x = p.x;
  m.translation.y = p.y;
  m.rotation = toQuaternionMsg(p.yaw);
  return m;
}

Twist toTwist(const geometry_msgs::Twist& t) { return {t.linear.x, t.angular.z}; }

geometry_msgs::Twist toTwistMsg(const Twist& t) {
  geometry_msgs::Twist m;
  m.linear.x = t.v;
  m.angular.z = t.w;
  return m;
}

Scan toScan(const sensor_msgs::LaserScan& m) {
  Scan s;
  s.stamp = m.header.stamp.toSec();
  s.angle_min = m.angle_min;
  s.angle_increment = m.angle_increment;
  s.range_min = m.range_min;
  s.range_max = m.range_max;
  s.ranges = m.ranges;
  return s;
}

std::string scanProblem(const sensor_msgs::LaserScan& m) {
  const std::string geometry =
      scanGeometryProblem(m.angle_min, m.angle_max, m.angle_increment, m.range_min, m.range_max, m.ranges.size());
  return geometry.empty() ? scanRangesProblem(m.ranges) : geometry;
}

std::string scanProblem(const sensor_msgs::LaserScan& m, const tf2::BufferCore& tf) {
  std::string why = scanProblem(m);
  // tf2 strips a legacy leading '/' when it looks frames up: so does this check.
  const std::string& frame = m.header.frame_id;
  const std::string bare = !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
  if (why.empty() && !tf._frameExists(bare)) why = "frame '" + frame + "' is unknown to tf";
  return why;
}

sensor_msgs::LaserScan toLaserScanMsg(const Scan& s) {
  sensor_msgs::LaserScan m;
  m.angle_min = float(s.angle_min);
  m.angle_increment = float(s.angle_increment);
  m.angle_max = float(s.angle_min + double(s.ranges.empty() ? 0 : s.ranges.size() - 1) * s.angle_increment);
  m.range_min = float(s.range_min);
  m.range_max = float(s.range_max);
  m.ranges = s.ranges;
  return m;
}

Grid toGrid(const nav_msgs::OccupancyGrid& m) {
  Grid g;
  g.width = int(m.info.width);
  g.height = int(m.info.height);
  g.resolution = m.info.resolution;
  g.origin = {m.info.origin.position.x, m.info.origin.position.y};
  g.cells = m.data;
  return g;
}

nav_msgs::OccupancyGrid toOccupancyGridMsg(const Grid& g) {
  nav_msgs::OccupancyGrid m;
  m.info.width = uint32_t(g.width);
  m.info.height = uint32_t(g.height);
  m.info.resolution = float(g.resolution);
  m.info.origin.position.x = g.origin.x;
  m.info.origin.position.y = g.origin.y;
  m.info.origin.orientation.w = 1.0;
  m.data = g.cells;
  return m;
}

std::string fromPathMsg(const nav_msgs::Path& m, const std::string& frame, std::vector<Vec2>* plan) {
  plan->clear();
  // A position in another frame cannot be measured against the robot's in `frame`.
  if (!m.poses.empty() && m.header.frame_id != frame)
    return "it is in '" + m.header.frame_id + "', not in '" + frame + "'";
  for (const geometry_msgs::PoseStamped& p : m.poses) {
    const Vec2 v{p.pose.position.x, p.pose.position.y};
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      plan->clear();
      return "a position is not finite";
    }
    plan->push_back(v);
  }
  return "";
}

nav_msgs::Path toPathMsg(const std::vector<Vec2>& path, const std_msgs::Header& header) {
  nav_msgs::Path m;
  m.header = header;
  for (const Vec2& p : path) {
    geometry_msgs::PoseStamped s;
    s.header = header;
    s.pose = toPoseMsg({p.x, p.y, 0.0});
    m.poses.push_back(s);
  }
  return m;
}

namespace {

bool isPlanarQuaternion(const geometry_msgs::Quaternion& q) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) return false;
  tf2::Quaternion t(q.x, q.y, q.z, q.w);
  if (t.length2() < 1e-6) return false;
  t.normalize();
  const tf2::Vector3 up = tf2::Matrix3x3(t) * tf2::Vector3(0, 0, 1);
  return std::abs(up.z() - 1.0) < 1e-3;
}

}  // namespace

std::string moveBaseGoalProblem(const move_base_msgs::MoveBaseGoal& goal, const std::string& global_frame) {
  if (!isPlanarQuaternion(goal.target_pose.pose.orientation))
    return "Aborting on goal because it was sent with an invalid quaternion";
  if (!std::isfinite(goal.target_pose.pose.position.x) || !std::isfinite(goal.target_pose.pose.position.y))
    return "Aborting on goal because its position is not a finite number";
  // tf2 would warn at every try for a whole second before failing on an empty frame.
  if (goal.target_pose.header.frame_id.empty())
    return "Aborting on goal because its target_pose has an empty frame_id (it should name a frame such as '" +
           global_frame + "')";
  return "";
}

}  // namespace assignment1::ros_conversions
