// The move_base stand-in's core: distance transform, costmap layers, A*, path tracking.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/nav/costmap.h"
#include "assignment1/nav/path_tracker.h"
#include "assignment1/nav/planner.h"
#include "assignment1/sim/occupancy_grid.h"
#include "assignment1/sim/unicycle.h"

using namespace assignment1;
using namespace assignment1::nav;

namespace {
// An empty w x h map (metres) at 0.05 m with optional occupied rectangles [x0, x1) x [y0, y1).
Grid emptyMap(double w, double h) {
  Grid m;
  m.resolution = 0.05;
  m.width = int(std::lround(w / m.resolution));
  m.height = int(std::lround(h / m.resolution));
  m.cells.assign(size_t(m.width) * size_t(m.height), 0);
  return m;
}
void block(Grid* m, double x0, double y0, double x1, double y1) {
  for (int y = 0; y < m->height; ++y)
    for (int x = 0; x < m->width; ++x) {
      const double cx = (x + 0.5) * m->resolution, cy = (y + 0.5) * m->resolution;
      if (cx >= x0 && cx < x1 && cy >= y0 && cy < y1) m->cells[size_t(y) * size_t(m->width) + size_t(x)] = 100;
    }
}
double length(const std::vector<Vec2>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += norm(p[i] - p[i - 1]);
  return l;
}
}  // namespace

TEST(DistanceTransform, MatchesBruteForce) {
  std::mt19937 rng(3);
  const int w = 23, h = 17;
  std::vector<uint8_t> occ(size_t(w * h), 0);
  for (auto& o : occ) o = (rng() % 13) == 0;
  const std::vector<float> d = distanceTransform(occ, w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double best = 1e18;
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          if (occ[size_t(j * w + i)]) best = std::min(best, std::hypot(i - x, j - y));
      EXPECT_NEAR(d[size_t(y * w + x)], best, 1e-3) << x << "," << y;
    }
}

TEST(Costmap, InflationMakesCellsNearObstaclesLethal) {
  Grid m = emptyMap(4, 4);
  block(&m, 2.0, 0.0, 2.1, 4.0);  // a wall at x in [2, 2.1)
  const Costmap cm(m, CostmapConfig{});
  EXPECT_TRUE(cm.freeAt({1.0, 2.0}));
  EXPECT_FALSE(cm.freeAt({1.8, 2.0})) << "0.2 m from the wall, closer than the 0.27 m radius";
  Cell near, mid, far;
  cm.toCell({1.65, 2.0}, &near);
  cm.toCell({1.5, 2.0}, &mid);
  cm.toCell({1.0, 2.0}, &far);
  EXPECT_GT(cm.cost(near), cm.cost(mid)) << "cost decays away from the wall";
  EXPECT_EQ(cm.cost(far), 0);
  EXPECT_FALSE(cm.freeAt({-1.0, 2.0})) << "outside the map";
}

TEST(Costmap, ObstacleLayerMarksAndClears) {
  Costmap cm(emptyMap(6, 4), CostmapConfig{});
  const Vec2 sensor{1.0, 2.0};
  const Vec2 robot{0.8, 2.0};
  cm.updateFromScan(sensor, robot, {{2.5, 2.0}}, {true});
  EXPECT_GT(cm.markedCells(), 0);
  EXPECT_FALSE(cm.freeAt({2.4, 2.0})) << "a seen table blocks like a wall";
  // Later beams pass through where it was (it moved away): cleared.
  cm.updateFromScan(sensor, robot, {{3.5, 2.0}}, {false});
  EXPECT_EQ(cm.markedCells(), 0);
  EXPECT_TRUE(cm.freeAt({2.4, 2.0}));
  // Hits beyond obstacle_range are not marked.
  cm.updateFromScan(sensor, robot, {{4.0, 2.0}}, {true});
  EXPECT_EQ(cm.markedCells(), 0);
  // Returns off the robot's own chassis are not obstacles.
  cm.updateFromScan(sensor, robot, {{0.7, 2.2}, {0.75, 1.8}}, {true, true});
  EXPECT_EQ(cm.markedCells(), 0);
}

