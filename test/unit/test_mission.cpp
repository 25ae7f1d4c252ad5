// The mission's algorithms: the corridor control law (literally the report's), the end of the
// corridor, and both table detectors on scans from the simulator's own ray caster.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/mission/corridor_law.h"
#include "assignment1/mission/mission.h"
#include "assignment1/mission/table_detector.h"

using namespace assignment1;
using namespace assignment1::mission;

namespace {
// n beams over [-pi/2, pi/2], all at `range`.
Scan flatScan(int n, float range) {
  Scan s;
  s.angle_min = -kPi / 2;
  s.angle_increment = kPi / (n - 1);
  s.range_min = 0.05;
  s.range_max = 25.0;
  s.ranges.assign(size_t(n), range);
  return s;
}
CorridorLawConfig reportLaw() {
  CorridorLawConfig c;
  c.mode = CorridorLawConfig::Mode::kReport;
  return c;
}
}  // namespace

TEST(CorridorLaw, ReportFormulaOnHandMadeScans) {
  Scan s = flatScan(201, 3.0f);
  s.ranges[130] = 5.0f;  // the farthest reading
  s.ranges[95] = 0.4f;   // closest on the right half (beams 20..100), 0.4 m nearly ahead
  CorridorLaw law(reportLaw());
  const CorridorCommand a = law.update(s);
  const double goal = s.bearing(130);
  EXPECT_DOUBLE_EQ(a.goal_angle, goal);
  const Vec2 right = s.point(95);
  ASSERT_LT(std::abs(right.x), 0.7);
  ASSERT_LT(std::abs(right.y), 0.2);
  const double d_right = s.ranges[95], d_left = 0.5f;  // as the scan holds them (float)
  EXPECT_DOUBLE_EQ(a.z_rot_counterclockwise, 1.0 / d_right);
  EXPECT_DOUBLE_EQ(a.z_rot_clockwise, 0.0) << "the left half's closest point (3 m) is off the path";
  const double e1 = goal + 1.0 / d_right;
  EXPECT_DOUBLE_EQ(a.error, e1);
  EXPECT_DOUBLE_EQ(a.angular, 1.0 * e1 - 0.66 * (e1 - 0.0)) << "prev_error starts at 0";
  EXPECT_DOUBLE_EQ(a.linear, 0.1);

  // Next scan: a left point on the collision path turns clockwise; the D term uses e1.
  Scan t = flatScan(201, 3.0f);
  t.ranges[40] = 6.0f;
  t.ranges[104] = 0.5f;  // left half (beams 100..180)
  const CorridorCommand b = law.update(t);
  EXPECT_DOUBLE_EQ(b.z_rot_clockwise, -1.0 / d_left);
  EXPECT_DOUBLE_EQ(b.z_rot_counterclockwise, 0.0);
  const double e2 = t.bearing(40) - 1.0 / d_left;
  EXPECT_DOUBLE_EQ(b.error, e2);
  EXPECT_DOUBLE_EQ(b.angular, 1.0 * e2 - 0.66 * (e2 - e1));
}

TEST(CorridorLaw, IgnoresTheChassisBeamsAndPointsOffThePath) {
  Scan s = flatScan(201, 3.0f);
  s.ranges[5] = 20.0f;   // farthest, but among the first 20 beams: ignored
  s.ranges[195] = 0.2f;  // closest, but among the last 20: ignored
  s.ranges[150] = 4.0f;
  s.ranges[60] = 0.5f;  // closest right point, at about -0.9 rad: y = -0.39, off the path
  CorridorLaw law(reportLaw());
  const CorridorCommand c = law.update(s);
  EXPECT_DOUBLE_EQ(c.goal_angle, s.bearing(150));
  EXPECT_DOUBLE_EQ(c.z_rot_counterclockwise, 0.0);
  EXPECT_DOUBLE_EQ(c.z_rot_clockwise, 0.0);
  Scan empty = flatScan(201, std::numeric_limits<float>::infinity());
  EXPECT_FALSE(law.update(empty).valid);
  EXPECT_EQ(law.update(empty).linear, 0.0) << "no returns: do not drive blind";
}

