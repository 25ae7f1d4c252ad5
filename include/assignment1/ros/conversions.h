// The core's plain value types to and from ROS messages: the one place where the nodes
// translate (the mission's own types: mission_conversions.h). Rotations go through tf2's own
// conversions.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Header.h>
#include <tf2/buffer_core.h>

#include "assignment1/common/geometry.h"
#include "assignment1/common/grid.h"
#include "assignment1/common/scan.h"
#include "assignment1/common/scan_check.h"
#include "assignment1/common/twist.h"

namespace assignment1::ros_conversions {

/// A rotation about z by `yaw` (REP 103).
geometry_msgs::Quaternion toQuaternionMsg(double yaw);
/// The yaw of a rotation (its roll and pitch dropped), as tf2::getYaw computes it.
double yawOf(const geometry_msgs::Quaternion& q);

Pose2D toPose2D(const geometry_msgs::Transform& t);
Pose2D toPose2D(const geometry_msgs::Pose& p);
geometry_msgs::Pose toPoseMsg(const Pose2D& p);
geometry_msgs::Transform toTransformMsg(const Pose2D& p);

Twist toTwist(const geometry_msgs::Twist& t);
geometry_msgs::Twist toTwistMsg(const Twist& t);

/// The scan's geometry and ranges; the stamp in seconds of its clock.
Scan toScan(const sensor_msgs::LaserScan& m);
/// Why the scan must be dropped ("" when usable): its geometry or its ranges (scan_check.h).
std::string scanProblem(const sensor_msgs::LaserScan& m);
/// The same, and its frame must be one `tf` knows: every node that reads scans drops these.
std::string scanProblem(const sensor_msgs::LaserScan& m, const tf2::BufferCore& tf);
/// Fills everything but the header and the timing fields (time_increment, scan_time).
sensor_msgs::LaserScan toLaserScanMsg(const Scan& s);

/// The map's cells and geometry (the origin's rotation is not kept: check it with yawOf).
Grid toGrid(const nav_msgs::OccupancyGrid& m);
/// Fills info (but map_load_time) and data; the header is the caller's.
nav_msgs::OccupancyGrid toOccupancyGridMsg(const Grid& g);

/// A plan's positions into `plan`; or, with `plan` left empty, why it cannot be used: another
/// frame than `frame` (an empty plan may be in any), or a position that is not finite.
std::string fromPathMsg(const nav_msgs::Path& m, const std::string& frame, std::vector<Vec2>* plan);
/// The path's positions as poses (yaw 0), each with `header`.
nav_msgs::Path toPathMsg(const std::vector<Vec2>& path, const std_msgs::Header& header);
/// Why move_base refuses the goal before it looks at tf ("" when it does not): a quaternion that
/// is not finite, near zero or not about the vertical (move_base's test), a position that is
/// not finite, an empty frame (`global_frame` is named as the example).
std::string moveBaseGoalProblem(const move_base_msgs::MoveBaseGoal& goal, const std::string& global_frame);

}  // namespace assignment1::ros_conversions
