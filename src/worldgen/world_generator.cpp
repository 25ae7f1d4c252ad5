// generateWorld: layouts drawn from the seed's stream until one passes every check, written as
// a world file, with a Pose_B from which enough tables are in clear view and that the robot can
// reach; and the world file's text.
#include "assignment1/worldgen/world_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "assignment1/nav/costmap.h"
#include "assignment1/nav/planner.h"
#include "assignment1/sim/occupancy_grid.h"
#include "layout.h"

namespace assignment1::worldgen {

std::string formatFixed(double value, int decimals) {
  // Integer arithmetic after one rounding: no locale, no "-0.000", the same text everywhere.
  long long scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const long long n = std::llround(value * double(scale));
  const unsigned long long a = n < 0 ? 0ULL - static_cast<unsigned long long>(n) : static_cast<unsigned long long>(n);
  std::string text = std::to_string(a / static_cast<unsigned long long>(scale));
  if (decimals > 0) {
    std::string frac = std::to_string(a % static_cast<unsigned long long>(scale));
    text += "." + std::string(size_t(decimals) - frac.size(), '0') + frac;
  }
  return n < 0 ? "-" + text : text;
}

using namespace detail;

namespace {

std::string point(Vec2 v) { return "[" + num(v.x) + ", " + num(v.y) + "]"; }

std::string header(std::uint64_t seed, const Layout& l) {
  std::ostringstream o;
  o << "# Generated from seed " << seed << " by assignment1's world generator (with the default parameters:\n"
    << "# rosrun assignment1 generate_world --seed " << seed << "). Map frame: the robot starts at the\n"
    << "# origin facing +x in a start room; a corridor " << num(l.width) << " m wide (clear, face to face) and "
    << num(l.length) << " m\n# long";
  if (l.bends.empty())
    o << ", straight,";
  else {
    o << " with " << l.bends.size() << (l.bends.size() == 1 ? " bend" : " bends") << " (";
    for (size_t i = 0; i < l.bends.size(); ++i)
      o << (i ? ", " : "") << (l.bends[i] > 0 ? "+" : "") << deg(l.bends[i]) << " deg";
    o << "),";
  }
  o << " leads to a main room " << num(l.depth) << " x " << num(l.side_left + l.side_right)
    << " m (centre lines).\n# Metres, radians.\n";
  o << "name: generated_" << seed << "\n";
  return o.str();
}

std::string body(const Layout& l) {
  std::ostringstream o;
  auto line = [&](const std::string& entry, const std::string& comment) {
    o << "  - " << entry << std::string(entry.size() < 52 ? 52 - entry.size() : 1, ' ') << "# " << comment << "\n";
  };
  o << "\nwalls:  # centre lines of 0.15 m thick, 2.5 m high boxes\n";
  for (const WallEntry& w : l.walls) line("{from: " + point(w.from) + ", to: " + point(w.to) + "}", w.comment);
  o << "\nboxes:\n";
  for (const BoxEntry& b : l.boxes)
    line("{center: " + point(b.center) + ", size: [" + num(b.size_x) + ", " + num(b.size_y) +
             "], yaw: " + formatFixed(b.yaw, 4) + ", height: " + num(b.height) + "}",
         b.comment);
  o << "\ncylinders:  # the tables to detect; not on /map, as in the reference world\n";
  for (size_t i = 0; i < l.table_centers.size(); ++i)
    line("{center: " + point(l.table_centers[i]) + ", radius: " + num(l.table_radii[i]) + "}",
         "table " + std::to_string(i + 1) + ", r=" + num(l.table_radii[i]));
  o << "\nrobot:\n  start: [0.0, 0.0, 0.0]\n";
  return o.str();
}

std::string mission(const Pose2D& b, const std::vector<Table>& tables) {
  std::string seen;
  for (size_t i = 0; i < tables.size(); ++i)
    if (tables[i].in_view) seen += (seen.empty() ? "" : ", ") + std::to_string(i + 1);
  return "\nmission:\n  pose_b: [" + num(b.x) + ", " + num(b.y) + ", " + formatFixed(b.yaw, 4) +
         "]   # x, y, yaw: reachable from the start; tables " + seen + " in clear view\n";
}

}  // namespace

std::string GeneratedWorld::summary() const {
  std::ostringstream o;
  o << "seed " << seed << ": corridor " << num(corridor_width) << " m wide, " << num(corridor_length) << " m long, ";
  if (bends.empty())
    o << "straight";
  else {
    o << bends.size() << (bends.size() == 1 ? " bend" : " bends") << " (";
    for (size_t i = 0; i < bends.size(); ++i) o << (i ? ", " : "") << (bends[i] > 0 ? "+" : "") << deg(bends[i]);
    o << " deg)";
  }
  double rmin = 1e9, rmax = 0;
  for (const Table& t : tables) rmin = std::min(rmin, t.radius), rmax = std::max(rmax, t.radius);
  o << "; main room " << num(room_depth) << " x " << num(room_width) << " m; " << tables.size() << " tables (r "
    << num(rmin) << "-" << num(rmax) << " m), " << tables_in_view << " in clear view from Pose_B; " << shelves
    << " shelves, " << boxes << " boxes, " << desks << " desks, " << partitions << " partitions; path " << num([&] {
         double len = 0;
         for (size_t i = 1; i < path.size(); ++i) len += norm(path[i] - path[i - 1]);
         return len;
       }())
    << " m; layout " << attempts;
  return o.str();
}

GeneratedWorld generateWorld(std::uint64_t seed, const GeneratorParams& p) {
  const std::string bad = validate(p);
  if (!bad.empty()) throw std::invalid_argument("generateWorld: " + bad);
  const std::string source = "generated_" + std::to_string(seed);
  Rng rng(seed);
  std::string failure;
  for (int attempt = 1; attempt <= p.max_attempts; ++attempt) {
    const Layout l = drawLayout(rng, p);
    if (!l.failure.empty()) {
      failure = l.failure;
      continue;
    }
    const std::string head = header(seed, l), text = body(l);
    // Every check runs on the world as parsed back from the text: what the file says.
    const sim::World world = sim::parseWorld(head + text, source);
    if (!(failure = checkStartBox(world, p)).empty()) continue;

    // Reachability on the rasterised map with the tables drawn in (they are not on /map, but
    // the robot must not drive through them), inflated as move_base_lite inflates, for a robot
    // route_margin wider than it is.
    sim::World solid = world;
    for (sim::Obstacle& o : solid.obstacles) o.in_map = true;
    nav::CostmapConfig cc;
    cc.robot_radius = p.robot_radius + p.route_margin;
    const nav::Costmap costmap(sim::rasterise(solid, p.map_resolution, p.map_margin), cc);
    const sim::Scene scene(world);

    for (int t = 0; t < p.pose_b_tries; ++t) {
      const Vec2 at = l.room.toMap(rng.uniform(kHalfWall, l.depth - kHalfWall),
                                   rng.uniform(-l.side_right + kHalfWall, l.side_left - kHalfWall));
      const double yaw_jitter = rng.uniform(-0.35, 0.35);
      Pose2D b{mm(at.x), mm(at.y), 0.0};
      double clearance = std::numeric_limits<double>::infinity();
      for (const sim::Obstacle& o : world.obstacles)
        clearance = std::min(clearance, o.footprint.signedDistance(b.position()));
      if (clearance < p.robot_radius + p.pose_b_clearance) {
        failure = "no free Pose_B";
        continue;
      }
      // Face the tables near enough to count: towards their centroid.
      Vec2 sum{};
      int near = 0;
      for (size_t i = 0; i < l.table_centers.size(); ++i)
        if (norm(l.table_centers[i] - b.position()) < p.view_range) sum = sum + l.table_centers[i], ++near;
      if (near < p.min_tables_in_view) {
        failure = "no Pose_B near " + std::to_string(p.min_tables_in_view) + " tables";
        continue;
      }
      const Vec2 aim = (1.0 / near) * sum - b.position();
      b.yaw = rad4(normalizeAngle(std::atan2(aim.y, aim.x) + yaw_jitter));
      std::vector<Table> tables = tablesInView(world, scene, b, p);
      const int seen = int(std::count_if(tables.begin(), tables.end(), [](const Table& x) { return x.in_view; }));
      if (seen < p.min_tables_in_view) {
        failure = "fewer than " + std::to_string(p.min_tables_in_view) + " tables in clear view from any Pose_B";
        continue;
      }
      const nav::PlanResult route = nav::plan(costmap, world.start.position(), b.position());
      if (route.status != nav::PlanResult::Status::kOk) {
        failure = "Pose_B not reachable: " + route.reason;
        continue;
      }

      GeneratedWorld g;
      g.seed = seed;
      g.attempts = attempt;
      g.yaml = head + text + mission(b, tables);
      g.world = sim::parseWorld(g.yaml, source);
      g.pose_b = *g.world.pose_b;
      g.corridor_width = l.width;
      g.corridor_length = l.length;
      g.bends = l.bends;
      g.corridor_axis = l.axis;
      for (const int i : l.left_walls) g.corridor_left.push_back("walls[" + std::to_string(i) + "]");
      for (const int i : l.right_walls) g.corridor_right.push_back("walls[" + std::to_string(i) + "]");
      for (const int i : l.partition_walls) g.partition_labels.push_back("walls[" + std::to_string(i) + "]");
      g.main_room = {l.room.origin.x, l.room.origin.y, l.room.heading};
      g.room_depth = l.depth;
      g.room_width = l.side_left + l.side_right;
      g.room_left = l.side_left;
      g.room_right = l.side_right;
      for (Table& x : tables) {
        x.wall_gap = x.table_gap = std::numeric_limits<double>::infinity();
        for (const sim::Obstacle& o : g.world.obstacles) {
          const double d = gap(Footprint::circle(x.center, x.radius), o.footprint);
          if (o.footprint.kind != Footprint::Kind::kCircle)
            x.wall_gap = std::min(x.wall_gap, d);
          else if (norm(o.footprint.center - x.center) > 1e-9)
            x.table_gap = std::min(x.table_gap, d);
        }
      }
      g.tables = tables;
      g.tables_in_view = seen;
      g.shelves = l.shelves;
      g.boxes = l.box_count;
      g.desks = l.desks;
      g.partitions = l.partitions;
      g.path = route.path;
      return g;
    }
  }
  throw std::runtime_error("generateWorld(seed " + std::to_string(seed) + "): no valid world in " +
                           std::to_string(p.max_attempts) + " layouts (the last failed: " + failure + ")");
}

}  // namespace assignment1::worldgen