TEST(Costmap, ASeenObstacleIsAsNearAsItsReturn) {
  // A return at the near corner of its cell: a cell 0.30 m from that cell's centre is 0.28 m
  // from the return itself, and the robot's centre there (up to half a cell off) could touch.
  Costmap cm(emptyMap(6, 4), CostmapConfig{});
  cm.updateFromScan({1.2, 2.0}, {1.0, 2.0}, {{2.502, 2.002}}, {true});
  ASSERT_EQ(cm.markedCells(), 1);
  Cell c;
  cm.toCell({2.21, 2.01}, &c);  // centre (2.225, 2.025)
  EXPECT_NEAR(cm.clearance(c), std::hypot(2.502 - 2.225, 2.025 - 2.002), 1e-6);
  EXPECT_TRUE(cm.lethal(c)) << "0.278 m less half a cell is within the 0.27 m radius";
  cm.toCell({2.16, 2.01}, &c);  // centre (2.175, 2.025): 0.328 m
  EXPECT_FALSE(cm.lethal(c));
}

TEST(Costmap, AStaticObstacleNearTheRobotIsWhereTheLaserSeesIt) {
  // A desk's leg on the map, one cell; it really stands at its cell's corner. Seen from 0.7 m,
  // its return makes lethal a cell that the map alone would not; once the robot is farther
  // than static_refine_range, the map alone holds it again.
  Grid m = emptyMap(6, 4);
  block(&m, 2.0, 2.0, 2.05, 2.05);  // the cell with centre (2.025, 2.025)
  Costmap cm(m, CostmapConfig{});
  Cell c;
  cm.toCell({1.72, 2.03}, &c);  // centre (1.725, 2.025): 0.30 m from the leg's cell centre
  EXPECT_FALSE(cm.lethal(c));
  cm.updateFromScan({1.5, 2.0}, {1.3, 2.0}, {{2.001, 2.001}}, {true});
  EXPECT_EQ(cm.markedCells(), 0) << "not an obstacle the map lacks";
  EXPECT_TRUE(cm.lethal(c)) << "0.277 m from the return, less half a cell: within the radius";
  cm.updateFromScan({4.7, 2.0}, {4.5, 2.0}, {{5.5, 2.0}}, {false});
  EXPECT_FALSE(cm.lethal(c));
}

TEST(Costmap, AnObstacleBesideTheRobotStaysMarked) {
  // A table seen from afar, then passed 0.28 m from the robot's centre: its near edge stays in
  // the obstacle layer (clearing the footprint clears the robot's own disc, 0.27 m, only), or
  // the robot would drive on into it believing the edge farther than it is.
  Costmap cm(emptyMap(6, 4), CostmapConfig{});
  cm.updateFromScan({1.2, 2.0}, {1.0, 2.0}, {{2.5, 2.27}}, {true});
  ASSERT_EQ(cm.markedCells(), 1);
  const Vec2 robot{2.5, 2.0};  // beside it now: its cell 0.276 m away
  cm.updateFromScan(robot + Vec2{0.2, 0.0}, robot, {{4.5, 2.0}}, {false});
  EXPECT_EQ(cm.markedCells(), 1);
  EXPECT_FALSE(cm.freeAt(robot)) << "too close for the robot's radius";
  // What lies inside the robot's own disc is cleared: the robot stands there.
  cm.updateFromScan({1.2, 2.0}, {1.0, 2.0}, {{2.5, 2.20}}, {true});
  ASSERT_EQ(cm.markedCells(), 2);
  cm.updateFromScan(robot + Vec2{0.2, 0.0}, robot, {{4.5, 2.0}}, {false});
  EXPECT_EQ(cm.markedCells(), 1);
}

TEST(Costmap, ABeamClearsAMarkOnlyWhereItWasSeen) {
  // A return at the corner of its cell; a later beam crosses the cell 3 cm beside it (grazing
  // the table's edge): the mark stays. A beam through where the return was clears it.
  Costmap cm(emptyMap(6, 4), CostmapConfig{});
  const Vec2 sensor{1.0, 2.0};
  cm.updateFromScan(sensor, {0.8, 2.0}, {{2.502, 2.002}}, {true});
  ASSERT_EQ(cm.markedCells(), 1);
  cm.updateFromScan(sensor, {0.8, 2.0}, {{3.5, 2.0 + 2.5 * 0.03 / 1.52}}, {false});  // y 2.03 at x 2.52
  EXPECT_EQ(cm.markedCells(), 1);
  cm.updateFromScan(sensor, {0.8, 2.0}, {{3.5, 2.0 + 2.5 * 0.002}}, {false});
  EXPECT_EQ(cm.markedCells(), 0);
}

