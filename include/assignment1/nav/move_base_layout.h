// Where move_base keeps what move_base_lite's flat parameters say: its costmaps' namespaces
// (~global_costmap/..., ~local_costmap/..., old style or layered plugins), its local planner's
// (~TrajectoryPlannerROS/... or ~DWAPlannerROS/...), and the names it has that this node does
// not implement. ROS-free: the node asks its parameter server through a ParamSource.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "assignment1/common/geometry.h"

namespace assignment1::nav::move_base_layout {

/// One entry of a {name, type} list: a costmap's `plugins`, move_base's `recovery_behaviors`.
struct Plugin {
  std::string name, type;
};

/// What the layout needs to know of the parameter server; names relative to the node (~).
struct ParamSource {
  std::function<bool(const std::string&)> has;
  std::function<std::string(const std::string&)> text;             // "" when unset or not a string
  std::function<std::vector<Plugin>(const std::string&)> plugins;  // {} when unset or malformed
};

/// One of our flat parameters and the move_base names that set it, best first: the first one
/// that is set is used.
struct Mapping {
  std::string flat;
  std::vector<std::string> names;
};

/// Every flat parameter move_base's layout can set, given what is on the server (the local
/// planner named by ~base_local_planner, the costmaps' plugins and observation sources).
/// Costmap values: the global costmap's first, then the local one's. Within a costmap:
/// `footprint` before `robot_radius` (as costmap_2d); an inflation plugin's namespace (any of
/// type costmap_2d::InflationLayer, then `inflation_layer`, `inflater`) before the costmap's
/// own (old style); for the ranges, an obstacle plugin's first observation source, the plugin,
/// the old-style source, the costmap. robot_radius's names end in /footprint or /robot_radius:
/// the caller turns them into a radius (robotRadius).
std::vector<Mapping> mappings(const ParamSource& params);

/// Whether a name (relative to ~) is one of move_base's: under a costmap, a planner's or a
/// recovery behaviour's namespace, or one of move_base's own flat parameters.
bool isMoveBaseName(const std::string& name, const ParamSource& params);

/// costmap_2d's footprint for a round robot: 16 points on the circle.
std::vector<Vec2> circleFootprint(double radius);
/// costmap_2d's padFootprint: every point moved `padding` outwards along x and y.
std::vector<Vec2> padded(std::vector<Vec2> footprint, double padding);
/// The radius of the smallest circle about the base's origin holding the footprint.
double circumscribedRadius(const std::vector<Vec2>& footprint);
/// costmap_2d's string form "[[x, y], [x, y], ...]" (at least 3 points); false with why.
bool parseFootprint(const std::string& text, std::vector<Vec2>* footprint, std::string* why);

}  // namespace assignment1::nav::move_base_layout