TEST(CorridorLaw, ParametersChangeTheGains) {
  CorridorLawConfig c = reportLaw();
  c.kp = 2.0;
  c.kd = 0.0;
  c.linear_velocity = 0.3;
  Scan s = flatScan(201, 3.0f);
  s.ranges[120] = 5.0f;
  CorridorLaw law(c);
  const CorridorCommand out = law.update(s);
  EXPECT_DOUBLE_EQ(out.angular, 2.0 * s.bearing(120));
  EXPECT_DOUBLE_EQ(out.linear, 0.3);
}

namespace {
closed_loop::MissionRun corridorFrom(const Pose2D& start, CorridorLawConfig::Mode mode) {
  sim::World w = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  w.start = start;
  sim::Simulation s(w, sim::SimulationConfig{});
  CorridorLawConfig c;
  c.mode = mode;
  return closed_loop::driveCorridor(s, c);
}
}  // namespace

TEST(CorridorLaw, DefaultModeReachesTheEndFromTheWholeStartBox) {
  // x and y within 0.3 m of the start pose, yaw within 20 degrees: a 5 x 5 x 5 grid.
  for (double dx : {-0.3, -0.15, 0.0, 0.15, 0.3})
    for (double dy : {-0.3, -0.15, 0.0, 0.15, 0.3})
      for (double deg : {-20.0, -10.0, 0.0, 10.0, 20.0}) {
        const closed_loop::MissionRun r = corridorFrom({dx, dy, deg * kPi / 180}, CorridorLawConfig::Mode::kCentering);
        EXPECT_TRUE(r.corridor_done) << dx << " " << dy << " " << deg;
        EXPECT_EQ(r.collisions, 0u) << dx << " " << dy << " " << deg;
        EXPECT_GT(r.corridor_end_pose.x, 6.0) << "past the corridor's end, not at the door posts";
        EXPECT_LT(r.corridor_end_pose.x, 7.0) << "detected soon after it";
      }
}

TEST(CorridorLaw, BothModesThroughAPlainStraightCorridor) {
  for (const auto mode : {CorridorLawConfig::Mode::kReport, CorridorLawConfig::Mode::kCentering}) {
    sim::Simulation s(sim::loadWorldFile(WORLDS_DIR "/straight_corridor.yaml"), sim::SimulationConfig{});
    CorridorLawConfig c;
    c.mode = mode;
    const closed_loop::MissionRun r = closed_loop::driveCorridor(s, c);
    EXPECT_TRUE(r.corridor_done);
    EXPECT_EQ(r.collisions, 0u);
    EXPECT_GT(r.corridor_end_pose.x, 5.3) << "the corridor ends at x = 5.5";
    EXPECT_LT(r.corridor_end_pose.x, 6.5);
  }
}

TEST(CorridorLaw, ReportModeFromTheNominalStart) {
  const closed_loop::MissionRun r = corridorFrom({0, 0, 0}, CorridorLawConfig::Mode::kReport);
  EXPECT_TRUE(r.corridor_done);
  EXPECT_EQ(r.collisions, 0u);
  // ...but not from everywhere in the box: from 0.3 m left it meets the door's edge.
  const closed_loop::MissionRun off = corridorFrom({0, 0.3, 0}, CorridorLawConfig::Mode::kReport);
  EXPECT_GT(off.collisions, 0u) << "if this passes, the report's law got better: update doc/design.md, "
                                   "\"Where this differs from the report, and why\"";
}

namespace {
// A noisy scan from `pose` in `world` (the mean of `scans`), as the simulator's laser sees it.
Scan simScan(const sim::World& world, const Pose2D& pose, int scans = 1, unsigned seed = 7) {
  return averageScans(closed_loop::laserScans(world, pose, scans, seed));
}
Vec2 toMap(const Pose2D& robot, Vec2 in_laser) { return robot.compose({0.202, 0.0, 0.0}).transform(in_laser); }
sim::World worldOf(const std::string& entries) {
  return sim::parseWorld(entries + "robot: {start: [0, 0, 0]}\n", "test");
}
DetectorConfig reportDetector() {
  DetectorConfig c;
  c.mode = DetectorConfig::Mode::kReport;
  return c;
}
}  // namespace

