// The mission's value types to and from ROS messages (the core's: conversions.h): the corridor
// law's terms, the pictures, the tables as markers, Info's goal and result. Apart from
// conversions.h so that a node without the mission (the simulator) needs neither it nor OpenCV.
#pragma once

#include <sensor_msgs/Image.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <opencv2/core.hpp>

#include "assignment1/CorridorLawTerms.h"
#include "assignment1/InfoAction.h"
#include "assignment1/common/geometry.h"
#include "assignment1/mission/corridor_law.h"
#include "assignment1/mission/mission.h"

namespace assignment1::ros_conversions {

/// The corridor law's terms on one scan (the server's ~corridor_law_terms); `mode` the law's.
CorridorLawTerms toLawTermsMsg(const mission::CorridorCommand& c, mission::CorridorLawConfig::Mode mode,
                               const std_msgs::Header& header);

/// A BGR picture (CV_8UC3) as a bgr8 image message, through cv_bridge.
sensor_msgs::ImagePtr toImageMsg(const cv::Mat& bgr, const std_msgs::Header& header);

/// The tables as RViz markers: a DELETEALL, then per table a cylinder (0.8 m tall, its fitted
/// radius, `default_radius` without one) and its number above it, each at `to_frame` applied to
/// its position, in `header`'s frame.
visualization_msgs::MarkerArray toTableMarkers(const std::vector<mission::Table>& tables, const Pose2D& to_frame,
                                               const std_msgs::Header& header, double default_radius);

/// Info's goal as the seed's client sends it and its server reads it: Pose_B's yaw in degrees,
/// the law as an int8 flag, 0 or 1 (anything else is refused, not taken as true). Returns why the
/// goal is refused ("" when it is taken), with the mission's own checks.
std::string toMissionGoal(const InfoGoal& goal, mission::MissionGoal* g);
/// The tables' positions, in the order found, as Info's result.
InfoResult toInfoResult(const std::vector<mission::Table>& tables);

}  // namespace assignment1::ros_conversions
