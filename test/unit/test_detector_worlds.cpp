// The table detector's default mode on generated worlds, as the server runs it (the laser at
// Pose_B, detection_scans averaged): seeds 1000-1019, from the tuning range 1000-9999 (seeds
// from 20000 up are kept for the reported figures; bench/detector_eval prints them).
#include <gtest/gtest.h>

#include <cstdio>

#include "assignment1/mission/mission.h"
#include "support/detector_eval.h"

using namespace assignment1;
using namespace assignment1::detector_eval;

TEST(DetectorWorlds, EveryTableInViewWithinTwoCentimetresAndNoFalseOne) {
  int in_view = 0, found = 0, false_tables = 0;
  double worst = 0.0;
  for (std::uint64_t seed = 1000; seed < 1020; ++seed) {
    const SeedScore s = evaluateSeed(seed, mission::DetectorConfig{}, mission::MissionConfig{}.detection_scans);
    for (const TableScore& t : s.tables) {
      if (!t.in_view) continue;
      ++in_view;
      EXPECT_TRUE(t.found) << "seed " << seed << ": missed the table at (" << t.center.x << ", " << t.center.y
                           << "), radius " << t.radius << ", " << t.range << " m away";
      if (!t.found) continue;
      ++found;
      worst = std::max(worst, t.error);
      EXPECT_LE(t.error, 0.02) << "seed " << seed << ": table at (" << t.center.x << ", " << t.center.y << ")";
      EXPECT_NEAR(t.fitted_radius, t.radius, 0.02) << "seed " << seed;
    }
    for (const FalseTable& f : s.false_tables) {
      ++false_tables;
      ADD_FAILURE() << "seed " << seed << ": a false table at (" << f.at.x << ", " << f.at.y << "), radius "
                    << f.radius;
    }
  }
  EXPECT_GE(in_view, 60) << "about 3.5 tables in view per seed";
  std::printf("20 seeds: %d of %d tables in view found, %d false, worst centre error %.2f cm\n", found, in_view,
              false_tables, 100 * worst);
}
