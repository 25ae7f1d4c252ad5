// Live tuning in the core: the corridor law's terms (what the server publishes on
// ~corridor_law_terms) add up to its command, and a new law or detector configuration takes
// effect at the next scan without a kick from the derivative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "assignment1/mission/corridor_law.h"
#include "assignment1/mission/mission.h"

using namespace assignment1;
using namespace assignment1::mission;

namespace {

// Tiago's laser (666 beams over +-1.9199 rad) in a corridor: the left wall `left` m and the
// right one `right` m from the laser, and a box face `ahead` m in front (+inf: none).
Scan corridor(double left, double right, double ahead = INFINITY, double stamp = 0.0) {
  Scan s;
  s.stamp = stamp;
  s.angle_min = -1.9199;
  s.angle_increment = 2 * 1.9199 / 665;
  s.range_min = 0.05;
  s.range_max = 25.0;
  for (int i = 0; i < 666; ++i) {
    const double b = s.bearing(size_t(i)), sb = std::sin(b), cb = std::cos(b);
    double r = INFINITY;
    if (sb > 1e-6) r = std::min(r, left / sb);
    if (sb < -1e-6) r = std::min(r, right / -sb);
    if (cb > 1e-6) r = std::min(r, ahead / cb);
    s.ranges.push_back(r < 20.0 ? float(r) : INFINITY);
  }
  return s;
}

// One table of radius `radius` at `center` in the laser's frame, nothing else.
Scan table(Vec2 center, double radius, double stamp) {
  Scan s = corridor(1e9, 1e9, INFINITY, stamp);
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const double b = s.bearing(i), along = std::cos(b) * center.x + std::sin(b) * center.y;
    const double disc = along * along - (center.x * center.x + center.y * center.y) + radius * radius;
    s.ranges[i] = disc >= 0.0 ? float(along - std::sqrt(disc)) : INFINITY;
  }
  return s;
}

// The law's own equations, checked on what it returned.
void expectTermsAddUp(const CorridorCommand& c, const CorridorLawConfig& cfg) {
  ASSERT_TRUE(c.valid);
  EXPECT_DOUBLE_EQ(c.error, c.heading + c.centering + c.z_rot_clockwise + c.z_rot_counterclockwise);
  EXPECT_DOUBLE_EQ(c.proportional, cfg.kp * c.error);
  EXPECT_DOUBLE_EQ(c.derivative, -cfg.kd * (c.error - c.prev_error));
  const double raw = c.proportional + c.derivative;
  if (cfg.mode == CorridorLawConfig::Mode::kCentering) {
    EXPECT_DOUBLE_EQ(c.angular, std::clamp(raw, -cfg.max_angular_velocity, cfg.max_angular_velocity));
    EXPECT_EQ(c.saturated, std::abs(raw) > cfg.max_angular_velocity);
    const double clipped = std::clamp(c.goal_angle, -cfg.max_goal_angle, cfg.max_goal_angle);
    EXPECT_DOUBLE_EQ(c.heading, cfg.heading_gain * clipped);
  } else {
    EXPECT_DOUBLE_EQ(c.angular, raw);
    EXPECT_DOUBLE_EQ(c.heading, c.goal_angle);
    EXPECT_EQ(c.centering, 0.0);
  }
  EXPECT_DOUBLE_EQ(c.linear, cfg.linear_velocity);
}

}  // namespace

TEST(LawTerms, AddUpToTheCommandInBothModes) {
  for (const auto mode : {CorridorLawConfig::Mode::kCentering, CorridorLawConfig::Mode::kReport}) {
    CorridorLawConfig cfg;
    cfg.mode = mode;
    CorridorLaw law(cfg);
    // Off the middle of a 0.9 m corridor, then nearer the right wall with a box 0.5 m ahead on
    // the collision path: every term non-zero in turn.
    const CorridorCommand a = law.update(corridor(0.55, 0.35));
    expectTermsAddUp(a, cfg);
    EXPECT_EQ(a.prev_error, 0.0) << "zero before the first scan, as in the report";
    const CorridorCommand b = law.update(corridor(0.6, 0.3, 0.5));
    expectTermsAddUp(b, cfg);
    EXPECT_DOUBLE_EQ(b.prev_error, a.error);
    EXPECT_NE(b.z_rot_clockwise + b.z_rot_counterclockwise, 0.0) << "the box is on the collision path";
    if (mode == CorridorLawConfig::Mode::kCentering) {
      EXPECT_DOUBLE_EQ(a.centering, cfg.centering_gain * (a.left - a.right) / (a.left + a.right));
      EXPECT_GT(a.centering, 0.0) << "nearer the right wall: steer left, to the middle";
    }
  }
}

TEST(LawTerms, ALimitedCommandSaysSo) {
  CorridorLawConfig cfg;
  cfg.kp = 20.0;
  CorridorLaw law(cfg);
  const CorridorCommand c = law.update(corridor(0.6, 0.3));
  expectTermsAddUp(c, cfg);
  EXPECT_TRUE(c.saturated);
  EXPECT_DOUBLE_EQ(std::abs(c.angular), cfg.max_angular_velocity);
}