TEST(Costmap, AGrazingBeamDoesNotClearItsNeighboursReturn) {
  Costmap cm(emptyMap(6, 4), CostmapConfig{});
  // The first beam ends on a table's edge; the second grazes that edge on its way to a wall
  // beyond obstacle_range. Both come in one scan: the edge stays marked.
  cm.updateFromScan({1.0, 2.0}, {0.8, 2.0}, {{2.51, 2.0}, {5.5, 2.03}}, {true, true});
  EXPECT_GT(cm.markedCells(), 0);
  EXPECT_FALSE(cm.freeAt({2.3, 2.0}));
}

TEST(Costmap, ScanToBeamsKeepsHitsAndFreeBeamsOnly) {
  Scan s;
  s.angle_min = -kPi / 2;
  s.angle_increment = kPi / 2;
  s.range_min = 0.1;
  s.range_max = 5.0;
  const float inf = std::numeric_limits<float>::infinity();
  s.ranges = {1.0f, inf, -inf, NAN, 6.0f, 0.05f};  // at bearings -pi/2, 0, pi/2, ...
  ScanBeams beams;
  beams.set({1.0, 2.0, kPi / 2}, s, 3.0);  // the laser faces +y
  const std::vector<Vec2>& ends = beams.ends();
  const std::vector<bool>& hits = beams.isHit();
  ASSERT_EQ(ends.size(), 2u) << "-inf, NaN and finite returns out of [range_min, range_max] say nothing";
  EXPECT_TRUE(hits[0]);
  EXPECT_NEAR(ends[0].x, 2.0, 1e-9) << "beam 0 looks right of the laser: +x";
  EXPECT_NEAR(ends[0].y, 2.0, 1e-9);
  EXPECT_FALSE(hits[1]) << "+inf: nothing in range";
  EXPECT_NEAR(ends[1].x, 1.0, 1e-9);
  EXPECT_NEAR(ends[1].y, 5.0, 1e-9) << "cleared up to clear_range";
}

namespace {
// The obstacle layer and the clearances as the costmap computed them before it kept its work
// between updates: every beam traced, and on every change every mark's distances recomputed
// from scratch, a square root per cell (a cell marked again, and nothing else, changes nothing).
struct ReferenceCostmap {
  ReferenceCostmap(const Grid& map, const CostmapConfig& config)
      : map(map), cfg(config), layout(map, config), marked(map.cells.size(), 0), point(map.cells.size()) {
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x) static_clearance.push_back(float(layout.clearance({x, y})));
    clearance = static_clearance;
  }
  size_t index(Cell c) const { return size_t(c.y) * size_t(map.width) + size_t(c.x); }

  void update(Vec2 sensor, Vec2 robot, const std::vector<Vec2>& ends, const std::vector<bool>& is_hit) {
    const double res = map.resolution, inf = std::numeric_limits<double>::infinity();
    bool changed = false;
    Cell s;
    if (layout.toCell(sensor, &s)) {
      const double fx = (sensor.x - map.origin.x) / res - s.x, fy = (sensor.y - map.origin.y) / res - s.y;
      for (const Vec2& end : ends) {
        const Vec2 d = end - sensor;
        const double len = norm(d);
        if (!(len > 0.0)) continue;
        const double clear_len = std::min(len, cfg.raytrace_range) - 0.5 * res;
        const Vec2 dir = (1.0 / len) * d;
        int cx = s.x, cy = s.y;
        const int step_x = dir.x > 0 ? 1 : -1, step_y = dir.y > 0 ? 1 : -1;
        const double delta_x = dir.x != 0 ? res / std::abs(dir.x) : inf,
                     delta_y = dir.y != 0 ? res / std::abs(dir.y) : inf;
        double next_x = dir.x != 0 ? (step_x > 0 ? 1.0 - fx : fx) * delta_x : inf;
        double next_y = dir.y != 0 ? (step_y > 0 ? 1.0 - fy : fy) * delta_y : inf;
        for (double t = 0.0; t < clear_len;) {
          const size_t k = index({cx, cy});
          if (marked[k] == 1) {
            const Vec2 q = point[k] - sensor;
            const double along = q.x * dir.x + q.y * dir.y, off = std::abs(q.x * dir.y - q.y * dir.x);
            if (along < clear_len && off <= cfg.clear_tolerance) marked[k] = 0, changed = true, ++cleared;
          }
          if (next_x < next_y)
            t = next_x, next_x += delta_x, cx += step_x;
          else
            t = next_y, next_y += delta_y, cy += step_y;
          if (!layout.contains({cx, cy})) break;
        }
      }
    }
    for (size_t i = 0; i < ends.size(); ++i) {
      Cell c;
      if (!is_hit[i] || norm(ends[i] - sensor) > cfg.obstacle_range ||
          norm(ends[i] - robot) <= cfg.robot_radius + res || !layout.toCell(ends[i], &c))
        continue;
      const size_t k = index(c);
      const bool on_static = static_clearance[k] <= 1.5 * res;
      if (on_static && (!layout.nearSmallObstacle(c) || norm(ends[i] - robot) > cfg.static_refine_range)) continue;
      changed |= marked[k] == 0;
      moved += marked[k] != 0 && (point[k].x != ends[i].x || point[k].y != ends[i].y);
      marked[k] = on_static ? 2 : 1;
      point[k] = ends[i];
    }
    for (size_t k = 0; k < marked.size(); ++k) {
      const Cell c{int(k % size_t(map.width)), int(k / size_t(map.width))};
      if ((marked[k] == 2 && norm(point[k] - robot) > cfg.static_refine_range) ||
          (marked[k] == 1 && norm(layout.toWorld(c) - robot) <= cfg.robot_radius))
        marked[k] = 0, changed = true;
    }
    if (changed) recompute();
  }