TEST(Detector, ReportModeFindsAnIsolatedTableAtItsArcsCentroid) {
  const sim::World w = worldOf(
      "cylinders:\n  - {center: [2.2, 0.5], radius: 0.1831}\n"
      "walls:\n  - {from: [5, -3], to: [5, 3]}\n");
  const Pose2D robot{0, 0, 0};
  const Detection d = detectTables(simScan(w, robot), reportDetector());
  ASSERT_EQ(d.tables.size(), 1u);
  // The centroid of the visible arc lies about 0.8 radii in front of the true centre.
  const Vec2 c = toMap(robot, d.tables[0]);
  const double err = norm(c - Vec2{2.2, 0.5});
  EXPECT_GT(err, 0.5 * 0.1831);
  EXPECT_LT(err, 1.0 * 0.1831);
  EXPECT_LT(norm(c), norm(Vec2{2.2, 0.5})) << "biased towards the robot";
  int walls = 0;  // the wall, cut in two by the table's shadow
  for (const Cluster& cl : d.clusters)
    if (!cl.is_table) {
      ++walls;
      EXPECT_GT(cl.variance, 0.012);
    }
  EXPECT_GE(walls, 1);
}

TEST(Detector, ReportModeMergesATableNearAWall) {
  // 0.25 m between the table's surface and the wall: closer than eps = 0.5.
  const sim::World w = worldOf(
      "cylinders:\n  - {center: [2.5, 0.0], radius: 0.1831}\n"
      "walls:\n  - {from: [3.0081, -3], to: [3.0081, 3]}\n");
  const Detection d = detectTables(simScan(w, {0, 0, 0}), reportDetector());
  EXPECT_TRUE(d.tables.empty()) << "the table joins the wall's cluster, whose variance is a wall's";
}

namespace {
// The server's scans: detection_scans of them, averaged.
const int kScans = MissionConfig{}.detection_scans;

// The one table found from `robot`, its centre in the map frame and its radius.
void expectOneTable(const sim::World& w, const Pose2D& robot, Vec2 centre, double radius, const std::string& what) {
  const Detection d = detectTables(simScan(w, robot, kScans), DetectorConfig{});
  ASSERT_EQ(d.tables.size(), 1u) << what;
  for (const Cluster& c : d.clusters)
    if (c.is_table) {
      EXPECT_LT(norm(toMap(robot, c.center) - centre), 0.02) << what;
      EXPECT_NEAR(c.radius, radius, 0.01) << what;
    }
}
}  // namespace

TEST(Detector, CircleFitFindsTablesOfEverySizeWithTheirRadius) {
  for (const double r : {0.10, 0.25, 0.40})
    for (const double range : {1.0, 2.5, 4.0}) {
      const sim::World w =
          worldOf("cylinders:\n  - {center: [" + std::to_string(range) + ", 0.3], radius: " + std::to_string(r) +
                  "}\nwalls:\n  - {from: [6, -4], to: [6, 4]}\n");
      const Pose2D robot{-0.202, 0, 0};  // the laser at the origin
      expectOneTable(w, robot, {range, 0.3}, r, "radius " + std::to_string(r) + " at " + std::to_string(range) + " m");
    }
}

TEST(Detector, CircleFitFindsATableFifteenCentimetresFromAWall) {
  // The wall along y = -3 (its face at y = -2.925); the table's surface 0.15 m from that face.
  for (const double r : {0.10, 0.1831, 0.40}) {
    const double cy = -2.925 + 0.15 + r;
    const sim::World w = worldOf("cylinders:\n  - {center: [3.0, " + std::to_string(cy) +
                                 "], radius: " + std::to_string(r) + "}\nwalls:\n  - {from: [-1, -3], to: [8, -3]}\n");
    // Facing the wall across the table, obliquely, and side-on (looking along the wall from
    // near it, where the range jumps little from the table to the wall behind it).
    for (const Pose2D& robot : {Pose2D{3.0, cy + 1.5, -kPi / 2}, Pose2D{1.0, cy + 1.2, -0.5}, Pose2D{0.0, -2.6, 0.0},
                                Pose2D{-0.5, cy, 0.0}, Pose2D{6.5, -2.5, kPi}})
      expectOneTable(
          w, robot, {3.0, cy}, r,
          "radius " + std::to_string(r) + " from (" + std::to_string(robot.x) + ", " + std::to_string(robot.y) + ")");
  }
}

