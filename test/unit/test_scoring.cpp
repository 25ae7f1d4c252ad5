// How a mission's reported tables are scored against the world's (eval::scoreTables).
#include <gtest/gtest.h>

#include "assignment1/eval/scoring.h"

using namespace assignment1;
using namespace assignment1::eval;

TEST(Scoring, NearestPairsFirstOneToOne) {
  // Two reports near table 0; the nearer one is table 0, the other is false (table 1 is too far).
  const std::vector<TrueTable> truth{{{0.0, 0.0}, true}, {{1.0, 0.0}, true}, {{5.0, 5.0}, false}};
  const TableScore s = scoreTables({{0.06, 0.0}, {0.01, 0.0}, {5.02, 5.0}}, truth, 0.10);
  EXPECT_EQ(s.match, (std::vector<int>{1, -1, 2}));
  EXPECT_EQ(s.is_false, (std::vector<bool>{true, false, false}));
  EXPECT_EQ(s.found, 1);
  EXPECT_EQ(s.missed, 1);
  EXPECT_EQ(s.found_uncounted, 1) << "a table out of clear view, reported all the same, is not false";
  EXPECT_EQ(s.false_tables, 1);
  EXPECT_NEAR(s.max_error, 0.01, 1e-12) << "the out-of-view table's 0.02 is not held against it";
  ASSERT_EQ(s.errors.size(), 1u);
}

TEST(Scoring, NothingReportedMissesWhatCounts) {
  const TableScore s = scoreTables({}, {{{0.0, 0.0}, true}, {{1.0, 0.0}, false}});
  EXPECT_EQ(s.found, 0);
  EXPECT_EQ(s.missed, 1);
  EXPECT_EQ(s.false_tables, 0);
  EXPECT_EQ(s.max_error, 0.0);
}