  void recompute() {
    clearance = static_clearance;
    const double res = map.resolution;
    const int full_reach = int(std::ceil((cfg.inflation_radius + res) / res));
    const int static_reach = std::min(int(std::ceil(cfg.robot_radius / res)) + 2, full_reach);
    for (size_t i = 0; i < marked.size(); ++i) {
      if (!marked[i]) continue;
      const int reach = marked[i] == 2 ? static_reach : full_reach;
      const int x = int(i % size_t(map.width)), y = int(i / size_t(map.width));
      const double px = (point[i].x - map.origin.x) / res - 0.5, py = (point[i].y - map.origin.y) / res - 0.5;
      for (int ny = std::max(y - reach, 0); ny <= std::min(y + reach, map.height - 1); ++ny)
        for (int nx = std::max(x - reach, 0); nx <= std::min(x + reach, map.width - 1); ++nx) {
          const double ex = (nx - px) * res, ey = (ny - py) * res;
          float& c = clearance[size_t(ny) * size_t(map.width) + size_t(nx)];
          c = std::min(c, float(std::sqrt(ex * ex + ey * ey)));
        }
    }
  }

  Grid map;
  CostmapConfig cfg;
  Costmap layout;  // its geometry and static layer only: it is never updated
  std::vector<uint8_t> marked;
  std::vector<Vec2> point;
  std::vector<float> static_clearance, clearance;
  int cleared = 0, moved = 0;
};
}  // namespace

