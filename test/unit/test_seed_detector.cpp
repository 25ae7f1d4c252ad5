// The seed_code detector: the seed's table detection as its code runs it (the middle third of
// the beams, single linkage at 0.5 m, tables near the scan's smallest cluster variance), on
// hand-made scans and on the simulator's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "assignment1/mission/table_detector.h"
#include "assignment1/sim/simulation.h"

using namespace assignment1;
using namespace assignment1::mission;

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

DetectorConfig seedCode() {
  DetectorConfig c;
  c.mode = DetectorConfig::Mode::kSeedCode;
  return c;
}

// Tiago's laser (666 beams over +-1.9199 rad) seeing nothing.
Scan tiagoScan() {
  const sim::LaserConfig l;
  Scan s;
  s.angle_min = l.angle_min;
  s.angle_increment = l.angleIncrement();
  s.range_min = l.range_min;
  s.range_max = l.range_max;
  s.ranges.assign(size_t(l.beams), kInf);
  return s;
}

// `count` beams from `first` on, all at `range`.
void setRun(Scan* s, int first, int count, float range) {
  for (int i = first; i < first + count; ++i) s->ranges[size_t(i)] = range;
}

// Beam i's point as a LaserScan's float32 fields give it: bearing and coordinates in float.
Vec2 floatPoint(const Scan& s, int i) {
  const float a = float(s.angle_min) + float(s.angle_increment) * float(i);
  const float r = s.ranges[size_t(i)];
  return {double(r * std::cos(a)), double(r * std::sin(a))};
}

// The seed's rule, from the clusters' own variances: > 0 and within margin of the smallest.
void expectTheSeedsRule(const Detection& d, double margin) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const Cluster& c : d.clusters) smallest = std::min(smallest, c.variance);
  size_t tables = 0;
  for (const Cluster& c : d.clusters) {
    EXPECT_EQ(c.is_table, c.variance > 0.0 && c.variance - smallest <= margin) << "variance " << c.variance;
    EXPECT_EQ(c.center.x, c.centroid.x);
    EXPECT_EQ(c.center.y, c.centroid.y);
    if (c.is_table) {
      ASSERT_LT(tables, d.tables.size());
      EXPECT_EQ(d.tables[tables].x, c.center.x) << "tables in cluster order";
      EXPECT_EQ(d.tables[tables].y, c.center.y);
      ++tables;
    }
  }
  EXPECT_EQ(tables, d.tables.size());
}
}  // namespace

TEST(SeedDetector, UsesOnlyTheBeamsStrictlyInsideTheMiddleThird) {
  // 666 beams: the seed counts (angle_max - angle_min) / increment = 665 of them and keeps
  // 665 / 3 < i < 1330 / 3, that is beams 222 to 442 (bearings -0.638 to 0.632 rad).
  Scan s = tiagoScan();
  s.ranges[221] = 2.0f;
  s.ranges[222] = 5.0f;
  s.ranges[442] = 2.0f;
  s.ranges[443] = 5.0f;
  s.ranges[0] = s.ranges[665] = 1.0f;
  const Detection d = detectTables(s, seedCode());
  ASSERT_EQ(d.clusters.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const int beam = k == 0 ? 222 : 442;
    ASSERT_EQ(d.clusters[k].points.size(), 1u);
    EXPECT_EQ(d.clusters[k].points[0].x, floatPoint(s, beam).x) << "beam " << beam << ", in float as the seed";
    EXPECT_EQ(d.clusters[k].points[0].y, floatPoint(s, beam).y) << "beam " << beam;
    EXPECT_EQ(d.clusters[k].variance, 0.0);
  }
  EXPECT_TRUE(d.tables.empty()) << "lone points (variance 0) are never tables";
}

