// The scan self-filter's rule (nav/self_filter.h): on hand-made scans, and on the simulator's
// own laser, whose outermost beams see the robot's body as Tiago's do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "assignment1/nav/self_filter.h"
#include "assignment1/sim/laser.h"
#include "assignment1/sim/scene.h"
#include "assignment1/sim/world.h"

using namespace assignment1;

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Four beams: ahead, left, behind, right; range limits 0.05 .. 10 m.
Scan fourBeams(std::vector<float> ranges) {
  Scan s;
  s.angle_min = 0.0;
  s.angle_increment = kPi / 2;
  s.range_min = 0.05;
  s.range_max = 10.0;
  s.ranges = std::move(ranges);
  return s;
}
}  // namespace

TEST(SelfFilter, DefaultIsMoveBaseLitesRobotRadiusPlusOneMapCell) {
  EXPECT_DOUBLE_EQ(nav::SelfFilterConfig{}.radius, 0.27 + 0.05);
}

TEST(SelfFilter, ReturnsWithinTheRadiusOfTheRobotsCentreBecomeNaN) {
  // The laser 0.2 m ahead of the centre, as Tiago's (0.202 m).
  const Pose2D laser{0.2, 0.0, 0.0};
  Scan s = fourBeams({0.5f, 0.25f, 0.5f, 0.1f});
  // ahead: 0.7 m from the centre, kept; left: hypot(0.2, 0.25) = 0.3202 m, just inside, replaced;
  // behind: 0.3 m behind the centre, replaced; right: hypot(0.2, 0.1) = 0.22 m, replaced.
  EXPECT_EQ(nav::filterSelfReturns(laser, 0.321, &s), 3);
  EXPECT_FLOAT_EQ(s.ranges[0], 0.5f);
  EXPECT_TRUE(std::isnan(s.ranges[1]));
  EXPECT_TRUE(std::isnan(s.ranges[2]));
  EXPECT_TRUE(std::isnan(s.ranges[3]));
  // Just outside the radius: kept.
  Scan t = fourBeams({0.5f, 0.25f, 0.5f, 0.1f});
  EXPECT_EQ(nav::filterSelfReturns(laser, 0.31, &t), 2);
  EXPECT_FLOAT_EQ(t.ranges[1], 0.25f);
}

TEST(SelfFilter, TheLasersHeadingCounts) {
  // A laser facing backwards, 0.2 m behind the centre: its beam "behind" points forward.
  Scan s = fourBeams({0.1f, 1.0f, 0.5f, 1.0f});
  EXPECT_EQ(nav::filterSelfReturns(Pose2D{-0.2, 0.0, kPi}, 0.32, &s), 2);
  EXPECT_TRUE(std::isnan(s.ranges[0]));  // 0.3 m behind the centre
  EXPECT_TRUE(std::isnan(s.ranges[2]));  // 0.3 m ahead of it
  EXPECT_FLOAT_EQ(s.ranges[1], 1.0f);
}

TEST(SelfFilter, OnlyValidReturnsAreTouched) {
  // +inf (nothing in range), -inf (closer than range_min), NaN and a finite range beyond
  // range_max are not returns: none is replaced, even with a radius that covers everything.
  Scan s = fourBeams({kInf, -kInf, std::numeric_limits<float>::quiet_NaN(), 12.0f});
  EXPECT_EQ(nav::filterSelfReturns(Pose2D{}, 100.0, &s), 0);
  EXPECT_EQ(s.ranges[0], kInf);
  EXPECT_EQ(s.ranges[1], -kInf);
  EXPECT_TRUE(std::isnan(s.ranges[2]));
  EXPECT_EQ(s.ranges[3], 12.0f);
  // A radius of zero replaces nothing.
  Scan t = fourBeams({0.1f, 0.1f, 0.1f, 0.1f});
  EXPECT_EQ(nav::filterSelfReturns(Pose2D{}, 0.0, &t), 0);
}

TEST(SelfFilter, TheSimulatedChassisBeamsAndNothingElseOnTheDefaultWorld) {
  const sim::World world = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  const sim::Scene scene(world);
  const sim::LaserConfig config;
  const sim::Laser laser(config);
  const Pose2D mount{config.mount_x, config.mount_y, 0.0};
  std::mt19937 rng(7);
  // The start, the corridor, Pose_B, and facing a table 0.36 m from the robot's centre (just
  // beyond the radius: kept). Noise on, as the simulator publishes.
  for (const Pose2D& pose :
       {world.start, Pose2D{5.0, 0.0, 0.0}, Pose2D{11.0, 0.0, -kPi / 4}, Pose2D{10.736 - 0.1831 - 0.36, -1.665, 0.0}}) {
    const Scan raw = laser.scanAt(scene, pose, &rng);
    Scan filtered = raw;
    const int n = nav::filterSelfReturns(mount, nav::SelfFilterConfig{}.radius, &filtered);
    EXPECT_EQ(n, 2 * config.chassis_beams);
    for (size_t i = 0; i < raw.ranges.size(); ++i) {
      const bool chassis = i < size_t(config.chassis_beams) || i >= raw.ranges.size() - size_t(config.chassis_beams);
      if (chassis) {
        EXPECT_TRUE(std::isnan(filtered.ranges[i])) << "beam " << i << " at " << raw.ranges[i] << " m";
      } else {
        EXPECT_TRUE(sameBits(filtered.ranges[i], raw.ranges[i])) << "beam " << i;
      }
    }
  }
}