TEST(Costmap, UpdatesEqualTheFullRecomputeOnRandomScans) {
  // A room with a wall, two small posts (marked where the laser sees them, near the robot) and
  // tables that come and go; the robot wanders and scans with noise, beams in every direction,
  // now and then from a cell's corner; every fourth update sees the marks again a little
  // elsewhere in their cells (often no change at all, the returns moved only). After each
  // update, the marks and every clearance, bit for bit, against the reference.
  Grid m = emptyMap(7, 5);
  block(&m, 0.0, 4.0, 7.0, 4.1);
  block(&m, 2.0, 1.0, 2.05, 1.05);
  block(&m, 5.0, 3.0, 5.1, 3.05);
  CostmapConfig cfg;
  Costmap cm(m, cfg);
  ReferenceCostmap ref(m, cfg);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<Vec2> tables = {{3.0, 2.0}, {4.5, 1.2}, {1.5, 3.0}, {2.02, 1.3}};  // of radius 0.2
  int changes = 0, max_marks = 0, moved_only = 0;
  Vec2 robot{1.0, 1.0}, sensor;
  for (int update = 0; update < 400; ++update) {
    std::vector<Vec2> ends;
    std::vector<bool> hits;
    if (update % 4 == 3) {
      // The nearest mark again, a little elsewhere in its cell: its beam passes no other.
      const std::vector<Costmap::Mark> marks = cm.marks();
      const Costmap::Mark* nearest = nullptr;
      for (const Costmap::Mark& k : marks)
        if (norm(k.point - robot) > cfg.robot_radius + 0.05 && norm(k.point - sensor) < cfg.obstacle_range &&
            (!nearest || norm(k.point - sensor) < norm(nearest->point - sensor)))
          nearest = &k;
      if (nearest) {
        const Vec2 p = nearest->point + Vec2{0.004 * (u01(rng) - 0.5), 0.004 * (u01(rng) - 0.5)};
        Cell c;
        ends.push_back(cm.toCell(p, &c) && c == nearest->cell ? p : nearest->point);
        hits.push_back(true);
      }
    } else {
      if (update % 50 == 49) tables[size_t(update / 50) % tables.size()] = {0.5 + 6.0 * u01(rng), 0.5 + 3.0 * u01(rng)};
      robot = {std::clamp(robot.x + 0.3 * (u01(rng) - 0.5), 0.4, 6.6),
               std::clamp(robot.y + 0.3 * (u01(rng) - 0.5), 0.4, 3.6)};
      sensor = robot + Vec2{0.2 * std::cos(0.1 * update), 0.2 * std::sin(0.1 * update)};
      if (update % 7 == 0) sensor = {std::round(sensor.x / 0.05) * 0.05, std::round(sensor.y / 0.05) * 0.05};
      for (int b = 0; b < 240; ++b) {
        const double a = 2.0 * kPi * b / 240.0 + 0.01 * u01(rng);
        const Vec2 dir{std::cos(a), std::sin(a)};
        double range = 3.5, hit_at = -1.0;
        for (const Vec2& t : tables) {
          const Vec2 q = t - sensor;
          const double along = dot(q, dir), off2 = dot(q, q) - along * along;
          if (along > 0 && off2 < 0.04 && along - std::sqrt(0.04 - off2) < range)
            range = hit_at = along - std::sqrt(0.04 - off2);
        }
        const bool hit = hit_at > 0 || u01(rng) < 0.3;
        if (hit_at < 0 && hit) range = 0.2 + 3.0 * u01(rng);
        ends.push_back(sensor + (range + (hit ? noise(rng) : 0.0)) * dir);
        hits.push_back(hit);
      }
    }
    const int moved = ref.moved;
    const std::vector<float> before = ref.clearance;
    const bool changed = cm.updateFromScan(sensor, robot, ends, hits);
    ref.update(sensor, robot, ends, hits);
    changes += changed;
    moved_only += !changed && ref.moved > moved;
    if (!changed) {
      ASSERT_EQ(ref.clearance, before) << "update " << update << " changed nothing, the reference did";
    }
    std::vector<uint8_t> marked(m.cells.size(), 0);
    for (const Costmap::Mark& k : cm.marks()) {
      ASSERT_EQ(ref.point[ref.index(k.cell)].x, k.point.x);
      ASSERT_EQ(ref.point[ref.index(k.cell)].y, k.point.y);
      marked[ref.index(k.cell)] = k.on_static ? 2 : 1;
    }
    ASSERT_EQ(marked, ref.marked) << "update " << update;
    max_marks = std::max(max_marks, int(cm.marks().size()));
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x)
        ASSERT_EQ(cm.clearance({x, y}), ref.clearance[ref.index({x, y})])
            << "update " << update << ", cell " << x << "," << y;
  }
  // Not vacuous: marks came, moved and went, and returns moved with no change.
  EXPECT_GT(changes, 100);
  EXPECT_GT(ref.cleared, 100);
  EXPECT_GT(ref.moved, 1000);
  EXPECT_GT(max_marks, 40);
  EXPECT_GT(moved_only, 20);
}

TEST(Planner, ShortestPathInTheOpen) {
  const Costmap cm(emptyMap(5, 5), CostmapConfig{});
  const PlanResult r = plan(cm, {0.6, 0.6}, {4.4, 4.4});
  ASSERT_EQ(r.status, PlanResult::Status::kOk) << r.reason;
  EXPECT_NEAR(length(r.path), std::hypot(3.8, 3.8), 0.1);
  EXPECT_NEAR(r.path.front().x, 0.6, 1e-9);
  EXPECT_NEAR(r.path.back().y, 4.4, 1e-9);
}

