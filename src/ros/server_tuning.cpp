#include "assignment1/ros/server_tuning.h"

#include <boost/any.hpp>

#include <sstream>

namespace assignment1 {

namespace {
using LawMode = mission::CorridorLawConfig::Mode;
using DetectorMode = mission::DetectorConfig::Mode;

std::string text(const boost::any& v) {
  std::ostringstream s;
  s.precision(12);
  if (const double* d = boost::any_cast<double>(&v))
    s << *d;
  else if (const int* i = boost::any_cast<int>(&v))
    s << *i;
  else if (const std::string* t = boost::any_cast<std::string>(&v))
    s << *t;
  else if (const bool* b = boost::any_cast<bool>(&v))
    s << (*b ? "true" : "false");
  return s.str();
}
}  // namespace

ServerTuningConfig toTuning(const mission::MissionConfig& m) {
  ServerTuningConfig t = ServerTuningConfig::__getDefault__();
  const mission::CorridorLawConfig& l = m.law;
  t.control_law_mode = mission::modeName(l.mode);
  t.linear_velocity = l.linear_velocity;
  t.kp = l.kp;
  t.kd = l.kd;
  t.collision_x = l.collision_x;
  t.collision_y = l.collision_y;
  t.avoidance_gain = l.avoidance_gain;
  t.centering_gain = l.centering_gain;
  t.heading_gain = l.heading_gain;
  t.path_length = l.path_length;
  t.path_half_width = l.path_half_width;
  t.max_goal_angle = l.max_goal_angle;
  t.max_angular_velocity = l.max_angular_velocity;
  const mission::DetectorConfig& d = m.detector;
  t.detector_mode = mission::modeName(d.mode);
  t.eps = d.eps;
  t.min_points = d.min_points;
  t.variance_threshold = d.variance_threshold;
  t.seed_variance_margin = d.seed_variance_margin;
  t.jump_distance = d.jump_distance;
  t.jump_ratio = d.jump_ratio;
  t.min_segment_points = d.min_segment_points;
  t.min_table_radius = d.min_table_radius;
  t.max_table_radius = d.max_table_radius;
  t.table_radius = d.table_radius;
  t.radius_tolerance = d.radius_tolerance;
  t.max_residual = d.max_residual;
  t.min_arc_angle = d.min_arc_angle;
  t.corner_ratio = d.corner_ratio;
  t.max_detection_range = d.max_range;
  return t;
}

mission::MissionConfig withTuning(mission::MissionConfig m, const ServerTuningConfig& t) {
  mission::CorridorLawConfig& l = m.law;
  mission::parseMode(t.control_law_mode, &l.mode);  // fixTuning has refused any other name
  l.linear_velocity = t.linear_velocity;
  l.kp = t.kp;
  l.kd = t.kd;
  l.collision_x = t.collision_x;
  l.collision_y = t.collision_y;
  l.avoidance_gain = t.avoidance_gain;
  l.centering_gain = t.centering_gain;
  l.heading_gain = t.heading_gain;
  l.path_length = t.path_length;
  l.path_half_width = t.path_half_width;
  l.max_goal_angle = t.max_goal_angle;
  l.max_angular_velocity = t.max_angular_velocity;
  mission::DetectorConfig& d = m.detector;
  mission::parseMode(t.detector_mode, &d.mode);
  d.eps = t.eps;
  d.min_points = t.min_points;
  d.variance_threshold = t.variance_threshold;
  d.seed_variance_margin = t.seed_variance_margin;
  d.jump_distance = t.jump_distance;
  d.jump_ratio = t.jump_ratio;
  d.min_segment_points = t.min_segment_points;
  d.min_table_radius = t.min_table_radius;
  d.max_table_radius = t.max_table_radius;
  d.table_radius = t.table_radius;
  d.radius_tolerance = t.radius_tolerance;
  d.max_residual = t.max_residual;
  d.min_arc_angle = t.min_arc_angle;
  d.corner_ratio = t.corner_ratio;
  d.max_range = t.max_detection_range;
  return m;
}

std::string fixTuning(ServerTuningConfig* t, const ServerTuningConfig& before) {
  std::string out;
  const auto note = [&out](const std::string& line) { out += (out.empty() ? "" : "; ") + line; };
  LawMode law_mode;
  DetectorMode detector_mode;
  if (!mission::parseMode(t->control_law_mode, &law_mode)) {
    note("control_law_mode must be 'centering' or 'report', got '" + t->control_law_mode + "': kept '" +
         before.control_law_mode + "'");
    t->control_law_mode = before.control_law_mode;
  }
  if (!mission::parseMode(t->detector_mode, &detector_mode)) {
    note("detector_mode must be 'circle_fit', 'report' or 'seed_code', got '" + t->detector_mode + "': kept '" +
         before.detector_mode + "'");
    t->detector_mode = before.detector_mode;
  }
  if (t->max_table_radius < t->min_table_radius) {
    std::ostringstream s;
    s << "max_table_radius " << t->max_table_radius << " is below min_table_radius " << t->min_table_radius
      << ": raised to it";
    note(s.str());
    t->max_table_radius = t->min_table_radius;
  }
  return out;
}

std::string tuningChanges(const ServerTuningConfig& before, const ServerTuningConfig& after) {
  std::string out;
  for (const ServerTuningConfig::AbstractParamDescriptionConstPtr& p : ServerTuningConfig::__getParamDescriptions__()) {
    boost::any a, b;
    p->getValue(before, a);
    p->getValue(after, b);
    const std::string from = text(a), to = text(b);
    if (from != to) out += (out.empty() ? "" : ", ") + p->name + " " + from + " -> " + to;
  }
  return out;
}

}  // namespace assignment1
