// A mission's reported tables scored against the world's cylinders: which were found, missed
// or false, and how far off. Shared by the evaluation command and the regression tests, so
// that both count the same way.
#pragma once

#include <vector>

#include "assignment1/common/geometry.h"

namespace assignment1::eval {

/// A table of the world: where it is, and whether it counts for recall (in clear view).
struct TrueTable {
  Vec2 center;
  bool counts = true;
};

struct TableScore {
  std::vector<int> match;      // per true table: the index of the reported table it is, or -1
  std::vector<bool> is_false;  // per reported table: matches no true table
  int found = 0;               // true tables that count, and were reported
  int missed = 0;              // true tables that count, and were not
  int found_uncounted = 0;     // true tables that do not count, reported all the same
  int false_tables = 0;
  std::vector<double> errors;  // centre error of every found table that counts, in true table order
  double max_error = 0.0;      //   and the largest (a partly hidden table is not held to them)
};

/// One to one, nearest pairs first: a reported table is the true table within
/// `match_distance` of it that no nearer report took.
TableScore scoreTables(const std::vector<Vec2>& reported, const std::vector<TrueTable>& truth,
                       double match_distance = 0.10);

}  // namespace assignment1::eval
