#include "assignment1/ros/mission_conversions.h"

#include <cv_bridge/cv_bridge.h>

namespace assignment1::ros_conversions {

CorridorLawTerms toLawTermsMsg(const mission::CorridorCommand& c, mission::CorridorLawConfig::Mode mode,
                               const std_msgs::Header& header) {
  CorridorLawTerms m;
  m.header = header;
  m.mode = mode == mission::CorridorLawConfig::Mode::kReport ? "report" : "centering";  // (no link to the core)
  m.valid = c.valid;
  m.goal_angle = c.goal_angle;
  m.goal_clear = c.goal_clear;
  m.heading = c.heading;
  m.centering = c.centering;
  m.z_rot_clockwise = c.z_rot_clockwise;
  m.z_rot_counterclockwise = c.z_rot_counterclockwise;
  m.error = c.error;
  m.prev_error = c.prev_error;
  m.proportional = c.proportional;
  m.derivative = c.derivative;
  m.saturated = c.saturated;
  m.left = c.left;
  m.right = c.right;
  m.linear = c.linear;
  m.angular = c.angular;
  return m;
}

sensor_msgs::ImagePtr toImageMsg(const cv::Mat& bgr, const std_msgs::Header& header) {
  return cv_bridge::CvImage(header, "bgr8", bgr).toImageMsg();
}

visualization_msgs::MarkerArray toTableMarkers(const std::vector<mission::Table>& tables, const Pose2D& to_frame,
                                               const std_msgs::Header& header, double default_radius) {
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  int id = 0;
  for (const mission::Table& t : tables) {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = "tables";
    m.id = id++;
    m.type = visualization_msgs::Marker::CYLINDER;
    const Vec2 p = to_frame.transform(t.position);
    m.pose.position.x = p.x;
    m.pose.position.y = p.y;
    m.pose.position.z = 0.4;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 2.0 * (t.radius > 0 ? t.radius : default_radius);
    m.scale.z = 0.8;
    m.color.r = 1.0f;
    m.color.g = 0.6f;
    m.color.a = 0.8f;
    markers.markers.push_back(m);
    m.ns = "labels";
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.text = std::to_string(id);
    m.pose.position.z = 1.0;
    m.scale.z = 0.3;
    m.color.r = m.color.g = m.color.b = 1.0f;
    markers.markers.push_back(m);
  }
  return markers;
}

std::string toMissionGoal(const InfoGoal& goal, mission::MissionGoal* g) {
  *g = {goal.pose_B_x, goal.pose_B_y, goal.pose_B_yaw * kPi / 180.0, goal.motion_control_law != 0};
  if (goal.motion_control_law != 0 && goal.motion_control_law != 1)
    return "Invalid goal: motion_control_law is " + std::to_string(int(goal.motion_control_law)) +
           "; it is a flag: 0 (move_base only) or 1 (the corridor law first)";
  return mission::Mission::goalProblem(*g);
}

InfoResult toInfoResult(const std::vector<mission::Table>& tables) {
  InfoResult result;
  for (const mission::Table& t : tables) {
    result.obstacles_positions_x.push_back(float(t.position.x));
    result.obstacles_positions_y.push_back(float(t.position.y));
  }
  return result;
}

}  // namespace assignment1::ros_conversions
