#include "assignment1/ros/server_config.h"

#include <ros/ros.h>

#include <cstdlib>

namespace assignment1 {

namespace {

std::string defaultPlotPath() {
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  const std::string dir = ros_home ? ros_home : std::string(home ? home : "/tmp") + "/.ros";
  return dir + "/assignment1_clusters.png";
}

}  // namespace

ServerConfig readServerConfig(ParamReader& p) {
  ServerConfig c;
  mission::MissionConfig& m = c.mission;
  mission::CorridorLawConfig& l = m.law;
  const std::string law_mode = p.text("control_law_mode", mission::modeName(l.mode));
  if (!mission::parseMode(law_mode, &l.mode))
    p.problem("control_law_mode", "must be 'centering' or 'report', got '" + law_mode + "'");
  l.linear_velocity = p.number("linear_velocity", l.linear_velocity, 0.0, 2.0);
  l.kp = p.number("kp", l.kp, -100.0, 100.0);
  l.kd = p.number("kd", l.kd, -100.0, 100.0);
  l.ignored_beams = p.integer("ignored_beams", l.ignored_beams, 0, 10000);
  l.collision_x = p.number("collision_x", l.collision_x, 0.0, 10.0);
  l.collision_y = p.number("collision_y", l.collision_y, 0.0, 10.0);
  l.avoidance_gain = p.number("avoidance_gain", l.avoidance_gain, 0.0, 100.0);
  l.centering_gain = p.number("centering_gain", l.centering_gain, 0.0, 100.0);
  l.path_length = p.number("path_length", l.path_length, 0.0, 100.0);
  l.path_half_width = p.number("path_half_width", l.path_half_width, 0.0, 10.0);
  l.laser_offset = p.number("laser_offset", l.laser_offset, -10.0, 10.0);
  l.heading_gain = p.number("heading_gain", l.heading_gain, 0.0, 100.0);
  l.max_goal_angle = p.number("max_goal_angle", l.max_goal_angle, 0.0, kPi);
  l.max_angular_velocity = p.number("max_angular_velocity", l.max_angular_velocity, 0.0, 10.0);
  l.side_sector_min = p.number("side_sector_min", l.side_sector_min, 0.0, kPi);
  l.side_sector_max = p.number("side_sector_max", l.side_sector_max, l.side_sector_min, kPi);
  mission::CorridorEndConfig& e = m.corridor_end;
  e.max_width = p.number("corridor_max_width", e.max_width, 0.0, 100.0);
  l.centering_max_width = e.max_width;  // the law centres where the detector sees a corridor
  e.far = p.number("corridor_far", e.far, 0.5 * e.max_width, 100.0);
  e.enter_scans = p.integer("corridor_enter_scans", e.enter_scans, 1, 100000);
  e.exit_scans = p.integer("corridor_exit_scans", e.exit_scans, 1, 100000);
  e.exit_width = p.number("corridor_exit_width", e.exit_width, e.max_width, 1000.0);
  e.exit_wide_scans = p.integer("corridor_exit_wide_scans", e.exit_wide_scans, 1, 100000);
  e.ignored_beams = l.ignored_beams;
  e.side_sector_min = l.side_sector_min;
  e.side_sector_max = l.side_sector_max;
  mission::DetectorConfig& d = m.detector;
  const std::string det_mode = p.text("detector_mode", mission::modeName(d.mode));
  if (!mission::parseMode(det_mode, &d.mode))
    p.problem("detector_mode", "must be 'circle_fit', 'report' or 'seed_code', got '" + det_mode + "'");
  d.ignored_beams = l.ignored_beams;
  d.eps = p.number("eps", d.eps, 1e-3, 100.0);
  d.min_points = p.integer("min_points", d.min_points, 1, 10000);
  d.variance_threshold = p.number("variance_threshold", d.variance_threshold, 0.0, 100.0);
  d.seed_variance_margin = p.number("seed_variance_margin", d.seed_variance_margin, 0.0, 100.0);
  d.jump_distance = p.number("jump_distance", d.jump_distance, 1e-3, 10.0);
  d.jump_ratio = p.number("jump_ratio", d.jump_ratio, 1.0, 1000.0);
  d.min_segment_points = p.integer("min_segment_points", d.min_segment_points, 3, 10000);
  d.min_table_radius = p.number("min_table_radius", d.min_table_radius, 1e-3, 10.0);
  d.max_table_radius = p.number("max_table_radius", d.max_table_radius, d.min_table_radius, 10.0);
  d.table_radius = p.number("table_radius", d.table_radius, 0.0, 10.0);
  d.radius_tolerance = p.number("radius_tolerance", d.radius_tolerance, 0.0, 10.0);
  d.max_residual = p.number("max_residual", d.max_residual, 0.0, 1.0);
  d.min_arc_angle = p.number("min_arc_angle", d.min_arc_angle, 0.0, kPi);
  d.corner_ratio = p.number("corner_ratio", d.corner_ratio, 0.0, 100.0);
  d.max_range = p.number("max_detection_range", d.max_range, 0.1, 100.0);
  m.detection_scans = p.integer("detection_scans", m.detection_scans, 1, 100);
  m.result_frame = p.text("result_frame", m.result_frame);
  m.scan_timeout = p.number("scan_timeout", m.scan_timeout, 0.01, 1e6);
  m.move_base_timeout = p.number("move_base_timeout", m.move_base_timeout, 0.0, 1e6);
  m.corridor_time_limit = p.number("corridor_time_limit", m.corridor_time_limit, 0.0, 1e6);
  m.navigation_time_limit = p.number("navigation_time_limit", m.navigation_time_limit, 0.0, 1e6);
  m.detection_time_limit = p.number("detection_time_limit", m.detection_time_limit, 0.0, 1e6);
  m.progress_period = p.number("progress_period", m.progress_period, 1.0, 1e6);
  m.corridor_progress_period = p.number("corridor_progress_period", m.corridor_progress_period, 0.0, 1e6);
  m.time_jump_tolerance = p.number("time_jump_tolerance", m.time_jump_tolerance, 0.0, 1e6);
  m.move_base_lost_patience = p.number("move_base_lost_patience", m.move_base_lost_patience, 0.0, 1e6);
  c.global_frame = p.text("global_frame", c.global_frame);
  c.feedback_grace = p.number("feedback_grace", c.feedback_grace, 0.0, 10.0);
  c.clock_stall_timeout = p.number("clock_stall_timeout", c.clock_stall_timeout, 0.0, 1e6);
  c.plot_path = p.text("plot_path", defaultPlotPath());
  const std::string view = p.text("plot_view", "map");
  if (view != "map" && view != "robot") p.problem("plot_view", "must be 'map' or 'robot', got '" + view + "'");
  c.plot_in_map = view != "robot";
  c.base_frame = p.text("base_frame", c.base_frame);
  c.map_plot.width = p.integer("plot_width", c.map_plot.width, 300, 5000);
  c.map_plot.margin = p.number("plot_margin", c.map_plot.margin, 0.0, 100.0);
  c.map_plot.map_context = p.number("plot_map_context", c.map_plot.map_context, 0.0, 1000.0);
  c.plot_path_spacing = p.number("plot_path_spacing", c.plot_path_spacing, 0.0, 10.0);
  c.plot.size = p.integer("plot_size", c.plot.size, 50, 5000);
  c.plot.range = p.number("plot_range", c.plot.range, 0.5, 100.0);
  c.plot.robot_radius = p.number("plot_robot_radius", c.plot.robot_radius, 0.0, 10.0);
  c.plot.table_radius = p.number("plot_table_radius", c.plot.table_radius, 1e-3, 10.0);
  c.map_plot.robot_radius = c.plot.robot_radius;
  c.map_plot.table_radius = c.plot.table_radius;
  c.plot.laser_in_base = {l.laser_offset, 0.0, 0.0};  // unless tf knows better
  c.action_name = p.text("action_name", c.action_name);
  if (c.action_name.empty()) p.problem("action_name", "must not be empty");
  c.move_base_action = p.text("move_base_action", c.move_base_action);
  // The plan of whichever move_base runs: move_base_lite's ~plan, the real one's navfn or
  // global_planner plan (only one of them has a publisher).
  const std::string mb = c.move_base_action;
  std::istringstream plans(p.text("plan_topic", mb + "/plan " + mb + "/NavfnROS/plan " + mb + "/GlobalPlanner/plan"));
  for (std::string topic; plans >> topic;)  // each once: a topic listed twice would be counted twice
    if (std::find(c.plan_topics.begin(), c.plan_topics.end(), topic) == c.plan_topics.end())
      c.plan_topics.push_back(topic);
  c.lockstep_mode = readLockstepMode(p);
  c.lockstep_period = p.number("lockstep_period", c.lockstep_period, 0.01, 1e3);
  return c;
}

}  // namespace assignment1
