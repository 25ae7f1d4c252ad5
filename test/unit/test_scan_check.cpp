// The scan validator every node applies before an algorithm reads a scan.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "assignment1/common/scan_check.h"

using namespace assignment1;

namespace {
// Tiago's laser: 666 beams over +-1.9199 rad.
constexpr double kMin = -1.9199, kMax = 1.9199, kInc = 2 * 1.9199 / 665;
std::string problem(double amin, double amax, double inc, double rmin, double rmax, size_t n) {
  return scanGeometryProblem(amin, amax, inc, rmin, rmax, n);
}
}  // namespace

TEST(ScanCheck, AcceptsTiagosLaserAndADriverRoundingTheLastBeam) {
  EXPECT_EQ(problem(kMin, kMax, kInc, 0.05, 25.0, 666), "");
  EXPECT_EQ(problem(kMin, kMax, kInc, 0.05, 25.0, 665), "");  // angle_max one beam short
  EXPECT_EQ(problem(kMin, kMax, kInc, 0.05, 25.0, 667), "");
  EXPECT_EQ(problem(-kPi, kPi - 2 * kPi / 360, 2 * kPi / 360, 0.1, 30.0, 360), "");  // a full turn
}

TEST(ScanCheck, RefusesRangesThatDoNotFitTheAngles) {
  EXPECT_EQ(problem(kMin, kMax, kInc, 0.05, 25.0, 1998), "1998 ranges for 666 angles");
  EXPECT_EQ(problem(kMin, kMax, kInc, 0.05, 25.0, 10), "10 ranges for 666 angles");
  EXPECT_EQ(problem(kMin, kMax, kInc, 0.05, 25.0, 0), "no ranges");
}

TEST(ScanCheck, RefusesBadIncrementsAnglesAndLimits) {
  EXPECT_NE(problem(kMin, kMax, -kInc, 0.05, 25.0, 666).find("angle_increment"), std::string::npos);
  EXPECT_NE(problem(kMin, kMax, 0.0, 0.05, 25.0, 666).find("not positive"), std::string::npos);
  EXPECT_EQ(problem(NAN, kMax, kInc, 0.05, 25.0, 666), "non-finite angles");
  EXPECT_EQ(problem(kMin, kMax, INFINITY, 0.05, 25.0, 666), "non-finite angles");
  EXPECT_EQ(problem(kMax, kMin, kInc, 0.05, 25.0, 666), "angle_max is not above angle_min");
  EXPECT_EQ(problem(-10.0, 10.0, 0.01, 0.05, 25.0, 2001), "the angles span more than a turn");
  EXPECT_EQ(problem(kMin, kMax, kInc, 30.0, 25.0, 666), "range_min is not in [0, range_max)");
  EXPECT_EQ(problem(kMin, kMax, kInc, -1.0, 25.0, 666), "range_min is not in [0, range_max)");
  EXPECT_EQ(problem(kMin, kMax, kInc, 0.05, NAN, 666), "non-finite range limits");
}

TEST(ScanCheck, AllNanRangesSayNothing) {
  EXPECT_EQ(scanRangesProblem(std::vector<float>(666, NAN)), "every range is NaN");
  std::vector<float> open_space(666, INFINITY);  // nothing in range: a valid answer
  EXPECT_EQ(scanRangesProblem(open_space), "");
  std::vector<float> one(666, NAN);
  one[300] = 2.0f;
  EXPECT_EQ(scanRangesProblem(one), "");
}
