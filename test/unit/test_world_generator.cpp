// The world generator: over 200 seeds every world parses, keeps the family's ranges, has a
// collision-free start box, a reachable Pose_B with three tables in clear view (re-checked here
// with exact geometry and a ray caster of the test's own, not the generator's costmap and
// laser), and the same seed gives the same file. Also the world file's `mission.pose_b` entry.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "assignment1/sim/world.h"
#include "assignment1/worldgen/world_generator.h"
#include "support/parse_error.h"

using namespace assignment1;
using namespace assignment1::sim;
using namespace assignment1::worldgen;

namespace {

constexpr int kSeeds = 200;
constexpr double kDeg = kPi / 180.0;
constexpr double kRounding = 0.003;  // the file writes millimetres: a few of them off a nominal value

const std::vector<GeneratedWorld>& worlds() {
  static const std::vector<GeneratedWorld> all = [] {
    std::vector<GeneratedWorld> out;
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < kSeeds; ++s) out.push_back(generateWorld(std::uint64_t(s)));
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[          ] %d worlds generated in %.2f s\n", kSeeds, secs);
    return out;
  }();
  return all;
}

const Obstacle& byLabel(const World& w, const std::string& label) {
  for (const Obstacle& o : w.obstacles)
    if (o.label == label) return o;
  throw std::runtime_error("no obstacle " + label);
}

bool isTable(const Obstacle& o) { return o.footprint.kind == Footprint::Kind::kCircle; }

// Exact clearance of a point from every obstacle, the tables included.
double clearance(const World& w, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : w.obstacles) d = std::min(d, o.footprint.signedDistance(p));
  return d;
}

// The test's own ray caster: closed-form ray against circle and rectangle footprints.
double rayHit(const Footprint& f, Vec2 o, Vec2 d) {
  const double inf = std::numeric_limits<double>::infinity();
  if (f.kind == Footprint::Kind::kCircle) {
    const Vec2 m = o - f.center;
    const double b = dot(m, d), c = dot(m, m) - f.radius * f.radius, disc = b * b - c;
    if (disc < 0) return inf;
    const double t = -b - std::sqrt(disc);
    return t > 0 ? t : inf;
  }
  const double cs = std::cos(f.yaw), sn = std::sin(f.yaw);
  const Vec2 lo{cs * (o.x - f.center.x) + sn * (o.y - f.center.y), -sn * (o.x - f.center.x) + cs * (o.y - f.center.y)};
  const Vec2 ld{cs * d.x + sn * d.y, -sn * d.x + cs * d.y};
  double t0 = -inf, t1 = inf;
  const double pos[2] = {lo.x, lo.y}, dir[2] = {ld.x, ld.y}, half[2] = {f.half_x, f.half_y};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dir[k]) < 1e-12) {
      if (std::abs(pos[k]) > half[k]) return inf;
      continue;
    }
    double a = (-half[k] - pos[k]) / dir[k], b = (half[k] - pos[k]) / dir[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  }
  return (t0 <= t1 && t0 > 0) ? t0 : inf;
}

// Beams per cylinder (index into the world's cylinders) and the farthest of them, from a
// noise-free laser at `base` with the simulator's geometry; the chassis beams see the robot.
struct Seen {
  int beams = 0;
  int alone = 0;  // beams that would end on it with nothing else in the way
  double farthest = 0;
};
std::vector<Seen> castScan(const World& w, const Pose2D& base, double* nearest_lateral = nullptr) {
  const LaserConfig c;
  const Pose2D laser = base.compose({c.mount_x, c.mount_y, 0.0});
  std::vector<const Obstacle*> tables;
  for (const Obstacle& o : w.obstacles)
    if (isTable(o)) tables.push_back(&o);
  std::vector<Seen> seen(tables.size());
  for (int i = 0; i < c.beams; ++i) {
    const double bearing = c.angle_min + i * c.angleIncrement();
    const Vec2 d{std::cos(laser.yaw + bearing), std::sin(laser.yaw + bearing)};
    for (size_t k = 0; k < tables.size(); ++k)
      if (rayHit(tables[k]->footprint, laser.position(), d) < c.range_max) ++seen[k].alone;
    if (i < c.chassis_beams || i >= c.beams - c.chassis_beams) continue;  // these see the robot
    double best = c.range_max;
    const Obstacle* hit = nullptr;
    for (const Obstacle& o : w.obstacles) {
      const double t = rayHit(o.footprint, laser.position(), d);
      if (t < best) best = t, hit = &o;
    }
    for (size_t k = 0; k < tables.size(); ++k)
      if (hit == tables[k]) ++seen[k].beams, seen[k].farthest = std::max(seen[k].farthest, best);
    const double b = std::abs(bearing);
    if (nearest_lateral && hit && b >= 1.0 && b <= 1.8)
      *nearest_lateral = std::min(*nearest_lateral, best * std::sin(b));
  }
  return seen;
}

