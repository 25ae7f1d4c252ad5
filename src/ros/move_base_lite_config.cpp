#include "assignment1/ros/move_base_lite_config.h"

#include <ros/ros.h>

#include <algorithm>
#include <cmath>

#include "assignment1/nav/move_base_layout.h"

namespace assignment1 {

namespace {

// ---- move_base's parameter layout (doc/move_base_lite.md, "Two parameter layouts") ----
namespace layout = nav::move_base_layout;

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

layout::ParamSource paramSource(const ros::NodeHandle& nh) {
  layout::ParamSource src;
  src.has = [nh](const std::string& name) { return nh.hasParam(name); };
  src.text = [nh](const std::string& name) {
    std::string v;
    return nh.getParam(name, v) ? v : std::string();
  };
  src.plugins = [nh](const std::string& name) {
    std::vector<layout::Plugin> out;
    XmlRpc::XmlRpcValue list;
    if (!nh.getParam(name, list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray) return out;
    for (int i = 0; i < list.size(); ++i) {
      XmlRpc::XmlRpcValue& e = list[i];
      if (e.getType() != XmlRpc::XmlRpcValue::TypeStruct || !e.hasMember("name") || !e.hasMember("type")) continue;
      if (e["name"].getType() != XmlRpc::XmlRpcValue::TypeString ||
          e["type"].getType() != XmlRpc::XmlRpcValue::TypeString)
        continue;
      out.push_back({std::string(e["name"]), std::string(e["type"])});
    }
    return out;
  };
  return src;
}

bool toNumber(XmlRpc::XmlRpcValue& v, double* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return *out = double(v), true;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return *out = int(v), true;
  return false;
}

// A costmap's robot_radius or footprint (with its footprint_padding) as the radius of our disc:
// the footprint's circumscribed radius. False with why when it is malformed.
bool robotRadiusFrom(const ros::NodeHandle& nh, ParamReader& p, const std::string& name, XmlRpc::XmlRpcValue v,
                     double* radius, std::string* why) {
  const std::string costmap = name.substr(0, name.rfind('/'));
  double padding = 0.0;
  if (XmlRpc::XmlRpcValue pad; nh.getParam(costmap + "/footprint_padding", pad)) {
    if (!toNumber(pad, &padding)) return *why = "~" + costmap + "/footprint_padding is not a number", false;
    p.known(costmap + "/footprint_padding");
  }
  std::vector<Vec2> footprint;
  if (name == costmap + "/robot_radius") {
    double r = 0.0;
    if (!toNumber(v, &r)) return *why = "expected a number", false;
    if (padding == 0.0) return *radius = r, true;
    footprint = layout::circleFootprint(r);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeString) {
    if (!layout::parseFootprint(std::string(v), &footprint, why)) return false;
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeArray) {
    for (int i = 0; i < v.size(); ++i) {
      Vec2 point;
      if (v[i].getType() != XmlRpc::XmlRpcValue::TypeArray || v[i].size() != 2 || !toNumber(v[i][0], &point.x) ||
          !toNumber(v[i][1], &point.y))
        return *why = "expected [[x, y], [x, y], ...]", false;
      footprint.push_back(point);
    }
    if (footprint.size() < 3) return *why = "a footprint needs at least 3 points", false;
  } else {
    return *why = "expected [[x, y], [x, y], ...]", false;
  }
  *radius = layout::circumscribedRadius(layout::padded(footprint, padding));
  return true;
}

// For a footprint or robot_radius: whether its costmap's footprint_padding is the one of the
// costmap `other` names (then that padding is used too).
bool samePadding(const ros::NodeHandle& nh, const std::string& name, const std::string& other) {
  const std::string a = name.substr(0, name.rfind('/')) + "/footprint_padding";
  const std::string b = other.substr(0, other.rfind('/')) + "/footprint_padding";
  XmlRpc::XmlRpcValue va, vb;
  const bool has_a = nh.getParam(a, va), has_b = nh.getParam(b, vb);
  return has_a == has_b && (!has_a || va == vb);
}

// Copies what move_base's layout sets onto our flat names, before those are read: a move_base
// name wins over the flat one (a move_base set loaded over config/move_base_lite.yaml takes
// effect), goes through the same range check, and `rosparam get ~` shows what the node uses.
// Returns "~move_base_name as ~flat" for each one used.
std::vector<std::string> adoptMoveBaseLayout(ParamReader& p) {
  ros::NodeHandle nh = p.node();
  const layout::ParamSource src = paramSource(nh);
  std::vector<std::string> used;
  for (const layout::Mapping& m : layout::mappings(src)) {
    XmlRpc::XmlRpcValue chosen;
    std::string chosen_name;
    for (const std::string& name : m.names) {
      XmlRpc::XmlRpcValue v;
      if (!nh.getParam(name, v)) continue;
      if (chosen.valid()) {  // a lower-priority name: used too when it says the same (costmap_common in both)
        if (v == chosen && (m.flat != "robot_radius" || samePadding(nh, name, chosen_name))) {
          p.known(name);
          if (m.flat == "robot_radius") p.known(name.substr(0, name.rfind('/')) + "/footprint_padding");
        }
        continue;
      }
      chosen = v;
      chosen_name = name;
      p.known(name);
      p.setFrom(m.flat, "~" + name);
      used.push_back("~" + name + " as ~" + m.flat);
      if (m.flat == "robot_radius") {
        double radius = 0.0;
        std::string why;
        if (!robotRadiusFrom(nh, p, name, v, &radius, &why)) {
          p.problem(m.flat, why);
          continue;
        }
        nh.setParam(m.flat, radius);
      } else {
        nh.setParam(m.flat, v);
      }
    }
  }
  return used;
}

// Once every parameter was read: move_base's names this node has no use for, in one line.
void listIgnoredMoveBaseParams(ParamReader& p) {
  const layout::ParamSource src = paramSource(p.node());
  const std::string ns = p.node().getNamespace();
  std::vector<std::string> ignored;
  for (const std::string& key : p.unknown()) {
    const std::string name = key.substr(ns.size() + 1);
    if (!layout::isMoveBaseName(name, src)) continue;  // left to the unknown-parameter warning
    ignored.push_back("~" + name);
    p.known(name);
  }
  if (!ignored.empty())
    ROS_WARN("ignoring move_base parameters this node does not implement: %s", join(ignored).c_str());
}

}  // namespace

MoveBaseLiteConfig readMoveBaseLiteConfig(ParamReader& p) {
  const std::vector<std::string> from_move_base = adoptMoveBaseLayout(p);
  if (!from_move_base.empty()) ROS_INFO("using move_base parameters: %s", join(from_move_base).c_str());
  MoveBaseLiteConfig c;
  c.controller_frequency = p.number("controller_frequency", c.controller_frequency, 1.0, 1000.0);
  c.scan_timeout = p.number("scan_timeout", c.scan_timeout, 0.01, 1e6);
  c.sender_check_period = p.number("sender_check_period", c.sender_check_period, 0.0, 1e6);
  c.map_timeout = p.number("map_timeout", c.map_timeout, 0.0, 1e6);
  c.global_frame = p.text("global_frame", c.global_frame);
  c.robot_base_frame = p.text("robot_base_frame", c.robot_base_frame);
  c.lockstep_mode = readLockstepMode(p);
  nav::NavigatorConfig& n = c.navigator;
  n.planner_patience = p.number("planner_patience", n.planner_patience, 0.0, 1e6);
  n.controller_patience = p.number("controller_patience", n.controller_patience, 0.0, 1e6);
  n.planner_frequency = p.number("planner_frequency", n.planner_frequency, 0.0, 100.0);
  n.blocked_path_lookahead = p.number("blocked_path_lookahead", n.blocked_path_lookahead, 0.0, 100.0);
  n.arc_check_margin = p.number("arc_check_margin", n.arc_check_margin, 0.0, 10.0);
  n.narrow_carrots = p.integer("narrow_carrots", n.narrow_carrots, 0, 6);
  n.progress_distance = p.number("progress_distance", n.progress_distance, 0.0, 10.0);
  n.progress_angle = p.number("progress_angle", n.progress_angle, 0.0, kPi);
  n.planner.cost_factor = p.number("cost_factor", n.planner.cost_factor, 0.0, 1000.0);
  n.planner.start_escape_radius = p.number("start_escape_radius", n.planner.start_escape_radius, 0.0, 10.0);
  nav::CostmapConfig& m = c.costmap;
  m.robot_radius = p.number("robot_radius", m.robot_radius, 0.01, 10.0);
  m.inflation_radius = p.number("inflation_radius", m.inflation_radius, m.robot_radius, 20.0);
  m.cost_scaling = p.number("cost_scaling_factor", m.cost_scaling, 0.0, 1000.0);
  m.obstacle_range = p.number("obstacle_range", m.obstacle_range, 0.0, 100.0);
  m.raytrace_range = p.number("raytrace_range", m.raytrace_range, 0.0, 100.0);
  m.clear_tolerance = p.number("clear_tolerance", m.clear_tolerance, 0.0, 1.0);
  m.static_refine_range = p.number("static_refine_range", m.static_refine_range, 0.0, 100.0);
  m.small_obstacle_cells = p.integer("small_obstacle_cells", m.small_obstacle_cells, 0, 1000000);
  nav::TrackerConfig& t = n.tracker;
  t.max_vel_x = p.number("max_vel_x", t.max_vel_x, 0.01, 10.0);
  t.min_vel_x = p.number("min_vel_x", t.min_vel_x, 0.0, t.max_vel_x);
  t.max_vel_theta = p.number("max_vel_theta", t.max_vel_theta, 0.01, 20.0);
  t.min_in_place_vel_theta = p.number("min_in_place_vel_theta", t.min_in_place_vel_theta, 0.0, t.max_vel_theta);
  t.acc_lim_x = p.number("acc_lim_x", t.acc_lim_x, 0.01, 100.0);
  t.acc_lim_theta = p.number("acc_lim_theta", t.acc_lim_theta, 0.01, 100.0);
  t.lookahead = p.number("lookahead", t.lookahead, 0.05, 10.0);
  t.rotate_in_place_angle = p.number("rotate_in_place_angle", t.rotate_in_place_angle, 0.0, kPi);
  t.slowdown_distance = p.number("slowdown_distance", t.slowdown_distance, 0.01, 100.0);
  t.stopped_vel_x = p.number("stopped_vel_x", t.stopped_vel_x, 0.0, 10.0);
  t.stopped_vel_theta = p.number("stopped_vel_theta", t.stopped_vel_theta, 0.0, 10.0);
  t.xy_goal_tolerance = p.number("xy_goal_tolerance", t.xy_goal_tolerance, 0.001, 10.0);
  t.yaw_goal_tolerance = p.number("yaw_goal_tolerance", t.yaw_goal_tolerance, 0.001, kPi);
  listIgnoredMoveBaseParams(p);
  return c;
}

}  // namespace assignment1