TEST(SeedDetector, CountsTheBeamsInFloatAsTheSeedDoes) {
  // 100 beams over +-2.1 rad: in double the count is 99 (window 34..65); the float32 angles
  // give 98.99..., truncated to 98: the seed's window is 33..64.
  Scan s;
  s.angle_min = -2.1;
  s.angle_increment = 4.2 / 99;
  s.range_min = 0.05;
  s.range_max = 25.0;
  s.ranges.assign(100, kInf);
  s.ranges[32] = 5.0f;
  s.ranges[33] = 2.0f;
  s.ranges[64] = 5.0f;
  s.ranges[65] = 2.0f;
  const Detection d = detectTables(s, seedCode());
  ASSERT_EQ(d.clusters.size(), 2u);
  EXPECT_EQ(d.clusters[0].points[0].x, floatPoint(s, 33).x);
  EXPECT_EQ(d.clusters[1].points[0].x, floatPoint(s, 64).x);
}

namespace {
// A world with cylinders of radius r at points given in the frame of the laser of a robot at
// `robot`, and walls (segments in that frame); the laser's noisy scan with `seed`.
struct LaserFrameWorld {
  Pose2D robot;
  Pose2D laser;
  sim::World world;
};
LaserFrameWorld laserFrameWorld(const Pose2D& robot, const std::vector<Vec2>& tables, double r,
                                const std::vector<std::pair<Vec2, Vec2>>& walls) {
  LaserFrameWorld w;
  w.robot = robot;
  w.laser = robot.compose({sim::LaserConfig{}.mount_x, sim::LaserConfig{}.mount_y, 0.0});
  auto xy = [&](Vec2 p) {
    const Vec2 m = w.laser.transform(p);
    return "[" + std::to_string(m.x) + ", " + std::to_string(m.y) + "]";
  };
  std::string yaml = "cylinders:\n";
  for (const Vec2& t : tables) yaml += "  - {center: " + xy(t) + ", radius: " + std::to_string(r) + "}\n";
  if (!walls.empty()) yaml += "walls:\n";
  for (const auto& [a, b] : walls) yaml += "  - {from: " + xy(a) + ", to: " + xy(b) + "}\n";
  yaml += "robot: {start: [" + std::to_string(robot.x) + ", " + std::to_string(robot.y) + ", " +
          std::to_string(robot.yaw) + "]}\n";
  w.world = sim::parseWorld(yaml, "test");
  return w;
}
Scan noisyScan(const LaserFrameWorld& w, unsigned seed) {
  const sim::Simulation s(w.world, sim::SimulationConfig{});
  std::mt19937 rng(seed);
  return s.laser().scanAt(s.scene(), w.robot, &rng);
}
Vec2 polar(double range, double degrees) { return polarToCartesian(range, degrees * kPi / 180.0); }
}  // namespace

TEST(SeedDetector, ATableAtSixtyDegreesIsNotSeenOneAtTenIs) {
  const double r = 0.1831;
  const LaserFrameWorld at60 = laserFrameWorld({0, 0, 0}, {polar(2.0, 60.0)}, r, {});
  const Scan s60 = noisyScan(at60, 3);
  EXPECT_TRUE(detectTables(s60, seedCode()).clusters.empty()) << "no return inside the middle third";
  DetectorConfig report;
  report.mode = DetectorConfig::Mode::kReport;
  bool seen = false;
  for (const Cluster& c : detectTables(s60, report).clusters) seen = seen || norm(c.centroid - polar(2.0, 60.0)) < r;
  EXPECT_TRUE(seen) << "the report's detector looks there";

  const LaserFrameWorld at10 = laserFrameWorld({0, 0, 0}, {polar(2.0, 10.0)}, r, {});
  const Detection d = detectTables(noisyScan(at10, 3), seedCode());
  ASSERT_EQ(d.tables.size(), 1u);
  EXPECT_LT(norm(d.tables[0] - polar(2.0, 10.0)), r) << "the centroid of the visible arc";
}

