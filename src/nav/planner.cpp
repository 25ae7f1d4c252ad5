#include "assignment1/nav/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>

namespace assignment1::nav {

namespace {
std::string describe(const char* what, Vec2 p) {
  char text[160];
  std::snprintf(text, sizeof text, what, p.x, p.y);
  return text;
}

PlanResult failure(PlanResult::Status s, std::string reason) {
  PlanResult r;
  r.status = s;
  r.reason = std::move(reason);
  return r;
}

// The nearest cell that is not lethal, within `radius` of c (breadth first), or c itself.
Cell escape(const Costmap& m, Cell c, double radius) {
  if (!m.lethal(c)) return c;
  const int reach = int(std::ceil(radius / m.resolution()));
  Cell best = c;
  double best_d = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      const double d = std::hypot(dx, dy);
      if (d <= reach && d < best_d && m.contains(n) && !m.lethal(n)) best = n, best_d = d;
    }
  return best;
}
}  // namespace

PlanResult checkGoal(const Costmap& m, Vec2 goal) {
  Cell g;
  if (!m.toCell(goal, &g))
    return failure(PlanResult::Status::kGoalOutsideMap, describe("the goal (%.2f, %.2f) is outside the map", goal));
  if (m.clearance(g) < 0.5 * m.resolution())
    return failure(PlanResult::Status::kGoalBlocked, describe("the goal (%.2f, %.2f) is in an occupied cell", goal));
  if (m.lethal(g))
    return failure(PlanResult::Status::kGoalBlocked,
                   describe("the goal (%.2f, %.2f) is too close to an obstacle for the robot's radius", goal));
  PlanResult ok;
  ok.status = PlanResult::Status::kOk;
  return ok;
}

PlanResult plan(const Costmap& m, Vec2 start, Vec2 goal, const PlannerConfig& config) {
  PlanResult check = checkGoal(m, goal);
  if (check.status != PlanResult::Status::kOk) return check;
  Cell s0, g;
  m.toCell(goal, &g);
  if (!m.toCell(start, &s0))
    return failure(PlanResult::Status::kStartOutsideMap, describe("the robot (%.2f, %.2f) is outside the map", start));
  const Cell s = escape(m, s0, config.start_escape_radius);
  if (m.lethal(s))
    return failure(PlanResult::Status::kNoPath, describe("the robot (%.2f, %.2f) is boxed in by obstacles", start));

  const int w = m.width(), h = m.height();
  const size_t n = size_t(w) * size_t(h);
  std::vector<float> cost_so_far(n, std::numeric_limits<float>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  using Entry = std::pair<float, int>;  // f, cell index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  auto idx = [w](Cell c) { return c.y * w + c.x; };
  auto heuristic = [&](int x, int y) { return float(std::hypot(x - g.x, y - g.y)); };
  const int source = idx(s), target = idx(g);
  cost_so_far[size_t(source)] = 0.0f;
  open.push({heuristic(s.x, s.y), source});
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static const float kLen[8] = {1, 1, 1, 1, float(M_SQRT2), float(M_SQRT2), float(M_SQRT2), float(M_SQRT2)};
  const float factor = float(config.cost_factor) / Costmap::kMaxInflated;

  while (!open.empty()) {
    const int cur = open.top().second;
    open.pop();
    if (closed[size_t(cur)]) continue;
    closed[size_t(cur)] = 1;
    if (cur == target) break;
    const int cx = cur % w, cy = cur / w;
    for (int k = 0; k < 8; ++k) {
      const Cell nb{cx + kDx[k], cy + kDy[k]};
      if (!m.contains(nb)) continue;
      const int ni = idx(nb);
      if (closed[size_t(ni)]) continue;
      const uint8_t c = m.cost(nb);
      if (c >= Costmap::kLethal) continue;
      // No diagonal step past a lethal corner: the straight line between the two cells' centres
      // grazes it, and so would the robot following the path.
      if (k >= 4 && (m.lethal({cx + kDx[k], cy}) || m.lethal({cx, cy + kDy[k]}))) continue;
      const float step = kLen[k] * (1.0f + factor * c);
      const float candidate = cost_so_far[size_t(cur)] + step;
      if (candidate < cost_so_far[size_t(ni)]) {
        cost_so_far[size_t(ni)] = candidate;
        parent[size_t(ni)] = cur;
        open.push({candidate + heuristic(nb.x, nb.y), ni});
      }
    }
  }
  if (!closed[size_t(target)])
    return failure(PlanResult::Status::kNoPath, describe("no path from the robot to the goal (%.2f, %.2f)", goal));

  PlanResult r;
  r.status = PlanResult::Status::kOk;
  for (int c = target; c != -1; c = parent[size_t(c)]) r.path.push_back(m.toWorld({c % w, c / w}));
  std::reverse(r.path.begin(), r.path.end());
  // Begin at the robot's own position, not its cell's centre (before the escape step, if any).
  if (s0 == s)
    r.path.front() = start;
  else
    r.path.insert(r.path.begin(), start);
  r.path.back() = goal;
  return r;
}

}  // namespace assignment1::nav