TEST(Detector, CircleFitSplitsTwoTablesThirtyCentimetresApart) {
  for (const double r : {0.10, 0.25}) {
    const double gap = 0.3 + 2 * r;  // centre to centre
    const sim::World w = worldOf("cylinders:\n  - {center: [3.0, 0.0], radius: " + std::to_string(r) +
                                 "}\n  - {center: [3.0, " + std::to_string(gap) + "], radius: " + std::to_string(r) +
                                 "}\nwalls:\n  - {from: [6, -4], to: [6, 4]}\n");
    // Face on, obliquely, and nearly in line: from (3 + dx, -3) the near table hides a part of
    // the far one (up to its centre at dx = r (3 + gap) / gap).
    const double dx = 1.4 * r * (3.0 + gap) / gap;
    for (const Pose2D& robot : {Pose2D{0, 0.5 * gap, 0}, Pose2D{0.5, -1.5, 0.5}, Pose2D{3.0 + dx, -3.0, kPi / 2}}) {
      const Detection d = detectTables(simScan(w, robot, kScans), DetectorConfig{});
      ASSERT_EQ(d.tables.size(), 2u) << "radius " << r << " from " << robot.x << "," << robot.y;
      for (const Vec2& t : d.tables) {
        const Vec2 m = toMap(robot, t);
        EXPECT_LT(std::min(norm(m - Vec2{3.0, 0.0}), norm(m - Vec2{3.0, gap})), 0.02) << m.x << "," << m.y;
      }
    }
  }
}

TEST(Detector, CircleFitIgnoresLegsCornersWallEndsDoorPostsBoxesAndShelves) {
  // A wall end and a corner, desk legs, a shelf against a wall, a box at 45 degrees pointing a
  // corner at the robot, a doorway's two posts, a free-standing partition's end.
  const sim::World w = worldOf(
      "walls:\n  - {from: [3, -2], to: [3, 2]}\n  - {from: [3, 2], to: [0, 2]}\n  - {from: [1.5, -1], to: [1.5, "
      "-0.2]}\n"
      "  - {from: [-2, -3], to: [-2, -0.45]}\n  - {from: [-2, 0.45], to: [-2, 3]}\n  - {from: [0.5, -3.5], to: [-1, "
      "-3.5]}\n"
      "boxes:\n  - {center: [2, 0.5], size: [0.05, 0.05]}\n  - {center: [2, 1.2], size: [0.05, 0.05]}\n"
      "  - {center: [1.3, 1.2], size: [0.05, 0.05]}\n  - {center: [1.3, 0.5], size: [0.05, 0.05]}\n"
      "  - {center: [2.6, -1.2], size: [0.4, 0.9]}\n  - {center: [-1.0, 1.5], size: [0.4, 0.4], yaw: 0.7854}\n"
      "  - {center: [0.3, -2.0], size: [0.3, 0.5], yaw: 0.5}\n  - {center: [2.78, 1.0], size: [0.3, 0.8]}\n");
  for (const Pose2D& robot : {Pose2D{0, 0, 0}, Pose2D{0.3, 0.5, 0.3}, Pose2D{0, -0.5, -0.3}, Pose2D{0, 0, kPi},
                              Pose2D{0.2, 0.3, 2.3}, Pose2D{-0.5, -1.0, -2.0}, Pose2D{0.5, -1.5, -1.2}}) {
    const Detection d = detectTables(simScan(w, robot, kScans), DetectorConfig{});
    EXPECT_TRUE(d.tables.empty()) << "from " << robot.x << "," << robot.y << "," << robot.yaw << ": a table at "
                                  << (d.tables.empty() ? Vec2{} : toMap(robot, d.tables[0])).x << ","
                                  << (d.tables.empty() ? Vec2{} : toMap(robot, d.tables[0])).y;
  }
}