namespace {
// Clusters of designed variance on Tiago's scan, inside the window, far apart. Beams are
// 5.77 mrad apart, so a run of k beams at range R has a variance of about (R 5.77e-3)^2 (k^2 - 1) / 12.
void smallCluster(Scan* s) { setRun(s, 240, 19, 2.0f); }  // ~0.0040 m^2
void nearCluster(Scan* s) { setRun(s, 300, 17, 4.0f); }   // ~0.0128 m^2: within 0.012 of 0.004, not of 0
void farCluster(Scan* s) { setRun(s, 360, 21, 4.0f); }    // ~0.0196 m^2: more than 0.012 above 0.004
void lonePoint(Scan* s) { s->ranges[420] = 6.0f; }        // variance 0
}  // namespace

TEST(SeedDetector, TablesAreWithinTheMarginOfTheSmallestVariance) {
  Scan s = tiagoScan();
  smallCluster(&s);
  nearCluster(&s);
  Detection d = detectTables(s, seedCode());
  ASSERT_EQ(d.clusters.size(), 2u);
  EXPECT_NEAR(d.clusters[0].variance, 0.0040, 0.0002);
  EXPECT_NEAR(d.clusters[1].variance, 0.0128, 0.0002);
  EXPECT_TRUE(d.clusters[0].is_table);
  EXPECT_TRUE(d.clusters[1].is_table) << "0.0128 is over 0.012, but within 0.012 of the smallest, 0.004";
  EXPECT_EQ(d.tables.size(), 2u);
  expectTheSeedsRule(d, 0.012);
  DetectorConfig report;
  report.mode = DetectorConfig::Mode::kReport;
  EXPECT_EQ(detectTables(s, report).tables.size(), 1u) << "the report's absolute bound drops it";

  Scan t = tiagoScan();
  smallCluster(&t);
  farCluster(&t);
  d = detectTables(t, seedCode());
  ASSERT_EQ(d.clusters.size(), 2u);
  EXPECT_NEAR(d.clusters[1].variance, 0.0196, 0.0003);
  EXPECT_TRUE(d.clusters[0].is_table);
  EXPECT_FALSE(d.clusters[1].is_table) << "more than 0.012 above the smallest";
  expectTheSeedsRule(d, 0.012);

  DetectorConfig wide = seedCode();
  wide.seed_variance_margin = 0.02;
  d = detectTables(t, wide);
  EXPECT_EQ(d.tables.size(), 2u) << "the margin is the parameter's";
  expectTheSeedsRule(d, 0.02);
}

TEST(SeedDetector, ALoneReturnMakesTheMarginAnAbsoluteBound) {
  Scan s = tiagoScan();
  smallCluster(&s);
  nearCluster(&s);
  lonePoint(&s);
  const Detection d = detectTables(s, seedCode());
  ASSERT_EQ(d.clusters.size(), 3u);
  EXPECT_EQ(d.clusters[2].variance, 0.0);
  EXPECT_TRUE(d.clusters[0].is_table);
  EXPECT_FALSE(d.clusters[1].is_table) << "the smallest variance is now 0: 0.0128 is over 0.012";
  EXPECT_FALSE(d.clusters[2].is_table) << "variance 0";
  ASSERT_EQ(d.tables.size(), 1u);
  EXPECT_EQ(d.tables[0].x, d.clusters[0].centroid.x);
  expectTheSeedsRule(d, 0.012);
}

TEST(SeedDetector, TheSmallestVarianceClusterIsATableEvenAWall) {
  Scan s = tiagoScan();
  setRun(&s, 230, 200, 3.0f);  // an arc 3.5 m long: variance about 1 m^2
  const Detection d = detectTables(s, seedCode());
  ASSERT_EQ(d.clusters.size(), 1u);
  EXPECT_GT(d.clusters[0].variance, 0.5);
  EXPECT_EQ(d.tables.size(), 1u) << "the seed's rule is relative: a scan's least spread cluster always counts";
}