TEST(Planner, GoesAroundAWallAndThroughTheGap) {
  Grid m = emptyMap(6, 6);
  block(&m, 3.0, 0.0, 3.2, 4.5);  // the gap is y in [4.5, 6)
  const Costmap cm(m, CostmapConfig{});
  const PlanResult r = plan(cm, {1.0, 1.0}, {5.0, 1.0});
  ASSERT_EQ(r.status, PlanResult::Status::kOk) << r.reason;
  double max_y = 0;
  for (const Vec2& p : r.path) {
    max_y = std::max(max_y, p.y);
    EXPECT_TRUE(cm.freeAt(p)) << p.x << "," << p.y;
  }
  EXPECT_GT(max_y, 4.5 + 0.27);
}

TEST(Planner, NoDiagonalStepPastALethalCorner) {
  // A channel along the diagonal, solid around it: the robot's centre may go where the
  // channel's faces are more than its radius away, and a diagonal step between two cells
  // whose other neighbours are lethal would graze both.
  auto channel = [](double half_width) {
    Grid m = emptyMap(6, 6);
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        const double cx = (x + 0.5) * m.resolution, cy = (y + 0.5) * m.resolution;
        const bool room = (cx < 1.5 && cy < 1.5) || (cx > 4.5 && cy > 4.5);
        if (!room && std::abs(cx - cy) / std::sqrt(2.0) > half_width)
          m.cells[size_t(y) * size_t(m.width) + size_t(x)] = 100;
      }
    return Costmap(m, CostmapConfig{});
  };
  // Only the cells on the diagonal itself are clear: no path without cutting corners.
  const Costmap narrow = channel(0.31);
  EXPECT_EQ(plan(narrow, {0.7, 0.7}, {5.3, 5.3}).status, PlanResult::Status::kNoPath);
  const Costmap wide = channel(0.40);
  const PlanResult r = plan(wide, {0.7, 0.7}, {5.3, 5.3});
  ASSERT_EQ(r.status, PlanResult::Status::kOk) << r.reason;
  for (size_t i = 1; i + 1 < r.path.size(); ++i) {
    Cell a, b;
    ASSERT_TRUE(wide.toCell(r.path[i - 1], &a) && wide.toCell(r.path[i], &b));
    if (a.x != b.x && a.y != b.y) {
      EXPECT_FALSE(wide.lethal({b.x, a.y})) << "step " << i;
      EXPECT_FALSE(wide.lethal({a.x, b.y})) << "step " << i;
    }
  }
}

TEST(Planner, NoPathWhenSplit) {
  Grid m = emptyMap(6, 4);
  block(&m, 3.0, 0.0, 3.2, 4.0);
  const Costmap cm(m, CostmapConfig{});
  const PlanResult r = plan(cm, {1.0, 2.0}, {5.0, 2.0});
  EXPECT_EQ(r.status, PlanResult::Status::kNoPath);
  EXPECT_NE(r.reason.find("no path"), std::string::npos);
}

TEST(Planner, GoalInAnInflatedOrOccupiedCellOrOutside) {
  Grid m = emptyMap(6, 4);
  block(&m, 3.0, 0.0, 3.2, 2.0);
  const Costmap cm(m, CostmapConfig{});
  const PlanResult inflated = plan(cm, {1.0, 3.0}, {2.85, 1.0});
  EXPECT_EQ(inflated.status, PlanResult::Status::kGoalBlocked);
  EXPECT_NE(inflated.reason.find("too close to an obstacle"), std::string::npos) << inflated.reason;
  const PlanResult occupied = plan(cm, {1.0, 3.0}, {3.1, 1.0});
  EXPECT_NE(occupied.reason.find("occupied cell"), std::string::npos) << occupied.reason;
  const PlanResult outside = plan(cm, {1.0, 3.0}, {7.0, 1.0});
  EXPECT_EQ(outside.status, PlanResult::Status::kGoalOutsideMap);
  EXPECT_NE(outside.reason.find("outside the map"), std::string::npos);
}

TEST(Planner, StartTooCloseToAWallStepsOut) {
  Grid m = emptyMap(6, 4);
  block(&m, 3.0, 0.0, 3.2, 4.0);
  const Costmap cm(m, CostmapConfig{});
  const PlanResult r = plan(cm, {2.8, 2.0}, {1.0, 2.0});  // 0.2 m from the wall
  ASSERT_EQ(r.status, PlanResult::Status::kOk) << r.reason;
  EXPECT_NEAR(r.path.front().x, 2.8, 1e-9);
}