TEST(Detector, CircleFitOnTheDefaultWorldFromEveryPoseB) {
  const sim::World w = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  std::vector<Vec2> truth;
  for (const sim::Obstacle& o : w.obstacles)
    if (o.footprint.kind == sim::Footprint::Kind::kCircle) truth.push_back(o.footprint.center);
  sim::Simulation s(w, sim::SimulationConfig{});
  const sim::LaserConfig& l = s.config().laser;
  double worst = 0.0, sum = 0.0;
  int found_count = 0;
  for (const Pose2D& pose : {Pose2D{11, 0, -kPi / 4}, Pose2D{12, -2, 0}, Pose2D{11, 1, -kPi / 2}, Pose2D{10.5, 1, 0.5},
                             Pose2D{10.8, -0.2, -0.4}}) {
    // In view: at least a fitting's worth of noise-free beams land on the table.
    const std::vector<float> clean = s.laser().scanAt(s.scene(), pose).ranges;
    std::vector<bool> in_view(truth.size(), false);
    for (size_t k = 0; k < truth.size(); ++k) {
      int hits = 0;
      for (size_t i = size_t(l.chassis_beams); i + size_t(l.chassis_beams) < clean.size(); ++i)
        if (std::isfinite(clean[i]) &&
            norm(toMap(pose, polarToCartesian(clean[i], l.angle_min + double(i) * l.angleIncrement())) - truth[k]) <
                0.2)
          ++hits;
      in_view[k] = hits >= DetectorConfig{}.min_segment_points;
    }
    const Detection d = detectTables(simScan(w, pose, kScans), DetectorConfig{});
    std::vector<bool> found(truth.size(), false);
    for (const Cluster& c : d.clusters) {
      if (!c.is_table) continue;
      const Vec2 m = toMap(pose, c.center);
      size_t best = 0;
      for (size_t k = 1; k < truth.size(); ++k)
        if (norm(m - truth[k]) < norm(m - truth[best])) best = k;
      const double e = norm(m - truth[best]);
      EXPECT_LT(e, 0.01) << "pose " << pose.x << "," << pose.y << ": a false or poor table at " << m.x << "," << m.y;
      EXPECT_NEAR(c.radius, 0.1831, 0.01);
      worst = std::max(worst, e), sum += e, ++found_count;
      found[best] = true;
    }
    for (size_t k = 0; k < truth.size(); ++k)
      EXPECT_TRUE(found[k] || !in_view[k]) << "pose " << pose.x << "," << pose.y << " missed table " << k + 1;
  }
  EXPECT_EQ(found_count, 16) << "the 16 in view over the 5 poses";
  std::printf("default world, 5 Pose_B: %d tables, centre error mean %.2f mm, worst %.2f mm\n", found_count,
              1000 * sum / std::max(1, found_count), 1000 * worst);
}

TEST(Detector, FitPolylineIsExactOnACornerAndNotOnAnArc) {
  std::vector<Vec2> corner;
  for (double t = 0; t <= 0.3; t += 0.02) corner.push_back({1.0 + t, 0.0});
  for (double t = 0.02; t <= 0.3; t += 0.02) corner.push_back({1.3, t});
  EXPECT_LT(fitPolyline(corner), 1e-6);
  std::vector<Vec2> arc;
  for (double a = 2.0; a <= 4.0; a += 0.05) arc.push_back({1.0 + 0.3 * std::cos(a), -2.0 + 0.3 * std::sin(a)});
  EXPECT_GT(fitPolyline(arc), 0.005);
}

TEST(Detector, DbscanMatchesBruteForceSingleLinkage) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> pts(150);
    for (Vec2& p : pts) p = {u(rng), u(rng) * 0.5};
    // Brute force: label propagation over all pairs closer than eps.
    const double eps = 0.3;
    std::vector<int> label(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) label[i] = int(i);
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t i = 0; i < pts.size(); ++i)
        for (size_t j = 0; j < pts.size(); ++j)
          if (norm(pts[i] - pts[j]) <= eps && label[j] < label[i]) label[i] = label[j], changed = true;
    }
    std::vector<int> sizes;
    for (size_t i = 0; i < pts.size(); ++i)
      if (label[i] == int(i)) sizes.push_back(int(std::count(label.begin(), label.end(), label[i])));
    std::vector<int> got;
    for (const Cluster& c : dbscan(pts, eps, 1)) got.push_back(int(c.points.size()));
    std::sort(sizes.begin(), sizes.end());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, sizes) << "trial " << trial;
  }
  // With min_points > 1 a lone point is noise.
  const std::vector<Cluster> c = dbscan({{0, 0}, {0.1, 0}, {0.2, 0}, {5, 5}}, 0.15, 2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].points.size(), 3u);
}