using test_support::parseError;

}  // namespace

TEST(WorldGenerator, EveryWorldParsesAndCarriesItsPoseB) {
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    const World w = parseWorld(g.yaml, "generated");
    ASSERT_TRUE(w.pose_b.has_value());
    EXPECT_DOUBLE_EQ(w.pose_b->x, g.pose_b.x);
    EXPECT_DOUBLE_EQ(w.pose_b->y, g.pose_b.y);
    EXPECT_DOUBLE_EQ(w.pose_b->yaw, g.pose_b.yaw);
    EXPECT_EQ(w.obstacles.size(), g.world.obstacles.size());
    EXPECT_DOUBLE_EQ(w.start.x, 0.0);
    EXPECT_DOUBLE_EQ(w.start.y, 0.0);
    EXPECT_DOUBLE_EQ(w.start.yaw, 0.0);
    EXPECT_NE(g.yaml.find("# table 1, r="), std::string::npos) << "entries say what they are";
  }
}

TEST(WorldGenerator, CorridorWithinTheFamilysRanges) {
  const GeneratorParams p;
  std::map<size_t, int> by_bends;
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    EXPECT_GE(g.corridor_width, 0.9);
    EXPECT_LE(g.corridor_width, 1.6);
    ASSERT_EQ(g.corridor_axis.size(), g.bends.size() + 2);
    ASSERT_LE(g.bends.size(), 2u);
    ++by_bends[g.bends.size()];
    // Out of the start room along +x; the length and the bends, from the axis itself.
    EXPECT_NEAR(g.corridor_axis[1].y, 0.0, 1e-9);
    EXPECT_GT(g.corridor_axis[1].x, g.corridor_axis[0].x);
    double length = 0, heading = 0;
    for (size_t i = 1; i < g.corridor_axis.size(); ++i) {
      const Vec2 d = g.corridor_axis[i] - g.corridor_axis[i - 1];
      length += norm(d);
      EXPECT_GE(norm(d), p.min_segment_length - kRounding);
      const double h = std::atan2(d.y, d.x);
      if (i > 1) {
        const double bend = normalizeAngle(h - heading);
        EXPECT_LE(std::abs(bend), 15.0 * kDeg + 1e-9);
        EXPECT_NEAR(bend, g.bends[i - 2], 1e-9);
      }
      heading = h;
    }
    EXPECT_NEAR(length, g.corridor_length, 1e-6);
    EXPECT_GE(length, 3.0 - kRounding);
    EXPECT_LE(length, 12.0 + kRounding);
    EXPECT_NEAR(g.main_room.yaw, heading, 1e-9);

    // Clear width between the faces, measured on the parsed walls: from the middle of each
    // wall piece's centre line to the nearest face on the other side, less half a thickness.
    for (const auto& [mine, other] :
         {std::pair{g.corridor_left, g.corridor_right}, std::pair{g.corridor_right, g.corridor_left}})
      for (const std::string& label : mine) {
        const Footprint& f = byLabel(g.world, label).footprint;
        double d = std::numeric_limits<double>::infinity();
        for (const std::string& o : other) d = std::min(d, byLabel(g.world, o).footprint.signedDistance(f.center));
        EXPECT_NEAR(d - 0.5 * kDefaultWallThickness, g.corridor_width, kRounding) << label;
        EXPECT_NEAR(2 * f.half_y, kDefaultWallThickness, 1e-12);
      }
  }
  // The family has straight and bent corridors.
  EXPECT_GT(by_bends[0], kSeeds / 10);
  EXPECT_GT(by_bends[1], kSeeds / 10);
  EXPECT_GT(by_bends[2], kSeeds / 10);
}

