#include "assignment1/eval/scoring.h"

#include <algorithm>

namespace assignment1::eval {

TableScore scoreTables(const std::vector<Vec2>& reported, const std::vector<TrueTable>& truth, double match_distance) {
  struct Pair {
    double d;
    size_t reported, table;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < reported.size(); ++i)
    for (size_t j = 0; j < truth.size(); ++j)
      if (const double d = norm(reported[i] - truth[j].center); d <= match_distance) pairs.push_back({d, i, j});
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  TableScore s;
  s.match.assign(truth.size(), -1);
  s.is_false.assign(reported.size(), true);
  for (const Pair& p : pairs) {
    if (!s.is_false[p.reported] || s.match[p.table] >= 0) continue;
    s.is_false[p.reported] = false;
    s.match[p.table] = int(p.reported);
  }
  for (size_t j = 0; j < truth.size(); ++j) {
    if (s.match[j] < 0) {
      s.missed += truth[j].counts ? 1 : 0;
      continue;
    }
    (truth[j].counts ? s.found : s.found_uncounted) += 1;
    if (!truth[j].counts) continue;
    const double e = norm(reported[size_t(s.match[j])] - truth[j].center);
    s.errors.push_back(e);
    s.max_error = std::max(s.max_error, e);
  }
  s.false_tables = int(std::count(s.is_false.begin(), s.is_false.end(), true));
  return s;
}

}  // namespace assignment1::eval