TEST(Planner, DefaultWorldThroughTheCorridor) {
  const sim::World w = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  const Costmap cm(closed_loop::staticMapOf(w), CostmapConfig{});
  const PlanResult r = plan(cm, {0, 0}, {11, 0});
  ASSERT_EQ(r.status, PlanResult::Status::kOk) << r.reason;
  double min_y = 0;
  for (const Vec2& p : r.path) {
    if (p.x > 1.5 && p.x < 5.0) {
      EXPECT_LT(std::abs(p.y), 0.2) << "keeps to the corridor's middle at x=" << p.x;
    }
    min_y = std::min(min_y, p.y);
  }
  // On the walls-only map (the course's) the way into the east half is the gap north of the
  // partition (y 0 to 1.38), which the low bookshelf blocks: only the laser shows it, and
  // move_base then goes round the partition's south end (y = -3.5).
  EXPECT_GT(min_y, -0.7);
  EXPECT_LT(length(r.path), 14.0);
}

namespace {
// Follows a path on plain unicycle kinematics at 20 Hz; returns the sim seconds it took.
double follow(const std::vector<Vec2>& path, double goal_yaw, Pose2D* pose) {
  PathTracker tracker{TrackerConfig{}};
  tracker.setPath(path, goal_yaw);
  Twist cmd;
  double t = 0;
  for (; t < 60.0 && tracker.phase() != PathTracker::Phase::kReached; t += 0.05) {
    cmd = tracker.update(*pose, cmd, 0.05);
    *pose = sim::integrate(*pose, cmd, 0.05);
  }
  return t;
}
}  // namespace

TEST(PathTracker, StraightPathReachesTheTolerances) {
  std::vector<Vec2> path;
  for (double x = 0; x <= 3.0 + 1e-9; x += 0.05) path.push_back({x, 0.0});
  Pose2D pose{0, 0.05, 0.2};
  const double t = follow(path, 1.0, &pose);
  EXPECT_LT(t, 20.0);
  EXPECT_LE(std::hypot(pose.x - 3.0, pose.y), TrackerConfig{}.xy_goal_tolerance);
  EXPECT_LE(std::abs(normalizeAngle(pose.yaw - 1.0)), TrackerConfig{}.yaw_goal_tolerance);
}

TEST(PathTracker, LShapedPathReachesTheTolerances) {
  std::vector<Vec2> path;
  for (double x = 0; x <= 2.0 + 1e-9; x += 0.05) path.push_back({x, 0.0});
  for (double y = 0.05; y <= 2.0 + 1e-9; y += 0.05) path.push_back({2.0, y});
  Pose2D pose{0, 0, 0};
  const double t = follow(path, -kPi / 2, &pose);
  EXPECT_LT(t, 25.0);
  EXPECT_LE(std::hypot(pose.x - 2.0, pose.y - 2.0), TrackerConfig{}.xy_goal_tolerance);
  EXPECT_LE(std::abs(normalizeAngle(pose.yaw + kPi / 2)), TrackerConfig{}.yaw_goal_tolerance);
}

TEST(PathTracker, ArcCheckSeesObstaclesAhead) {
  Grid m = emptyMap(6, 4);
  block(&m, 3.0, 0.0, 3.2, 4.0);
  const Costmap cm(m, CostmapConfig{});
  EXPECT_TRUE(trajectoryIsFree(cm, {1.0, 2.0, 0.0}, {0.5, 0.0}, 1.0, 0.05));
  EXPECT_FALSE(trajectoryIsFree(cm, {2.0, 2.0, 0.0}, {0.5, 0.0}, 1.6, 0.05));
  EXPECT_TRUE(trajectoryIsFree(cm, {2.8, 2.0, kPi}, {0.3, 0.0}, 1.0, 0.05)) << "backing off a wall is allowed";
}