TEST(WorldGenerator, CorridorEndsInAnOpeningTheLaserSees) {
  // The corridor's end detector fires when both lateral distances (bearings 1.0-1.8 rad either
  // way) exceed 1.0 m: half a metre past the mouth, every such return is beyond 1.0 m.
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    const Pose2D past = g.main_room.compose({0.5, 0.0, 0.0});
    double lateral = std::numeric_limits<double>::infinity();
    castScan(g.world, past, &lateral);
    EXPECT_GT(lateral, 1.1);
  }
}

TEST(WorldGenerator, TablesKeepTheirDistancesSomeCloseToTheLimits) {
  int near_wall = 0, near_table = 0, tables = 0;
  double rmin = 1, rmax = 0;
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    double world_wall = 1e9, world_table = 1e9;
    int count = 0;
    for (const Obstacle& t : g.world.obstacles) {
      if (!isTable(t)) continue;
      ++count;
      const double r = t.footprint.radius;
      EXPECT_FALSE(t.in_map) << t.label;
      EXPECT_GE(r, 0.10);
      EXPECT_LE(r, 0.40);
      rmin = std::min(rmin, r), rmax = std::max(rmax, r);
      // In the main room, in its frame.
      const Vec2 q = g.main_room.inverse().transform(t.footprint.center);
      EXPECT_GT(q.x, 0.0);
      EXPECT_LT(q.x, g.room_depth);
      EXPECT_LT(q.y, g.room_left);
      EXPECT_GT(q.y, -g.room_right);
      for (const Obstacle& o : g.world.obstacles) {
        if (&o == &t) continue;
        const double d = isTable(o) ? norm(o.footprint.center - t.footprint.center) - r - o.footprint.radius
                                    : o.footprint.signedDistance(t.footprint.center) - r;
        if (isTable(o)) {
          EXPECT_GE(d, 0.30 - 1e-9) << t.label << " to " << o.label;
          world_table = std::min(world_table, d);
        } else {
          EXPECT_GE(d, 0.15 - 1e-9) << t.label << " to " << o.label;
          world_wall = std::min(world_wall, d);
        }
      }
    }
    EXPECT_GE(count, 4);
    EXPECT_LE(count, 7);
    EXPECT_EQ(size_t(count), g.tables.size());
    tables += count;
    near_wall += world_wall < 0.20;
    near_table += world_table < 0.35;
  }
  // "Some close to the limit": in most worlds a table stands within 5 cm of each limit.
  EXPECT_GT(near_wall, kSeeds / 2) << "worlds with a table within 0.20 m of a face";
  EXPECT_GT(near_table, kSeeds / 2) << "worlds with two tables within 0.35 m";
  EXPECT_LT(rmin, 0.12);
  EXPECT_GT(rmax, 0.38);
  std::printf("[          ] %d tables; a table within 0.20 m of a face in %d worlds, two within 0.35 m in %d\n", tables,
              near_wall, near_table);
}

TEST(WorldGenerator, FurnitureOfEveryKindAndPartitionsWithFreeEnds) {
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    EXPECT_GE(g.shelves, 1);
    EXPECT_GE(g.boxes, 1);
    EXPECT_GE(g.desks, 1);
    ASSERT_GE(g.partitions, 1);
    EXPECT_EQ(size_t(g.partitions), g.partition_labels.size());
    int legs = 0;
    for (const Obstacle& o : g.world.obstacles)
      legs += o.footprint.kind == Footprint::Kind::kRectangle && std::abs(o.footprint.half_x - 0.025) < 1e-9 &&
              std::abs(o.footprint.half_y - 0.025) < 1e-9;
    EXPECT_EQ(legs, 4 * g.desks);
    for (const std::string& label : g.partition_labels) {
      const Footprint& f = byLabel(g.world, label).footprint;
      const Vec2 axis{std::cos(f.yaw), std::sin(f.yaw)};
      int free_ends = 0;
      for (const double side : {-1.0, 1.0}) {
        // Just past the end, on the centre line: no wall or box within half a metre (a table
        // may stand there: tables keep only 0.15 m from faces).
        const Vec2 beyond = f.center + (side * (f.half_x + 0.05)) * axis;
        double d = std::numeric_limits<double>::infinity();
        for (const Obstacle& o : g.world.obstacles)
          if (o.label != label && !isTable(o)) d = std::min(d, o.footprint.signedDistance(beyond));
        free_ends += d > 0.5;
      }
      EXPECT_GE(free_ends, 1) << label;
    }
  }
}

