// Unicycle kinematics: exact integration and the velocity/acceleration limits.
#include <gtest/gtest.h>

#include <cmath>

#include "assignment1/sim/unicycle.h"

using namespace assignment1;
using namespace assignment1::sim;

TEST(Kinematics, StraightLineIsExact) {
  const Pose2D p = integrate({1, 2, kPi / 2}, {0.5, 0.0}, 4.0);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 4.0, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2, 1e-12);
}

TEST(Kinematics, ArcIsExact) {
  // v = 1, w = 1 for pi seconds: half a circle of radius 1, ending at (0, 2) facing -x.
  const Pose2D p = integrate({0, 0, 0}, {1.0, 1.0}, kPi);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(p.yaw), kPi, 1e-12);
}

TEST(Kinematics, SmallStepsComposeToOneLargeStep) {
  Pose2D p{0.3, -0.2, 0.4};
  const Twist t{0.7, -0.9};
  for (int i = 0; i < 1000; ++i) p = integrate(p, t, 0.003);
  const Pose2D q = integrate({0.3, -0.2, 0.4}, t, 3.0);
  EXPECT_NEAR(p.x, q.x, 1e-9);
  EXPECT_NEAR(p.y, q.y, 1e-9);
  EXPECT_NEAR(p.yaw, q.yaw, 1e-9);
}

TEST(Kinematics, RotationInPlaceKeepsPosition) {
  const Pose2D p = integrate({1, 1, 0}, {0.0, 2.0}, 0.5);
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_DOUBLE_EQ(p.y, 1.0);
  EXPECT_NEAR(p.yaw, 1.0, 1e-12);
}

TEST(Kinematics, LimitsClampVelocityAndAcceleration) {
  UnicycleLimits l;
  l.max_vel_x = 1.0;
  l.min_vel_x = -0.5;
  l.max_vel_theta = 1.5;
  l.acc_lim_x = 1.0;
  l.acc_lim_theta = 2.0;
  Twist t = applyLimits({5.0, -5.0}, {}, l, 0.1);
  EXPECT_NEAR(t.v, 0.1, 1e-12);  // acceleration-limited
  EXPECT_NEAR(t.w, -0.2, 1e-12);
  for (int i = 0; i < 100; ++i) t = applyLimits({5.0, -5.0}, t, l, 0.1);
  EXPECT_NEAR(t.v, 1.0, 1e-12);  // velocity-limited
  EXPECT_NEAR(t.w, -1.5, 1e-12);
  for (int i = 0; i < 100; ++i) t = applyLimits({-5.0, 0.0}, t, l, 0.1);
  EXPECT_NEAR(t.v, -0.5, 1e-12);
}

TEST(Geometry, PoseAlgebra) {
  const Pose2D a{1, 2, 0.5}, b{-0.3, 0.7, -1.2};
  const Pose2D ab = a.compose(b), back = a.inverse().compose(ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.yaw, b.yaw, 1e-12);
  EXPECT_NEAR(normalizeAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalizeAngle(-kPi), kPi, 1e-12);
}