TEST(SeedDetector, LeavesOutInfinitiesAndNaNKeepsFiniteReturnsOutOfRange) {
  Scan base = tiagoScan();
  smallCluster(&base);
  nearCluster(&base);
  const Detection plain = detectTables(base, seedCode());
  ASSERT_EQ(plain.tables.size(), 2u);
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), -kInf, kInf}) {
    Scan s = base;
    s.ranges[250] = bad;  // inside the small cluster's run
    Scan gap = base;
    gap.ranges[250] = kInf;
    const Detection d = detectTables(s, seedCode()), g = detectTables(gap, seedCode());
    ASSERT_EQ(d.clusters.size(), g.clusters.size()) << bad;
    EXPECT_EQ(d.clusters[0].points.size(), 18u) << bad << ": left out";
    for (size_t k = 0; k < d.clusters.size(); ++k) EXPECT_EQ(d.clusters[k].centroid.x, g.clusters[k].centroid.x) << bad;
  }
  // Finite returns beyond range_max or under range_min stay points, as in the seed.
  Scan s = base;
  s.ranges[400] = 30.0f;
  s.ranges[430] = 0.01f;
  const Detection d = detectTables(s, seedCode());
  ASSERT_EQ(d.clusters.size(), 4u);
  EXPECT_EQ(d.clusters[2].points[0].x, floatPoint(s, 400).x);
  EXPECT_EQ(d.clusters[3].points[0].x, floatPoint(s, 430).x);
  EXPECT_EQ(d.tables.size(), 1u) << "and as lone points they make the bound absolute";
}

TEST(SeedDetector, FindsTheTablesInViewOnTiagosScanInTheLaserFrame) {
  // Three tables within the middle third, one at 60 degrees, a wall 7 m ahead, seen from a
  // robot off the origin and turned, so that the laser frame is neither the map's nor the base's.
  const double r = 0.1831;
  const std::vector<Vec2> in_view = {{2.0, -0.6}, {2.5, 0.4}, {3.0, 1.2}};
  std::vector<Vec2> tables = in_view;
  tables.push_back(polar(2.0, 60.0));
  const LaserFrameWorld w = laserFrameWorld({1.0, -0.5, 0.6}, tables, r, {{{7.0, -7.0}, {7.0, 7.0}}});
  for (const unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const Scan s = noisyScan(w, seed);
    ASSERT_EQ(s.ranges.size(), 666u);
    const Detection d = detectTables(s, seedCode());
    expectTheSeedsRule(d, 0.012);
    ASSERT_EQ(d.tables.size(), 3u) << "seed " << seed;
    for (size_t k = 0; k < 3; ++k) {
      // The centroid of the visible arc: about 0.8 radii in front of the centre, towards the laser.
      const double err = norm(d.tables[k] - in_view[k]);
      EXPECT_GT(err, 0.5 * r) << "table " << k << ", seed " << seed;
      EXPECT_LT(err, 1.0 * r) << "table " << k << ", seed " << seed;
      EXPECT_LT(norm(d.tables[k]), norm(in_view[k])) << "table " << k;
    }
    for (const Cluster& c : d.clusters) {
      if (c.is_table) continue;
      EXPECT_GT(c.centroid.x, 6.5) << "only the wall's pieces are left";
    }
  }
}

TEST(SeedDetector, ModeNamesRoundTrip) {
  for (const auto m :
       {DetectorConfig::Mode::kCircleFit, DetectorConfig::Mode::kReport, DetectorConfig::Mode::kSeedCode}) {
    DetectorConfig::Mode back =
        m == DetectorConfig::Mode::kReport ? DetectorConfig::Mode::kCircleFit : DetectorConfig::Mode::kReport;
    ASSERT_TRUE(parseMode(modeName(m), &back)) << modeName(m);
    EXPECT_EQ(back, m);
  }
  EXPECT_STREQ(modeName(DetectorConfig::Mode::kSeedCode), "seed_code");
  EXPECT_STREQ(modeName(DetectorConfig::Mode::kReport), "report");
  EXPECT_STREQ(modeName(DetectorConfig::Mode::kCircleFit), "circle_fit");
  DetectorConfig::Mode kept = DetectorConfig::Mode::kSeedCode;
  EXPECT_FALSE(parseMode("seed", &kept));
  EXPECT_FALSE(parseMode("seed_code ", &kept));
  EXPECT_EQ(kept, DetectorConfig::Mode::kSeedCode);
}