TEST(Detector, FitCircleIsExactOnAnArc) {
  std::vector<Vec2> arc;
  for (double a = 2.0; a <= 4.0; a += 0.05) arc.push_back({1.0 + 0.3 * std::cos(a), -2.0 + 0.3 * std::sin(a)});
  Vec2 c;
  double r;
  EXPECT_LT(fitCircle(arc, 0.0, &c, &r), 1e-9);
  EXPECT_NEAR(c.x, 1.0, 1e-9);
  EXPECT_NEAR(c.y, -2.0, 1e-9);
  EXPECT_NEAR(r, 0.3, 1e-9);
}

TEST(Detector, AverageScansKeepsOnlyBeamsValidInEveryScan) {
  Scan a = flatScan(5, 1.0f), b = flatScan(5, 2.0f);
  b.ranges[2] = std::numeric_limits<float>::infinity();
  const Scan m = averageScans({a, b});
  EXPECT_FLOAT_EQ(m.ranges[0], 1.5f);
  EXPECT_TRUE(std::isinf(m.ranges[2]));
}

// The whole mission in-process: the server's Mission with the navigator as its move_base,
// on the simulator core: the same code the nodes run, without ROS in between.
TEST(Mission, WholeMissionOnTheDefaultWorldWithAndWithoutTheLaw) {
  const sim::World world = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  for (const bool law : {true, false}) {
    sim::Simulation s(world, sim::SimulationConfig{});
    const closed_loop::MissionRun r = closed_loop::runMission(s, {11.0, 0.0, -kPi / 4, law}, MissionConfig{});
    ASSERT_EQ(r.outcome, Mission::Outcome::kSucceeded) << r.text;
    EXPECT_EQ(r.collisions, 0u);
    EXPECT_EQ(r.corridor_done, law);
    std::vector<std::string> fixed_lines;
    int distance_lines = 0, corridor_lines = 0;
    for (const std::string& line : r.feedback) {
      if (line.rfind("Distance to Pose_B: ", 0) == 0) {
        ++distance_lines;
        EXPECT_NE(line.find(" m along move_base's plan"), std::string::npos)
            << "the navigator's plan is there: " << line;
      } else if (line.rfind("In the corridor: ", 0) == 0) {
        ++corridor_lines;
      } else {
        fixed_lines.push_back(line);
      }
      EXPECT_EQ(isProgressLine(line), line.rfind("Distance", 0) == 0 || line.rfind("In the corridor", 0) == 0);
    }
    // The corridor takes 60-66 s: one line every 5 s of it.
    if (law)
      EXPECT_GE(corridor_lines, 11);
    else
      EXPECT_EQ(corridor_lines, 0);
    std::vector<std::string> expected = {kStartedMoveBase, kArrived, kStartingDetection, kFinishedDetection};
    if (law) expected.insert(expected.begin(), {kStartedLaw, kCorridorEnd});
    EXPECT_EQ(fixed_lines, expected);
    EXPECT_GT(distance_lines, 10) << "about one a second while move_base drives";
    std::vector<Vec2> cylinders;
    for (const sim::Obstacle& o : world.obstacles)
      if (o.footprint.kind == sim::Footprint::Kind::kCircle) cylinders.push_back(o.footprint.center);
    ASSERT_EQ(r.tables.size(), cylinders.size());
    for (const Vec2& c : cylinders) {
      double best = 1e9;
      for (const Table& t : r.tables) best = std::min(best, norm(t.position - c));
      EXPECT_LT(best, 0.05) << "table at (" << c.x << ", " << c.y << ")";
    }
  }
}
