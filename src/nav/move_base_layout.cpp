#include "assignment1/nav/move_base_layout.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace assignment1::nav::move_base_layout {

namespace {

const char* const kCostmaps[] = {"global_costmap", "local_costmap"};

// The namespace a plugin class is configured in: "dwa_local_planner/DWAPlannerROS" -> "DWAPlannerROS".
std::string namespaceOf(const std::string& cls) {
  const size_t slash = cls.rfind('/');
  return slash == std::string::npos ? cls : cls.substr(slash + 1);
}

std::string localPlanner(const ParamSource& p) {
  const std::string cls = p.text("base_local_planner");
  return cls.empty() ? "base_local_planner/TrajectoryPlannerROS" : cls;  // move_base's default
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// A costmap's layer namespaces of these types (in the plugin list's order), then the fixed names.
std::vector<std::string> layers(const ParamSource& p, const std::string& costmap, const std::vector<std::string>& types,
                                const std::vector<std::string>& fixed) {
  std::vector<std::string> out;
  for (const Plugin& plugin : p.plugins(costmap + "/plugins"))
    if (std::find(types.begin(), types.end(), plugin.type) != types.end()) out.push_back(costmap + "/" + plugin.name);
  for (const std::string& f : fixed)
    if (std::find(out.begin(), out.end(), costmap + "/" + f) == out.end()) out.push_back(costmap + "/" + f);
  return out;
}

std::vector<std::string> inflationNames(const ParamSource& p, const std::string& key) {
  std::vector<std::string> out;
  for (const char* c : kCostmaps) {
    for (const std::string& layer : layers(p, c, {"costmap_2d::InflationLayer"}, {"inflation_layer", "inflater"}))
      out.push_back(layer + "/" + key);
    out.push_back(std::string(c) + "/" + key);  // old style
  }
  return out;
}

std::vector<std::string> obstacleNames(const ParamSource& p, const std::string& key) {
  std::vector<std::string> out;
  for (const char* c : kCostmaps) {
    const std::string costmap = c;
    for (const std::string& layer :
         layers(p, costmap, {"costmap_2d::ObstacleLayer", "costmap_2d::VoxelLayer"}, {"obstacle_layer"})) {
      for (const std::string& source : words(p.text(layer + "/observation_sources")))
        out.push_back(layer + "/" + source + "/" + key);
      out.push_back(layer + "/" + key);
    }
    for (const std::string& source : words(p.text(costmap + "/observation_sources")))  // old style
      out.push_back(costmap + "/" + source + "/" + key);
    out.push_back(costmap + "/" + key);
  }
  return out;
}

}  // namespace

std::vector<Mapping> mappings(const ParamSource& p) {
  std::vector<Mapping> m = {
      {"global_frame", {"global_costmap/global_frame"}},
      {"robot_base_frame", {"global_costmap/robot_base_frame"}},
      {"robot_radius",
       {"global_costmap/footprint", "global_costmap/robot_radius", "local_costmap/footprint",
        "local_costmap/robot_radius"}},
      {"inflation_radius", inflationNames(p, "inflation_radius")},
      {"cost_scaling_factor", inflationNames(p, "cost_scaling_factor")},
      {"obstacle_range", obstacleNames(p, "obstacle_range")},
      {"raytrace_range", obstacleNames(p, "raytrace_range")},
  };
  // The local planner move_base would load, and only its namespace (our name <- its names).
  const std::string planner = localPlanner(p);
  const std::string ns = namespaceOf(planner) + "/";
  std::vector<Mapping> local;
  if (planner == "base_local_planner/TrajectoryPlannerROS") {
    local = {{"max_vel_x", {"max_vel_x"}},
             {"min_vel_x", {"min_vel_x"}},
             {"max_vel_theta", {"max_vel_theta", "max_rot_vel"}},
             {"min_in_place_vel_theta", {"min_in_place_vel_theta", "min_rot_vel"}},
             {"acc_lim_x", {"acc_lim_x"}},
             {"acc_lim_theta", {"acc_lim_theta", "acc_lim_th"}}};
  } else if (planner == "dwa_local_planner/DWAPlannerROS") {
    // DWA's min_vel_x is a signed bound (negative: it may reverse), not a slowest forward speed:
    // its translational minimum is. Its rotational minimum applies to turns in place as ours.
    local = {{"max_vel_x", {"max_vel_x", "max_vel_trans", "max_trans_vel"}},
             {"min_vel_x", {"min_vel_trans", "min_trans_vel"}},
             {"max_vel_theta", {"max_vel_theta", "max_rot_vel"}},
             {"min_in_place_vel_theta", {"min_vel_theta", "min_rot_vel"}},
             {"acc_lim_x", {"acc_lim_x"}},
             {"acc_lim_theta", {"acc_lim_theta"}}};
  }
  if (!local.empty()) {
    local.push_back({"xy_goal_tolerance", {"xy_goal_tolerance"}});
    local.push_back({"yaw_goal_tolerance", {"yaw_goal_tolerance"}});
  }
  for (Mapping& l : local) {
    for (std::string& n : l.names) n = ns + n;
    m.push_back(std::move(l));
  }
  return m;
}

bool isMoveBaseName(const std::string& name, const ParamSource& p) {
  static const std::vector<std::string> kFlat = {
      "base_global_planner",       "base_local_planner",        "recovery_behaviors",
      "recovery_behavior_enabled", "clearing_rotation_allowed", "shutdown_costmaps",
      "oscillation_timeout",       "oscillation_distance",      "max_planning_retries",
      "conservative_reset_dist",   "make_plan_clear_costmap",   "make_plan_add_unreachable_goal",
      "restore_defaults",          "controller_frequency",      "planner_frequency",
      "controller_patience",       "planner_patience"};
  if (std::find(kFlat.begin(), kFlat.end(), name) != kFlat.end()) return true;
  std::vector<std::string> spaces = {"global_costmap", "local_costmap",
                                     // the planners a Tiago or navigation-tutorial set configures
                                     "TrajectoryPlannerROS", "DWAPlannerROS", "TebLocalPlannerROS", "EBandPlannerROS",
                                     "NavfnROS", "GlobalPlanner", "CarrotPlanner",
                                     // move_base's default recovery behaviours
                                     "conservative_reset", "rotate_recovery", "aggressive_reset"};
  spaces.push_back(namespaceOf(localPlanner(p)));
  if (const std::string g = p.text("base_global_planner"); !g.empty()) spaces.push_back(namespaceOf(g));
  for (const Plugin& r : p.plugins("recovery_behaviors")) spaces.push_back(r.name);
  const std::string first = name.substr(0, name.find('/'));
  return first != name && std::find(spaces.begin(), spaces.end(), first) != spaces.end();
}

std::vector<Vec2> circleFootprint(double radius) {
  std::vector<Vec2> out;
  constexpr int kPoints = 16;  // costmap_2d::makeFootprintFromRadius
  for (int i = 0; i < kPoints; ++i) {
    const double a = i * 2.0 * kPi / kPoints;
    out.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return out;
}

std::vector<Vec2> padded(std::vector<Vec2> footprint, double padding) {
  auto sign0 = [](double v) { return v < 0.0 ? -1.0 : (v > 0.0 ? 1.0 : 0.0); };
  for (Vec2& v : footprint) {
    v.x += sign0(v.x) * padding;
    v.y += sign0(v.y) * padding;
  }
  return footprint;
}

double circumscribedRadius(const std::vector<Vec2>& footprint) {
  double r = 0.0;
  for (const Vec2& v : footprint) r = std::max(r, norm(v));
  return r;
}

bool parseFootprint(const std::string& text, std::vector<Vec2>* footprint, std::string* why) {
  // [[x, y], [x, y], ...]: commas and blanks separate; each inner list holds exactly 2 numbers.
  std::vector<Vec2> out;
  std::vector<double> point;
  std::string word;
  int depth = 0;
  auto endWord = [&]() {
    if (word.empty()) return true;
    char* end = nullptr;
    const double d = std::strtod(word.c_str(), &end);
    if (depth != 2 || *end != '\0' || !std::isfinite(d)) return false;
    point.push_back(d);
    word.clear();
    return true;
  };
  const std::string expected = "expected [[x, y], [x, y], ...] with at least 3 points";
  for (char ch : text + " ") {
    if (ch == '[' || ch == ']' || ch == ',' || std::isspace(static_cast<unsigned char>(ch))) {
      if (!endWord()) return *why = expected, false;
      if (ch == '[' && ++depth > 2) return *why = expected, false;
      if (ch == ']') {
        if (depth == 2) {
          if (point.size() != 2) return *why = expected, false;
          out.push_back({point[0], point[1]});
          point.clear();
        }
        if (--depth < 0) return *why = expected, false;
      }
    } else {
      if (depth == 0) return *why = expected, false;  // text outside the outer list
      word += ch;
    }
  }
  if (depth != 0 || out.size() < 3) return *why = expected, false;
  *footprint = out;
  return true;
}

}  // namespace assignment1::nav::move_base_layout