// The navigator closing the loop on the simulator core, as move_base_lite does on ROS.
TEST(Navigator, DrivesThroughTheCorridorToPoseBWithoutCollisions) {
  sim::Simulation s(sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml"), sim::SimulationConfig{});
  const Pose2D goal{11.0, 0.0, -kPi / 4};
  const closed_loop::DriveResult r = closed_loop::driveTo(s, goal);
  ASSERT_EQ(r.outcome, Navigator::Outcome::kSucceeded) << r.text;
  EXPECT_EQ(r.text, "Goal reached.");
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_LE(std::hypot(s.pose().x - goal.x, s.pose().y - goal.y), TrackerConfig{}.xy_goal_tolerance);
  EXPECT_LE(std::abs(normalizeAngle(s.pose().yaw - goal.yaw)), TrackerConfig{}.yaw_goal_tolerance);
}

// A bent passage 0.7 m wide (0.16 m more than the robot) between two rooms: the arc to the
// usual carrot cuts its corners, the path itself is clear, and the robot gets through.
TEST(Navigator, GetsThroughABentPassageBarelyWiderThanTheRobot) {
  sim::World w;
  auto wall = [&](Vec2 a, Vec2 b) {  // 0.1 m thick, from a to b
    const Vec2 d = b - a;
    w.obstacles.push_back({"walls[" + std::to_string(w.obstacles.size()) + "]",
                           sim::Footprint::rectangle(0.5 * (a + b), 0.5 * norm(d) + 0.05, 0.05, std::atan2(d.y, d.x)),
                           2.5, true});
  };
  wall({0, 0}, {6.4, 0});  // the rooms, 6.4 x 4 m
  wall({0, 4}, {6.4, 4});
  wall({0, 0}, {0, 4});
  wall({6.4, 0}, {6.4, 4});
  // The passage's centre line, and a wall 0.4 m to either side (0.35 m to its face).
  const std::vector<Vec2> axis{{2.0, 1.0}, {3.0, 1.0}, {3.6, 2.2}, {4.4, 2.2}};
  auto normal = [&](size_t i) {  // of the piece from axis[i] to axis[i + 1]
    const Vec2 d = (1.0 / norm(axis[i + 1] - axis[i])) * (axis[i + 1] - axis[i]);
    return Vec2{-d.y, d.x};
  };
  for (const double side : {-0.4, 0.4}) {
    std::vector<Vec2> line;  // offset with mitred corners, so no wall juts into the next piece
    for (size_t i = 0; i < axis.size(); ++i) {
      const Vec2 a = normal(std::min(i, axis.size() - 2)), b = normal(i == 0 ? 0 : i - 1), m = 0.5 * (a + b);
      line.push_back(axis[i] + (side / (m.x * a.x + m.y * a.y)) * m);
    }
    for (size_t i = 1; i < line.size(); ++i) wall(line[i - 1], line[i]);
  }
  wall({2.0, 0}, {2.0, 0.6});  // the rooms' walls, open only into the passage
  wall({2.0, 1.4}, {2.0, 4});
  wall({4.4, 0}, {4.4, 1.8});
  wall({4.4, 2.6}, {4.4, 4});
  w.start = {1.0, 2.5, -0.5};
  sim::Simulation s(w, sim::SimulationConfig{});
  const Pose2D goal{5.5, 1.0, 0.0};
  const closed_loop::DriveResult r = closed_loop::driveTo(s, goal, {}, {}, 120.0);
  ASSERT_EQ(r.outcome, Navigator::Outcome::kSucceeded) << r.text;
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_LE(std::hypot(s.pose().x - goal.x, s.pose().y - goal.y), TrackerConfig{}.xy_goal_tolerance);
}

TEST(Navigator, AbortsWithTheReason) {
  sim::Simulation s(sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml"), sim::SimulationConfig{});
  const closed_loop::DriveResult wall = closed_loop::driveTo(s, {9.69, -1.5, 0.0});
  EXPECT_EQ(wall.outcome, Navigator::Outcome::kAborted);
  EXPECT_NE(wall.text.find("occupied cell"), std::string::npos) << wall.text;
  const closed_loop::DriveResult outside = closed_loop::driveTo(s, {40.0, 0.0, 0.0});
  EXPECT_NE(outside.text.find("outside the map"), std::string::npos) << outside.text;
  // A goal enclosed by the start room's walls and a closed door is unreachable: no plan
  // within planner_patience.
  sim::World closed = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  closed.obstacles.push_back({"door", sim::Footprint::rectangle({0.8, 0.0}, 0.075, 0.6, 0.0), 2.5, true});
  sim::Simulation boxed(closed, sim::SimulationConfig{});
  const closed_loop::DriveResult none = closed_loop::driveTo(boxed, {3.0, 0.0, 0.0});
  EXPECT_EQ(none.outcome, Navigator::Outcome::kAborted);
  EXPECT_NE(none.text.find("no path"), std::string::npos) << none.text;
}
