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

// The live parameters, once: each one's field in cfg/ServerTuning.cfg and its place in the
// mission's configuration (the modes, names there and enums here, are converted apart).
template <class Tuning, class Mission, class Visit>
void forEachLive(Tuning& t, Mission& m, Visit&& visit) {
  auto& l = m.law;
  visit(t.linear_velocity, l.linear_velocity);
  visit(t.kp, l.kp);
  visit(t.kd, l.kd);
  visit(t.collision_x, l.collision_x);
  visit(t.collision_y, l.collision_y);
  visit(t.avoidance_gain, l.avoidance_gain);
  visit(t.centering_gain, l.centering_gain);
  visit(t.heading_gain, l.heading_gain);
  visit(t.path_length, l.path_length);
  visit(t.path_half_width, l.path_half_width);
  visit(t.max_goal_angle, l.max_goal_angle);
  visit(t.max_angular_velocity, l.max_angular_velocity);
  auto& d = m.detector;
  visit(t.eps, d.eps);
  visit(t.min_points, d.min_points);
  visit(t.variance_threshold, d.variance_threshold);
  visit(t.seed_variance_margin, d.seed_variance_margin);
  visit(t.jump_distance, d.jump_distance);
  visit(t.jump_ratio, d.jump_ratio);
  visit(t.min_segment_points, d.min_segment_points);
  visit(t.min_table_radius, d.min_table_radius);
  visit(t.max_table_radius, d.max_table_radius);
  visit(t.table_radius, d.table_radius);
  visit(t.radius_tolerance, d.radius_tolerance);
  visit(t.max_residual, d.max_residual);
  visit(t.min_arc_angle, d.min_arc_angle);
  visit(t.corner_ratio, d.corner_ratio);
  visit(t.max_detection_range, d.max_range);
}

ServerTuningConfig toTuning(const mission::MissionConfig& m) {
  ServerTuningConfig t = ServerTuningConfig::__getDefault__();
  t.control_law_mode = mission::modeName(m.law.mode);
  t.detector_mode = mission::modeName(m.detector.mode);
  forEachLive(t, m, [](auto& tuning, const auto& mission) { tuning = mission; });
  return t;
}

mission::MissionConfig withTuning(mission::MissionConfig m, const ServerTuningConfig& t) {
  mission::parseMode(t.control_law_mode, &m.law.mode);  // fixTuning has refused any other name
  mission::parseMode(t.detector_mode, &m.detector.mode);
  forEachLive(t, m, [](const auto& tuning, auto& mission) { mission = tuning; });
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
