// move_base's parameter layout as move_base_lite reads it: footprints to radii, and where each
// flat parameter is looked for, on a fake parameter server (no ROS).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "assignment1/nav/move_base_layout.h"

namespace assignment1::nav::move_base_layout {
namespace {

struct FakeServer {
  std::map<std::string, std::string> text;
  std::map<std::string, std::vector<Plugin>> lists;
  ParamSource source() const {
    ParamSource s;
    s.has = [this](const std::string& n) { return text.count(n) || lists.count(n); };
    s.text = [this](const std::string& n) { return text.count(n) ? text.at(n) : std::string(); };
    s.plugins = [this](const std::string& n) { return lists.count(n) ? lists.at(n) : std::vector<Plugin>(); };
    return s;
  }
};

std::vector<std::string> namesFor(const std::vector<Mapping>& all, const std::string& flat) {
  for (const Mapping& m : all)
    if (m.flat == flat) return m.names;
  return {};
}

TEST(MoveBaseLayout, FootprintRadiusIsTheCircumscribedOne) {
  // PMB2-like square-ish footprint: the corner is the farthest point.
  const std::vector<Vec2> box = {{0.3, 0.2}, {0.3, -0.2}, {-0.3, -0.2}, {-0.3, 0.2}};
  EXPECT_NEAR(circumscribedRadius(box), std::hypot(0.3, 0.2), 1e-12);
  // Padding moves each corner out along x and y, as costmap_2d's padFootprint.
  EXPECT_NEAR(circumscribedRadius(padded(box, 0.05)), std::hypot(0.35, 0.25), 1e-12);
  // An off-centre footprint: measured from the base's origin, not the polygon's centre.
  EXPECT_NEAR(circumscribedRadius({{0.5, 0.0}, {0.1, 0.1}, {0.1, -0.1}}), 0.5, 1e-12);
  // A round robot: costmap_2d's 16 points on the circle; padded, the 45-degree points stick out.
  const std::vector<Vec2> circle = circleFootprint(0.275);
  ASSERT_EQ(circle.size(), 16u);
  EXPECT_NEAR(circumscribedRadius(circle), 0.275, 1e-12);
  EXPECT_NEAR(circumscribedRadius(padded(circle, 0.01)),
              std::hypot(0.275 / std::sqrt(2.0) + 0.01, 0.275 / std::sqrt(2.0) + 0.01), 1e-12);
  // A zero coordinate is not padded (costmap_2d's sign0).
  EXPECT_NEAR(padded({{0.3, 0.0}}, 0.1)[0].y, 0.0, 0.0);
}

TEST(MoveBaseLayout, FootprintStringsParseAsCostmap2dWrites) {
  std::vector<Vec2> f;
  std::string why;
  ASSERT_TRUE(parseFootprint("[[0.3, 0.2], [0.3,-0.2],[-0.3, -0.2], [-0.3, 0.2]]", &f, &why)) << why;
  ASSERT_EQ(f.size(), 4u);
  EXPECT_DOUBLE_EQ(f[1].x, 0.3);
  EXPECT_DOUBLE_EQ(f[1].y, -0.2);
  for (const char* bad : {"", "[]", "[[0.3, 0.2], [0.3, -0.2]]", "[[0.3, 0.2, 1], [0.3, -0.2], [0, 0]]",
                          "[0.3, 0.2, 0.1]", "[[0.3, x], [0.3, -0.2], [0, 0]]", "[[0.3, 0.2], [0.3, -0.2], [0, 0]",
                          "[[[0, 0]]]", "[[0.3, 0.2], [0.3, -0.2], [0, 0]] 1"}) {
    EXPECT_FALSE(parseFootprint(bad, &f, &why)) << bad;
    EXPECT_FALSE(why.empty());
  }
}

TEST(MoveBaseLayout, CostmapValuesComeFromTheGlobalCostmapFirstAndItsPlugins) {
  FakeServer s;
  s.lists["global_costmap/plugins"] = {{"static_layer", "costmap_2d::StaticLayer"},
                                       {"obstacle_laser_layer", "costmap_2d::ObstacleLayer"},
                                       {"my_inflation", "costmap_2d::InflationLayer"}};
  s.text["global_costmap/obstacle_laser_layer/observation_sources"] = "base_scan  rgbd";
  const std::vector<Mapping> m = mappings(s.source());
  const std::vector<std::string> inflation = namesFor(m, "inflation_radius");
  ASSERT_GE(inflation.size(), 5u);
  EXPECT_EQ(inflation[0], "global_costmap/my_inflation/inflation_radius");  // by its type
  EXPECT_EQ(inflation[1], "global_costmap/inflation_layer/inflation_radius");
  EXPECT_EQ(inflation[2], "global_costmap/inflater/inflation_radius");
  EXPECT_EQ(inflation[3], "global_costmap/inflation_radius");  // old style
  EXPECT_EQ(inflation[4], "local_costmap/inflation_layer/inflation_radius");
  EXPECT_EQ(namesFor(m, "cost_scaling_factor")[0], "global_costmap/my_inflation/cost_scaling_factor");
  const std::vector<std::string> range = namesFor(m, "obstacle_range");
  ASSERT_GE(range.size(), 4u);
  EXPECT_EQ(range[0], "global_costmap/obstacle_laser_layer/base_scan/obstacle_range");  // per source first
  EXPECT_EQ(range[1], "global_costmap/obstacle_laser_layer/rgbd/obstacle_range");
  EXPECT_EQ(range[2], "global_costmap/obstacle_laser_layer/obstacle_range");
  EXPECT_EQ(range[3], "global_costmap/obstacle_layer/obstacle_range");
  EXPECT_EQ(namesFor(m, "robot_radius"),
            (std::vector<std::string>{"global_costmap/footprint", "global_costmap/robot_radius",
                                      "local_costmap/footprint", "local_costmap/robot_radius"}));
  EXPECT_EQ(namesFor(m, "global_frame"), std::vector<std::string>{"global_costmap/global_frame"});
}

TEST(MoveBaseLayout, OldStyleObservationSourcesSitInTheCostmap) {
  FakeServer s;
  s.text["local_costmap/observation_sources"] = "laser_scan_sensor";
  const std::vector<std::string> range = namesFor(mappings(s.source()), "raytrace_range");
  EXPECT_NE(std::find(range.begin(), range.end(), "local_costmap/laser_scan_sensor/raytrace_range"), range.end());
  EXPECT_EQ(range.back(), "local_costmap/raytrace_range");
}

TEST(MoveBaseLayout, OnlyTheConfiguredLocalPlannersNamesAreUsed) {
  FakeServer s;  // move_base's default: base_local_planner/TrajectoryPlannerROS
  std::vector<Mapping> m = mappings(s.source());
  EXPECT_EQ(namesFor(m, "max_vel_x"), std::vector<std::string>{"TrajectoryPlannerROS/max_vel_x"});
  EXPECT_EQ(namesFor(m, "min_vel_x"), std::vector<std::string>{"TrajectoryPlannerROS/min_vel_x"});
  EXPECT_EQ(
      namesFor(m, "min_in_place_vel_theta"),
      (std::vector<std::string>{"TrajectoryPlannerROS/min_in_place_vel_theta", "TrajectoryPlannerROS/min_rot_vel"}));
  EXPECT_EQ(namesFor(m, "xy_goal_tolerance"), std::vector<std::string>{"TrajectoryPlannerROS/xy_goal_tolerance"});

  s.text["base_local_planner"] = "dwa_local_planner/DWAPlannerROS";
  m = mappings(s.source());
  EXPECT_EQ(namesFor(m, "max_vel_theta"),
            (std::vector<std::string>{"DWAPlannerROS/max_vel_theta", "DWAPlannerROS/max_rot_vel"}));
  // DWA's min_vel_x may be negative (reversing): its translational minimum is our slowest speed.
  EXPECT_EQ(namesFor(m, "min_vel_x"),
            (std::vector<std::string>{"DWAPlannerROS/min_vel_trans", "DWAPlannerROS/min_trans_vel"}));
  EXPECT_EQ(namesFor(m, "yaw_goal_tolerance"), std::vector<std::string>{"DWAPlannerROS/yaw_goal_tolerance"});

  s.text["base_local_planner"] = "teb_local_planner/TebLocalPlannerROS";  // not one we can read
  m = mappings(s.source());
  EXPECT_TRUE(namesFor(m, "max_vel_x").empty());
}

TEST(MoveBaseLayout, MoveBaseNamesAreToldFromTypos) {
  FakeServer s;
  s.text["base_global_planner"] = "global_planner/GlobalPlanner";
  s.lists["recovery_behaviors"] = {{"super_conservative_reset", "clear_costmap_recovery/ClearCostmapRecovery"}};
  const ParamSource p = s.source();
  for (const char* name :
       {"recovery_behaviors", "oscillation_timeout", "shutdown_costmaps", "global_costmap/update_frequency",
        "local_costmap/obstacle_laser_layer/base_scan/topic", "DWAPlannerROS/sim_time", "TrajectoryPlannerROS/sim_time",
        "GlobalPlanner/use_dijkstra", "NavfnROS/allow_unknown", "super_conservative_reset/reset_distance",
        "conservative_reset/reset_distance"})
    EXPECT_TRUE(isMoveBaseName(name, p)) << name;
  for (const char* name : {"max_vel_xx", "global_costmap", "unknown_ns/x", "lookahed", "global_costmapx/robot_radius"})
    EXPECT_FALSE(isMoveBaseName(name, p)) << name;
}

}  // namespace
}  // namespace assignment1::nav::move_base_layout