TEST(WorldGenerator, EveryStartInTheStartBoxIsFree) {
  // The robot is a disc: its yaw (within 20 deg) cannot matter. Centres on a 2 cm grid.
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    double worst = 1e9;
    for (int i = 0; i <= 30; ++i)
      for (int j = 0; j <= 30; ++j) worst = std::min(worst, clearance(g.world, {-0.3 + 0.02 * i, -0.3 + 0.02 * j}));
    EXPECT_GE(worst, 0.27);
    EXPECT_EQ(checkStartBox(g.world), "");
  }
}

TEST(WorldGenerator, PoseBIsReachableAlongAPathClearOfEverything) {
  // The generator planned on the rasterised map (tables drawn in) inflated for a robot
  // route_margin (5 cm) wider than the 0.27 m one; here the path is checked against the exact
  // geometry: the map is exact to about a cell, so the robot itself fits along all of it.
  double worst = 1e9;
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    const Vec2 b = g.pose_b.position();
    const Vec2 q = g.main_room.inverse().transform(b);
    EXPECT_GT(q.x, 0.0) << "Pose_B in the main room";
    EXPECT_LT(q.x, g.room_depth);
    EXPECT_GE(clearance(g.world, b), 0.27 + 0.15 - 1e-9);
    ASSERT_GE(g.path.size(), 2u);
    EXPECT_NEAR(norm(g.path.front() - g.world.start.position()), 0.0, 1e-9);
    EXPECT_NEAR(norm(g.path.back() - b), 0.0, 1e-9);
    // Along every segment of the path, every 2 cm.
    worst = std::min(worst, clearance(g.world, g.path.front()));
    for (size_t i = 1; i < g.path.size(); ++i) {
      const Vec2 a = g.path[i - 1], d = g.path[i] - a;
      const int steps = std::max(1, int(std::ceil(norm(d) / 0.02)));
      for (int k = 1; k <= steps; ++k) worst = std::min(worst, clearance(g.world, a + (double(k) / steps) * d));
    }
  }
  EXPECT_GE(worst, 0.27 + GeneratorParams{}.route_margin - 0.05);
  std::printf("[          ] the paths' smallest exact clearance: %.3f m\n", worst);
}

TEST(WorldGenerator, AtLeastThreeTablesInClearViewFromPoseB) {
  // The rule: a table is in clear view when at least 8 beams of the noise-free laser at Pose_B
  // end on it, the farthest of them within 4 m, and nothing hides it, the robot's body included
  // (at least 90 % of the beams that would end on it alone do). Re-cast with the test's own ray caster.
  int total = 0;
  for (const GeneratedWorld& g : worlds()) {
    SCOPED_TRACE("seed " + std::to_string(g.seed));
    const std::vector<Seen> seen = castScan(g.world, g.pose_b);
    ASSERT_EQ(seen.size(), g.tables.size());
    int in_view = 0;
    for (size_t k = 0; k < seen.size(); ++k) {
      EXPECT_NEAR(seen[k].beams, g.tables[k].beams, 1) << "table " << k + 1;
      EXPECT_NEAR(seen[k].alone, g.tables[k].beams_alone, 1) << "table " << k + 1;
      in_view += seen[k].beams >= 8 && seen[k].farthest <= 4.0 && seen[k].beams >= 0.9 * seen[k].alone;
    }
    EXPECT_GE(in_view, 3);
    EXPECT_EQ(g.tables_in_view,
              int(std::count_if(g.tables.begin(), g.tables.end(), [](const Table& t) { return t.in_view; })));
    total += in_view;
  }
  std::printf("[          ] tables in clear view from Pose_B: %.2f per world\n", double(total) / kSeeds);
}

TEST(WorldGenerator, SameSeedSameFileOtherSeedsOtherWorlds) {
  const GeneratedWorld again = generateWorld(17);
  EXPECT_EQ(again.yaml, worlds()[17].yaml);
  std::set<std::string> files;
  for (const GeneratedWorld& g : worlds()) files.insert(g.yaml.substr(g.yaml.find("\nwalls:")));
  EXPECT_EQ(files.size(), size_t(kSeeds)) << "the geometry differs between seeds, not only the name";
  // Pinned: the same bytes on every platform and compiler (the numbers come from mt19937_64's
  // raw outputs, which the standard fixes). A deliberate change to the generator changes it.
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (const unsigned char ch : worlds()[1].yaml) h = (h ^ ch) * 1099511628211ULL;
  EXPECT_EQ(h, 5047910508392516724ULL) << "FNV-1a of seed 1's file";
}