TEST(LiveTuning, ANewGainActsAtTheNextScanWithTheDerivativeKept) {
  CorridorLawConfig cfg;
  CorridorLaw law(cfg);
  const CorridorCommand a = law.update(corridor(0.55, 0.35));
  cfg.kp = 0.5;
  cfg.kd = 0.3;
  cfg.linear_velocity = 0.2;
  law.setConfig(cfg);
  const CorridorCommand b = law.update(corridor(0.5, 0.4));
  expectTermsAddUp(b, cfg);
  // kp, kd and the speed act after the error is formed: the error means what it meant, so the
  // derivative runs on against the previous scan's.
  EXPECT_DOUBLE_EQ(b.prev_error, a.error);
  EXPECT_DOUBLE_EQ(b.angular, 0.5 * b.error - 0.3 * (b.error - a.error));
  EXPECT_DOUBLE_EQ(b.linear, 0.2);
}

TEST(LiveTuning, ARedefinedErrorRestartsTheDerivativeWithoutAKick) {
  for (const bool switch_mode : {false, true}) {
    CorridorLawConfig cfg;
    CorridorLaw law(cfg);
    law.update(corridor(0.55, 0.35));
    if (switch_mode)
      cfg.mode = CorridorLawConfig::Mode::kReport;
    else
      cfg.centering_gain = 2.0;
    law.setConfig(cfg);
    const Scan same = corridor(0.55, 0.35);
    const CorridorCommand b = law.update(same);
    expectTermsAddUp(b, cfg);
    // Against the old error, the derivative would be kd times the change of definition.
    EXPECT_DOUBLE_EQ(b.prev_error, b.error);
    EXPECT_EQ(b.derivative, 0.0);
    const CorridorCommand c = law.update(corridor(0.5, 0.4));
    expectTermsAddUp(c, cfg);
    EXPECT_DOUBLE_EQ(c.prev_error, b.error) << "and from then on as before";
    EXPECT_NE(c.derivative, 0.0);
  }
}

TEST(LiveTuning, TheMissionTakesANewLawAtTheNextScanAndPassesItsTermsOut) {
  MissionConfig mc;
  Mission m(mc, [](const std::string&, double, Pose2D* laser, std::string*) {
    *laser = {};
    return true;
  });
  m.start({5.0, 0.0, 0.0, true}, 0.0);
  const Mission::Step a = m.onScan(corridor(0.55, 0.35, INFINITY, 0.1), "laser", 0.1);
  ASSERT_TRUE(a.law.has_value());
  EXPECT_DOUBLE_EQ(a.law->stamp, 0.1);
  EXPECT_EQ(a.law->frame, "laser");
  EXPECT_DOUBLE_EQ(a.cmd->v, 0.1);
  EXPECT_DOUBLE_EQ(a.cmd->w, a.law->terms.angular) << "the terms are those of the command sent";

  CorridorLawConfig law = mc.law;
  law.linear_velocity = 0.2;
  law.kd = 0.0;
  m.setLawConfig(law);
  const Mission::Step b = m.onScan(corridor(0.5, 0.4, INFINITY, 0.2), "laser", 0.2);
  ASSERT_TRUE(b.law.has_value());
  EXPECT_DOUBLE_EQ(b.cmd->v, 0.2);
  EXPECT_DOUBLE_EQ(b.law->terms.linear, 0.2);
  EXPECT_DOUBLE_EQ(b.cmd->w, b.law->terms.proportional) << "kd 0: no derivative";
  EXPECT_DOUBLE_EQ(b.law->terms.prev_error, a.law->terms.error);

  // The next goal starts with the new law (and the report's zero previous error).
  m.cancel();
  m.start({5.0, 0.0, 0.0, true}, 1.0);
  const Mission::Step c = m.onScan(corridor(0.5, 0.4, INFINITY, 1.1), "laser", 1.1);
  EXPECT_DOUBLE_EQ(c.cmd->v, 0.2);
  EXPECT_EQ(c.law->terms.prev_error, 0.0);
  EXPECT_FALSE(m.onMoveBaseFeedback({0.0, 0.0}, 1.2).law) << "only scans the law acts on carry terms";
}

TEST(LiveTuning, TheMissionTakesANewDetectorAtTheNextDetection) {
  for (const bool retune : {false, true}) {
    MissionConfig mc;
    mc.detection_scans = 4;
    Mission m(mc, [](const std::string&, double, Pose2D* laser, std::string*) {
      *laser = {};
      return true;
    });
    m.start({2.0, 0.0, 0.0, false}, 0.0);
    m.tick(0.1, true);
    m.onMoveBaseDone(true, "SUCCEEDED", "Goal reached.", 1.0);
    Mission::Step s;
    for (int i = 0; i < 4; ++i) {
      // Halfway through the averaging, only tables of 0.30-0.40 m: the 0.25 m one is not one.
      if (retune && i == 2) {
        DetectorConfig d = mc.detector;
        d.min_table_radius = 0.30;
        m.setDetectorConfig(d);
      }
      s = m.onScan(table({2.0, 0.3}, 0.25, 1.1 + 0.1 * i), "laser", 1.1 + 0.1 * i);
      EXPECT_FALSE(s.law) << "no law at detection";
    }
    ASSERT_EQ(s.outcome, Mission::Outcome::kSucceeded);
    ASSERT_EQ(s.tables.size(), retune ? 0u : 1u);
    if (!retune) {
      EXPECT_NEAR(s.tables[0].position.x, 2.0, 1e-3);
      EXPECT_NEAR(s.tables[0].radius, 0.25, 1e-3);
    }
  }
}
