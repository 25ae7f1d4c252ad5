// Ray casting and disc sweeps against Bullet geometry, checked against closed-form answers.
#include <gtest/gtest.h>

#include <cmath>

#include "assignment1/sim/laser.h"
#include "assignment1/sim/scene.h"

using namespace assignment1;
using namespace assignment1::sim;

namespace {
World oneWallAndOneTable() {
  // A wall whose near face is x = 2.9, and a table of radius 0.5 at (1.5, -3).
  return parseWorld(
      "walls:\n  - {from: [3, -2], to: [3, 2], thickness: 0.2}\n"
      "cylinders:\n  - {center: [1.5, -3], radius: 0.5}\n"
      "robot: {start: [0, 0, 0]}\n",
      "test");
}
}  // namespace

TEST(Scene, BeamAgainstWallReturnsItsDistance) {
  const Scene scene(oneWallAndOneTable());
  EXPECT_NEAR(scene.castRay({0, 0}, 0.0, 25.0, 0.1), 2.9, 1e-3);
  EXPECT_NEAR(scene.castRay({0, 0}, 0.5, 25.0, 0.1), 2.9 / std::cos(0.5), 1e-3);
  EXPECT_NEAR(scene.castRay({1, 2}, -0.3, 25.0, 0.1), 1.9 / std::cos(0.3), 1e-3);
}

TEST(Scene, BeamThatMissesIsInfinite) {
  const Scene scene(oneWallAndOneTable());
  EXPECT_TRUE(std::isinf(scene.castRay({0, 0}, kPi, 25.0, 0.1)));
  EXPECT_TRUE(std::isinf(scene.castRay({0, 0}, 0.0, 2.5, 0.1))) << "the wall is beyond max range";
  EXPECT_TRUE(std::isinf(scene.castRay({0, 0}, 0.0, 25.0, 3.0))) << "a beam above the wall's top";
}

TEST(Scene, CylinderHitsMatchTheAnalyticIntersection) {
  const Scene scene(oneWallAndOneTable());
  const Vec2 c{1.5, -3.0};
  const double r = 0.5;
  int hits = 0;
  for (double bearing = -1.3; bearing <= -0.9; bearing += 0.01) {
    const Vec2 d{std::cos(bearing), std::sin(bearing)};
    const double b = dot(d, c), disc = b * b - dot(c, c) + r * r;
    const double got = scene.castRay({0, 0}, bearing, 25.0, 0.1);
    if (disc < 0) {
      EXPECT_TRUE(std::isinf(got)) << "bearing " << bearing;
      continue;
    }
    ++hits;
    EXPECT_NEAR(got, b - std::sqrt(disc), 1e-3) << "bearing " << bearing;
  }
  EXPECT_GT(hits, 20);
}

TEST(Scene, DiscSweepStopsAtContact) {
  const Scene scene(oneWallAndOneTable());
  const SweepResult s = scene.sweepDisc({0, 0}, {3, 0}, 0.27);
  EXPECT_NEAR(s.fraction * 3.0, 2.9 - 0.27, 1e-3);
  EXPECT_EQ(s.obstacle, "walls[0]");
  EXPECT_NEAR(s.normal.x, -1.0, 1e-3);  // from the wall towards the robot
  EXPECT_DOUBLE_EQ(scene.sweepDisc({0, 0}, {0, 2}, 0.27).fraction, 1.0);
  const SweepResult t = scene.sweepDisc({1.5, 0}, {1.5, -3}, 0.27);
  EXPECT_NEAR(t.fraction * 3.0, 3.0 - 0.5 - 0.27, 1e-3);
  EXPECT_EQ(t.obstacle, "cylinders[0]");
}

TEST(Scene, DiscOverlapNamesTheObstacle) {
  const Scene scene(oneWallAndOneTable());
  EXPECT_EQ(scene.discOverlap({0, 0}, 0.27), "");
  EXPECT_EQ(scene.discOverlap({2.7, 0}, 0.27), "walls[0]");
  EXPECT_EQ(scene.discOverlap({1.5, -2.3}, 0.27), "cylinders[0]");
}

TEST(Laser, TiagosBaseMeetsItsOutermostBeamsOnly) {
  // The Gazebo model's chassis: the grooves of PMB2's front wedge, beams 0-18 and 647-665 at
  // 0.107-0.125 m, whatever chassis_beams says; every other beam sees the world.
  const Scene scene(oneWallAndOneTable());
  LaserConfig cfg;
  cfg.noise_stddev = 0.0;
  cfg.chassis_segments = tiagoChassis();
  cfg.chassis_beams = 5;
  const std::vector<float> r = Laser(cfg).scanAt(scene, {0, 0, 0}).ranges;
  for (int i = 0; i < 666; ++i) {
    const bool body = i <= 18 || i >= 647;
    if (body) {
      EXPECT_GT(r[size_t(i)], 0.10f) << i;
      EXPECT_LT(r[size_t(i)], 0.13f) << i;
    } else {
      EXPECT_TRUE(r[size_t(i)] > 0.5f) << "beam " << i << " sees the body at " << r[size_t(i)];
    }
  }
  cfg.chassis_occlusion = false;
  EXPECT_TRUE(std::isinf(Laser(cfg).scanAt(scene, {0, 0, 0}).ranges[0]));
}

TEST(Laser, ChassisOcclusionAndReturnsPerREP117) {
  const Scene scene(oneWallAndOneTable());
  LaserConfig cfg;
  cfg.noise_stddev = 0.0;
  const std::vector<float> with = Laser(cfg).scanAt(scene, {0, 0, 0}).ranges;
  ASSERT_EQ(with.size(), 666u);
  for (int i : {0, 19, 646, 665}) {
    EXPECT_GT(with[size_t(i)], cfg.range_min) << i;
    EXPECT_LT(with[size_t(i)], 0.3) << "beam " << i << " should see the chassis";
  }
  EXPECT_GT(with[20], 0.3);
  cfg.chassis_occlusion = false;
  const std::vector<float> without = Laser(cfg).scanAt(scene, {0, 0, 0}).ranges;
  EXPECT_TRUE(std::isinf(without[0]) && without[0] > 0) << "nothing behind-left: +inf";
  // Beams start at the mount point 0.202 m ahead of base_link.
  const double bearing = cfg.angle_min + 332 * cfg.angleIncrement();
  EXPECT_NEAR(without[332], (2.9 - 0.202) / std::cos(bearing), 1e-3);
  // A wall closer than range_min gives -inf.
  cfg.range_min = 3.0;
  EXPECT_TRUE(std::isinf(Laser(cfg).scanAt(scene, {0, 0, 0}).ranges[333]));
  EXPECT_LT(Laser(cfg).scanAt(scene, {0, 0, 0}).ranges[333], 0.0f);
}

TEST(Laser, NoiseHasTheConfiguredSpread) {
  const Scene scene(oneWallAndOneTable());
  LaserConfig cfg;
  cfg.noise_stddev = 0.005;
  const Laser laser(cfg);
  std::mt19937 rng(7);
  double sum = 0, sum2 = 0;
  const int n = 400;
  const double truth = Laser([&] {
                         LaserConfig c = cfg;
                         c.noise_stddev = 0;
                         return c;
                       }())
                           .scanAt(scene, {0, 0, 0})
                           .ranges[333];
  for (int i = 0; i < n; ++i) {
    const double e = laser.scanAt(scene, {0, 0, 0}, &rng).ranges[333] - truth;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(stddev, 0.005, 0.0008);
}