TEST(WorldGenerator, ExhaustedAttemptsAndBadParamsSayWhy) {
  GeneratorParams impossible;
  impossible.view_range = 0.3;  // no table can be seen whole from that close
  impossible.max_attempts = 3;
  impossible.pose_b_tries = 5;
  try {
    generateWorld(1, impossible);
    ADD_FAILURE() << "expected a runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("generateWorld(seed 1): no valid world in 3 layouts (the last failed: "),
              std::string::npos)
        << e.what();
  }
  GeneratorParams bad;
  bad.route_margin = -0.01;
  EXPECT_THROW(generateWorld(1, bad), std::invalid_argument);
  bad = {};
  bad.min_tables = 2;  // fewer than the 3 that must be in view
  EXPECT_THROW(generateWorld(1, bad), std::invalid_argument);
  bad = {};
  bad.corridor_width = {1.6, 0.9};
  EXPECT_THROW(generateWorld(1, bad), std::invalid_argument);
}

TEST(WorldGenerator, NumbersAreWrittenWithoutLocaleOrNegativeZero) {
  EXPECT_EQ(formatFixed(0.0, 3), "0.000");
  EXPECT_EQ(formatFixed(-0.0004, 3), "0.000");
  EXPECT_EQ(formatFixed(-1.25, 3), "-1.250");
  EXPECT_EQ(formatFixed(12.0, 3), "12.000");
  EXPECT_EQ(formatFixed(0.0071, 4), "0.0071");
  EXPECT_EQ(formatFixed(-3.14159, 1), "-3.1");
}

TEST(WorldFile, MissionPoseB) {
  const std::string robot = "robot: {start: [0, 0, 0]}\n";
  const World w = parseWorld(robot + "mission: {pose_b: [11, 0, -0.7854]}\n", "test.yaml");
  ASSERT_TRUE(w.pose_b.has_value());
  EXPECT_DOUBLE_EQ(w.pose_b->x, 11.0);
  EXPECT_DOUBLE_EQ(w.pose_b->y, 0.0);
  EXPECT_DOUBLE_EQ(w.pose_b->yaw, -0.7854);
  EXPECT_NEAR(parseWorld(robot + "mission:\n  pose_b: [1, 2, 7]\n", "t").pose_b->yaw, normalizeAngle(7.0), 1e-12);
  EXPECT_FALSE(parseWorld(robot, "t").pose_b.has_value());
  // The shipped worlds name none and load as before.
  EXPECT_FALSE(loadWorldFile(WORLDS_DIR "/robotics_library.yaml").pose_b.has_value());
  EXPECT_FALSE(loadWorldFile(WORLDS_DIR "/straight_corridor.yaml").pose_b.has_value());
}

TEST(WorldFile, BadMissionEntriesAreNamed) {
  const std::string robot = "robot: {start: [0, 0, 0]}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"mission: {pose_b: [1, 2]}", "test.yaml: mission: pose_b: expected a list of 3 numbers"},
      {"mission: {pose_b: 3}", "test.yaml: mission: pose_b: expected a list of 3 numbers"},
      {"mission: {pose_b: [1, x, 0]}", "test.yaml: mission: pose_b: expected a finite number, got 'x'"},
      {"mission: {pose_b: [.nan, 0, 0]}", "test.yaml: mission: pose_b: expected a finite number"},
      {"mission: {pose_b: [2000, 0, 0]}", "test.yaml: mission: pose_b: (2000, 0) is more than 1000 m from the origin"},
      {"mission: {goal: [1, 2, 3]}", "test.yaml: mission: unknown key 'goal' (allowed: pose_b)"},
      {"mission: {}", "test.yaml: mission: missing key 'pose_b'"},
      {"mission: [1, 2, 3]", "test.yaml: mission: expected a mapping of keys to values"},
      {"mission:", "test.yaml: mission: expected a mapping of keys to values"},
      {"missions: {pose_b: [1, 2, 3]}",
       "test.yaml: top level: unknown key 'missions' (allowed: name, walls, boxes, cylinders, robot, mission)"},
  };
  for (const auto& [yaml, message] : cases) {
    const std::string e = parseError(robot + yaml + "\n");
    EXPECT_EQ(e.rfind(message, 0), 0u) << yaml << "\n  -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  }
}
