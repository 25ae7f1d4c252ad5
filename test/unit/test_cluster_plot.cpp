// The cluster pictures: what the map view says (its layout, checked as data: title, labels,
// ticks, legend, the view) and a few pixels where that is what matters; the robot view's
// geometry (the base's disc around base_link, the laser low in the frame).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/mission/cluster_plot.h"
#include "assignment1/mission/table_detector.h"
#include "assignment1/sim/occupancy_grid.h"
#include "assignment1/sim/world.h"

using namespace assignment1;
using namespace assignment1::mission;

namespace {

const Pose2D kLaserInBase{0.202, 0.0, 0.0};

/// The default mission's end, on plain data: the map the simulator serves, a path from the
/// start through the corridor to Pose_B (11, 0, -45 deg), the detection there.
MapPlotInput defaultMission(bool with_map = true) {
  const sim::World world = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  MapPlotInput in;
  if (with_map) in.map = sim::rasterise(world, 0.05, 0.5);
  in.pose_b = {11.0, 0.0, -kPi / 4};
  for (double x = 0.0; x <= 11.0 + 1e-9; x += 0.1) in.path.push_back({x, 0.0, 0.0});
  in.path.push_back(in.pose_b);
  in.robot = in.pose_b;
  in.laser = in.pose_b.compose(kLaserInBase);
  in.detection = detectTables(averageScans(closed_loop::laserScans(world, in.pose_b, 20, 7)), DetectorConfig{});
  for (const Cluster& c : in.detection.clusters)
    if (c.is_table) in.tables.push_back({in.laser.transform(c.center), c.radius});
  in.detector_mode = "circle_fit";
  in.sim_time = 88.9;
  return in;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string fixed2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

bool hasEntry(const MapPlotLayout& l, LegendMark m) {
  for (const LegendEntry& e : l.legend)
    if (e.mark == m) return true;
  return false;
}

cv::Rect imageRect(const MapPlotLayout& l) { return {0, 0, l.size.width, l.size.height}; }

}  // namespace

TEST(MapPlot, TitleNamesPoseBTheDetectorAndTheSimTime) {
  const MapPlotInput in = defaultMission();
  ASSERT_EQ(in.tables.size(), 4u) << "the default world's four tables, seen from Pose_B";
  const MapPlotLayout l = layoutMapPlot(in);
  EXPECT_TRUE(l.with_map);
  std::string title;
  for (const std::string& line : l.title) title += line + "\n";
  EXPECT_TRUE(contains(title, "Pose_B")) << title;
  EXPECT_TRUE(contains(title, "x 11.00 m, y 0.00 m, yaw -0.785 rad = -45.0 deg")) << title;
  EXPECT_TRUE(contains(title, "detector circle_fit")) << title;
  EXPECT_TRUE(contains(title, "sim time 88.9 s")) << title;
  EXPECT_TRUE(contains(title, "frame map")) << title;
  EXPECT_TRUE(contains(title, "4 tables")) << title;
  EXPECT_FALSE(contains(title, "without a map")) << title;
}

TEST(MapPlot, EveryTableLabelHasItsIndexCoordinatesAndRadius) {
  const MapPlotInput in = defaultMission();
  const MapPlotLayout l = layoutMapPlot(in);
  ASSERT_EQ(l.tables.size(), in.tables.size());
  for (size_t i = 0; i < l.tables.size(); ++i) {
    const TableLabel& t = l.tables[i];
    const std::string want = std::to_string(i + 1) + " (" + fixed2(in.tables[i].center.x) + ", " +
                             fixed2(in.tables[i].center.y) + ") r=" + fixed2(in.tables[i].radius);
    EXPECT_EQ(t.text, want);
    EXPECT_TRUE(t.fitted);
    // Readable: inside the plot, over no other label and no table's circle.
    EXPECT_EQ(t.box & l.plot_area, t.box) << t.text;
    for (size_t k = 0; k < l.tables.size(); ++k) {
      if (k != i) EXPECT_EQ((t.box & l.tables[k].box).area(), 0) << t.text << " over " << l.tables[k].text;
      const cv::Point2d c = l.to_pixel(l.tables[k].center);
      const double r = l.tables[k].radius * l.to_pixel.px_per_m;
      const cv::Rect circle(int(c.x - r), int(c.y - r), int(2 * r), int(2 * r));
      EXPECT_EQ((t.box & circle).area(), 0) << t.text << " over table " << k + 1;
    }
  }
}

TEST(MapPlot, AnUnfittedRadiusIsDrawnAtTheConfiguredOneAndSaysSo) {
  MapPlotInput in = defaultMission();
  for (MapPlotTable& t : in.tables) t.radius = 0.0;  // report mode
  MapPlotConfig cfg;
  cfg.table_radius = 0.1831;
  const MapPlotLayout l = layoutMapPlot(in, cfg);
  ASSERT_FALSE(l.tables.empty());
  EXPECT_FALSE(l.tables[0].fitted);
  EXPECT_DOUBLE_EQ(l.tables[0].radius, 0.1831);
  EXPECT_TRUE(contains(l.tables[0].text, "r=0.18 (not fitted)")) << l.tables[0].text;
}

TEST(MapPlot, TicksAreRoundMetresCoveringThePathAndTheTables) {
  const MapPlotInput in = defaultMission();
  const MapPlotLayout l = layoutMapPlot(in);
  ASSERT_GE(l.x_ticks.size(), 5u);
  ASSERT_GE(l.y_ticks.size(), 3u);
  ASSERT_EQ(l.x_tick_labels.size(), l.x_ticks.size());
  ASSERT_EQ(l.y_tick_labels.size(), l.y_ticks.size());
  EXPECT_TRUE(contains(l.x_label, "[m]") && contains(l.x_label, "map")) << l.x_label;
  EXPECT_TRUE(contains(l.y_label, "[m]") && contains(l.y_label, "map")) << l.y_label;
  const double step = l.tick_step;
  for (size_t i = 0; i < l.x_ticks.size(); ++i) {
    EXPECT_NEAR(std::remainder(l.x_ticks[i], step), 0.0, 1e-9);
    EXPECT_NEAR(std::atof(l.x_tick_labels[i].c_str()), l.x_ticks[i], 1e-9) << "labels in metres";
    EXPECT_TRUE(l.x_ticks[i] >= l.view.x_min - 1e-9 && l.x_ticks[i] <= l.view.x_max + 1e-9);
    if (i) EXPECT_NEAR(l.x_ticks[i] - l.x_ticks[i - 1], step, 1e-9);
  }
  for (size_t i = 0; i < l.y_ticks.size(); ++i) EXPECT_NEAR(std::atof(l.y_tick_labels[i].c_str()), l.y_ticks[i], 1e-9);
  // Every point of the path and every table lies within one step of a tick on both sides.
  auto covered = [&](Vec2 p) {
    return l.x_ticks.front() - step <= p.x && p.x <= l.x_ticks.back() + step && l.y_ticks.front() - step <= p.y &&
           p.y <= l.y_ticks.back() + step;
  };
  for (const Pose2D& p : in.path) EXPECT_TRUE(covered(p.position())) << p.x << " " << p.y;
  for (const MapPlotTable& t : in.tables) EXPECT_TRUE(covered(t.center));
  // Labels of neighbouring ticks do not run into each other.
  EXPECT_GE(step * l.to_pixel.px_per_m, 40.0);
}

TEST(MapPlot, LegendListsEveryKindOfMark) {
  const MapPlotLayout l = layoutMapPlot(defaultMission());
  for (LegendMark m :
       {LegendMark::kPath, LegendMark::kRobot, LegendMark::kLaser, LegendMark::kPoseB, LegendMark::kReturns,
        LegendMark::kTable, LegendMark::kOccupied, LegendMark::kFree, LegendMark::kUnknown})
    EXPECT_TRUE(hasEntry(l, m)) << int(m);
  EXPECT_FALSE(hasEntry(l, LegendMark::kNoMap));
  std::string all;
  for (const LegendEntry& e : l.legend) all += e.text + "|";
  for (const char* word : {"path", "robot", "Pose_B", "table", "returns", "base_link"})
    EXPECT_TRUE(contains(all, word)) << all;
  for (size_t i = 0; i < l.legend.size(); ++i) {
    EXPECT_EQ(l.legend[i].box & imageRect(l), l.legend[i].box) << l.legend[i].text;
    EXPECT_EQ((l.legend[i].box & l.plot_area).area(), 0) << "the legend covers nothing drawn";
    for (size_t k = i + 1; k < l.legend.size(); ++k) EXPECT_EQ((l.legend[i].box & l.legend[k].box).area(), 0);
  }
}

TEST(MapPlot, TheViewHoldsWhatMattersMetresTrueWithoutAnEmptyBand) {
  const MapPlotInput in = defaultMission();
  const MapPlotLayout l = layoutMapPlot(in);
  EXPECT_EQ(l.size.width, 1000);
  EXPECT_EQ(l.plot_area & imageRect(l), l.plot_area);
  for (const Pose2D& p : in.path) EXPECT_TRUE(l.view.contains(p.position()));
  for (const MapPlotTable& t : in.tables) EXPECT_TRUE(l.view.contains(t.center));
  EXPECT_TRUE(l.view.contains(in.pose_b.position()));
  // One scale both ways: the view's corners are the plot area's.
  const cv::Point2d tl = l.to_pixel({l.view.x_min, l.view.y_max}), br = l.to_pixel({l.view.x_max, l.view.y_min});
  EXPECT_NEAR(tl.x, l.plot_area.x, 1e-6);
  EXPECT_NEAR(tl.y, l.plot_area.y, 1e-6);
  EXPECT_NEAR(br.x, l.plot_area.br().x, 1e-6);
  EXPECT_NEAR(br.y, l.plot_area.br().y, 1.0);
  // What matters (path, Pose_B, tables) spans most of the view both ways: no empty band.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  auto add = [&](Vec2 p) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  };
  for (const Pose2D& p : in.path) add(p.position());
  for (const MapPlotTable& t : in.tables) add(t.center);
  EXPECT_GT((x1 - x0) / (l.view.x_max - l.view.x_min), 0.6);
  EXPECT_GT((y1 - y0) / (l.view.y_max - l.view.y_min), 0.4);
}

TEST(MapPlot, ATallViewKeepsItsScaleAndAFlatOneItsRoomForLabels) {
  MapPlotInput in;
  in.pose_b = {0.0, 30.0, 0.0};
  for (double y = 0.0; y <= 30.0; y += 0.5) in.path.push_back({0.0, y, kPi / 2});
  MapPlotLayout l = layoutMapPlot(in);
  EXPECT_LE(l.plot_area.height, l.plot_area.width + 1);
  EXPECT_NEAR((l.view.x_max - l.view.x_min) / (l.view.y_max - l.view.y_min),
              double(l.plot_area.width) / l.plot_area.height, 0.01);
  for (const Pose2D& p : in.path) EXPECT_TRUE(l.view.contains(p.position()));
  in.pose_b = {30.0, 0.0, 0.0};
  in.path.clear();
  for (double x = 0.0; x <= 30.0; x += 0.5) in.path.push_back({x, 0.0, 0.0});
  l = layoutMapPlot(in);
  EXPECT_GE(l.plot_area.height, 0.35 * l.plot_area.width - 1);
  EXPECT_NEAR((l.view.x_max - l.view.x_min) / (l.view.y_max - l.view.y_min),
              double(l.plot_area.width) / l.plot_area.height, 0.01);
}

TEST(MapPlot, ALargeMapShowsOnlyItsPartNearWhatMatters) {
  MapPlotInput in;
  Grid g;
  g.width = g.height = 2000;  // 100 m x 100 m, all known
  g.resolution = 0.05;
  g.origin = {-50.0, -50.0};
  g.cells.assign(size_t(g.width) * size_t(g.height), 0);
  in.map = g;
  in.pose_b = {2.0, 1.0, 0.0};
  in.path = {{0, 0, 0}, {2, 1, 0}};
  MapPlotConfig cfg;
  const MapPlotLayout l = layoutMapPlot(in, cfg);
  EXPECT_GE(l.view.x_min, -0.5 - cfg.map_context - 1e-9);
  EXPECT_LE(l.view.x_max, 2.5 + cfg.map_context + 1e-9);
}

TEST(MapPlot, WithoutAMapItSaysSoAndStillDraws) {
  const MapPlotInput in = defaultMission(false);
  const MapPlotLayout l = layoutMapPlot(in);
  EXPECT_TRUE(contains(l.title[1], "drawn without a map")) << l.title[1];
  EXPECT_TRUE(hasEntry(l, LegendMark::kNoMap));
  EXPECT_FALSE(hasEntry(l, LegendMark::kOccupied));
  const cv::Mat img = drawMapPlot(in, l);
  EXPECT_EQ(img.size(), l.size);
  // A map whose cells do not fit its size is no map.
  MapPlotInput bad = in;
  bad.map = sim::rasterise(sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml"), 0.05, 0.5);
  bad.map->cells.pop_back();
  const MapPlotLayout b = layoutMapPlot(bad);
  EXPECT_FALSE(b.with_map);
  EXPECT_TRUE(contains(b.title[1], "drawn without a map")) << b.title[1];
  EXPECT_EQ(drawMapPlot(bad, b).size(), b.size);
  // An empty goal (no path, robot, table or map) is still a picture of Pose_B.
  MapPlotInput empty;
  empty.pose_b = {3.0, -2.0, 1.0};
  const MapPlotLayout e = layoutMapPlot(empty);
  EXPECT_TRUE(e.view.contains(empty.pose_b.position()));
  EXPECT_EQ(plotClustersInMap(empty).size(), e.size);
}

TEST(MapPlot, DrawsTheMapTablesAndRobotWhereTheLayoutSays) {
  const MapPlotInput in = defaultMission();
  const MapPlotConfig cfg;
  const MapPlotLayout l = layoutMapPlot(in, cfg);
  const cv::Mat img = drawMapPlot(in, l, cfg);
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.size(), l.size);
  auto at = [&](Vec2 p) {
    const cv::Point2d q = l.to_pixel(p);
    return img.at<cv::Vec3b>(int(q.y), int(q.x));
  };
  const cv::Vec3b white(255, 255, 255);
  // Each table's centre is inside the plot and marked in its colour.
  for (const TableLabel& t : l.tables) {
    const cv::Point2d q = l.to_pixel(t.center);
    ASSERT_TRUE(l.plot_area.contains(cv::Point(int(q.x), int(q.y))));
    const cv::Vec3b colour(uchar(t.colour[0]), uchar(t.colour[1]), uchar(t.colour[2]));
    EXPECT_EQ(at(t.center), colour) << t.text;
    // Its circle: the rim on the far side from the laser, which no return marks.
    const Vec2 away = t.center - in.laser.position();
    EXPECT_EQ(at(t.center + (t.radius / norm(away)) * away), colour) << t.text << ": its circle";
  }
  // The robot's disc is filled around base_link, behind the heading mark.
  const Vec2 behind = in.robot->transform({-0.7 * cfg.robot_radius, 0.0});
  EXPECT_EQ(at(behind), cv::Vec3b(200, 235, 200));
  // A wall of the start room (x = 0.79, y 0.52 .. 1.72), off the grid lines: the map's occupied grey.
  EXPECT_EQ(at({0.79, 1.23}), cv::Vec3b(70, 70, 70));
  // Free space that nothing is drawn on stays white: the main room, away from every mark.
  EXPECT_EQ(at({14.3, 1.3}), white);
}

// ---- the robot view ----

TEST(RobotPlot, DrawsTheReportsSizeWithTheLaserLowAndTheDiscOnBaseLink) {
  const sim::World w =
      sim::parseWorld("cylinders:\n  - {center: [2.402, 0.5], radius: 0.1831}\nrobot: {start: [0, 0, 0]}\n", "test");
  const Detection d = detectTables(averageScans(closed_loop::laserScans(w, {0, 0, 0}, 20, 7)), DetectorConfig{});
  ASSERT_EQ(d.tables.size(), 1u);
  PlotConfig cfg;
  const cv::Mat img = plotClusters(d, cfg);
  EXPECT_EQ(img.rows, 500);
  EXPECT_EQ(img.cols, 500);
  EXPECT_EQ(img.type(), CV_8UC3);
  const double px = kRobotViewLaserRow * 500 / cfg.range;
  const cv::Point2d laser(250.0, kRobotViewLaserRow * 500);
  auto at = [&](Vec2 p) {
    return img.at<cv::Vec3b>(int(std::lround(laser.y - p.x * px)), int(std::lround(laser.x - p.y * px)));
  };
  const cv::Vec3b white(255, 255, 255);
  // The table, 2.2 m ahead of the laser and 0.5 m left, at its centre's cross.
  EXPECT_NE(at(d.tables[0]), white);
  // The disc is the base's, centred 0.202 m behind the laser: its rim beside base_link, not
  // beside the laser.
  EXPECT_NE(at({-0.202, 0.27}), white) << "the rim, left of base_link";
  EXPECT_NE(at({-0.202, -0.27}), white) << "the rim, right of base_link";
  EXPECT_EQ(at({0.0, 0.27}), white) << "no rim left of the laser";
  // 6 m ahead reach the top; behind, the picture stops 2.6 m back, not 6.
  EXPECT_NEAR(laser.y / px, cfg.range, 1e-9);
  EXPECT_NEAR((500 - laser.y) / px, 6.0 * 0.3 / 0.7, 1e-9);
}

TEST(PathRecorder, KeepsPosesSpacedAndWithinItsBound) {
  PathRecorder r(0.05, 100);
  for (int i = 0; i < 10; ++i) r.add({0.01 * i, 0.0, 0.0});  // 1 cm steps: every 5th kept
  EXPECT_EQ(r.poses().size(), 2u);
  r.clear();
  for (int i = 0; i <= 10000; ++i) r.add({0.01 * i, 0.0, 0.0});  // 100 m
  EXPECT_LT(r.poses().size(), 100u);
  EXPECT_GT(r.poses().size(), 25u);
  EXPECT_DOUBLE_EQ(r.poses().front().x, 0.0);
  EXPECT_GE(r.poses().back().x, 100.0 - r.spacing() - 1e-9) << "the whole path, coarser";
  r.add({std::nan(""), 0.0, 0.0});
  EXPECT_TRUE(std::isfinite(r.poses().back().x));
  r.clear();
  EXPECT_TRUE(r.poses().empty());
  EXPECT_DOUBLE_EQ(r.spacing(), 0.05);
}
