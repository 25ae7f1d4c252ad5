// The checks on a layout and on the world its file gives: the footprints' gaps, the main room
// clear of the corridor, the generator's parameters, the start box free, and which tables the
// laser sees from a pose.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "layout.h"

namespace assignment1::worldgen {

namespace detail {

std::array<Vec2, 4> corners(const Footprint& f) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  std::array<Vec2, 4> out;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    const Vec2 l{sx[i] * f.half_x, sy[i] * f.half_y};
    out[size_t(i)] = {f.center.x + c * l.x - s * l.y, f.center.y + s * l.x + c * l.y};
  }
  return out;
}

// The main room must lie wholly beyond its entry wall: nothing of the start room or of the
// corridor (but the last pieces' ends, flush with the wall) may reach into it.
std::string checkRoomIsClear(const Layout& l) {
  const size_t room_walls = 5;
  std::vector<int> last_pieces{l.left_walls.back(), l.right_walls.back()};
  for (size_t i = 0; i + room_walls < l.walls.size(); ++i) {
    const bool last = std::find(last_pieces.begin(), last_pieces.end(), int(i)) != last_pieces.end();
    for (const Vec2& c : corners(l.solids[i].footprint)) {
      const double u = l.room.toLocal(c).x;
      if (u > (last ? kHalfWall + 1e-3 : -kHalfWall - 0.05))
        return "walls[" + std::to_string(i) + "] (" + l.walls[i].comment + ") reaches into the main room";
    }
  }
  return "";
}

std::string validate(const GeneratorParams& p) {
  auto range = [](const Range& r, double lo) { return r.min >= lo && r.max >= r.min && std::isfinite(r.max); };
  if (!range(p.start_room_front, 0.0) || !range(p.start_room_back, 0.0) || !range(p.start_room_side, 0.0))
    return "start room ranges must be 0 <= min <= max";
  if (!range(p.corridor_width, 0.1) || !range(p.corridor_length, 0.0) || !range(p.room_depth, 1.0) ||
      !range(p.room_side_beyond_corridor, 0.0) || !range(p.partition_length, 0.1))
    return "corridor and room ranges must be positive with min <= max";
  if (!range(p.table_radius, 0.01)) return "table_radius must be 0.01 <= min <= max";
  if (p.max_bends < 0 || !(p.min_bend >= 0 && p.max_bend >= p.min_bend && p.max_bend < 0.5 * kPi))
    return "bends: need max_bends >= 0 and 0 <= min_bend <= max_bend < pi/2";
  if (!(p.min_segment_length > 0)) return "min_segment_length must be > 0";
  if (p.min_tables < p.min_tables_in_view || p.max_tables < p.min_tables)
    return "need min_tables_in_view <= min_tables <= max_tables";
  if (p.min_shelves < 0 || p.max_shelves < p.min_shelves || p.min_boxes < 0 || p.max_boxes < p.min_boxes ||
      p.min_desks < 0 || p.max_desks < p.min_desks || p.min_partitions < 0 || p.max_partitions < p.min_partitions)
    return "furniture counts must be 0 <= min <= max";
  if (!(p.robot_radius > 0) || !(p.map_resolution > 0) || p.max_attempts < 1 || p.pose_b_tries < 1)
    return "robot_radius, map_resolution, max_attempts and pose_b_tries must be > 0";
  if (!(p.route_margin >= 0)) return "route_margin must be >= 0";
  if (p.start_room_front.min < p.start_box_xy + p.robot_radius + kHalfWall ||
      p.start_room_back.min < p.start_box_xy + p.robot_radius + kHalfWall ||
      p.start_room_side.min < p.start_box_xy + p.robot_radius + kHalfWall ||
      p.start_room_side.min < 0.5 * p.corridor_width.max + kWall + 0.1)
    return "the start room's ranges leave no room for the start box or the doorway";
  return sim::validate(p.laser);
}

}  // namespace detail

using detail::corners;
using detail::num;
using sim::Footprint;

namespace {

// Separating axes of two rectangles: true when they overlap.
bool rectanglesOverlap(const Footprint& a, const Footprint& b) {
  const auto ca = corners(a), cb = corners(b);
  for (const Footprint* f : {&a, &b})
    for (const double ang : {f->yaw, f->yaw + 0.5 * kPi}) {
      const Vec2 axis{std::cos(ang), std::sin(ang)};
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const Vec2& p : ca) a0 = std::min(a0, dot(p, axis)), a1 = std::max(a1, dot(p, axis));
      for (const Vec2& p : cb) b0 = std::min(b0, dot(p, axis)), b1 = std::max(b1, dot(p, axis));
      if (a1 < b0 || b1 < a0) return false;
    }
  return true;
}

}  // namespace

double gap(const Footprint& a, const Footprint& b) {
  using K = Footprint::Kind;
  if (a.kind == K::kCircle && b.kind == K::kCircle) return norm(a.center - b.center) - a.radius - b.radius;
  if (a.kind == K::kCircle) return b.signedDistance(a.center) - a.radius;
  if (b.kind == K::kCircle) return a.signedDistance(b.center) - b.radius;
  if (rectanglesOverlap(a, b)) return -1.0;
  // Two disjoint convex polygons are nearest at a corner of one of them.
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& p : corners(a)) d = std::min(d, b.signedDistance(p));
  for (const Vec2& p : corners(b)) d = std::min(d, a.signedDistance(p));
  return d;
}

std::vector<Table> tablesInView(const sim::World& world, const sim::Scene& scene, const Pose2D& base,
                                const GeneratorParams& p) {
  const sim::Laser laser(p.laser);
  const Scan scan = laser.scanAt(scene, base);  // no rng: no noise
  const Pose2D mount = base.compose({p.laser.mount_x, p.laser.mount_y, 0.0});
  std::vector<Table> out;
  std::vector<const sim::Obstacle*> cylinders;
  for (const sim::Obstacle& o : world.obstacles)
    if (o.footprint.kind == Footprint::Kind::kCircle) {
      cylinders.push_back(&o);
      out.push_back({o.footprint.center, o.footprint.radius});
    }
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.valid(i)) continue;
    const Vec2 hit = mount.transform(scan.point(i));
    // A return within 5 mm of a table's surface is that table's: tables keep 0.15 m from
    // anything else, so no other surface is that close.
    for (size_t t = 0; t < cylinders.size(); ++t)
      if (std::abs(cylinders[t]->footprint.signedDistance(hit)) < 0.005) {
        ++out[t].beams;
        out[t].farthest_hit = std::max(out[t].farthest_hit, double(scan.ranges[i]));
      }
  }
  // Unhidden: the beams that would end on the table were it alone, those that see the robot's own
  // body included (a table cut by the chassis shows a truncated arc, as one behind another does).
  for (int i = 0; i < p.laser.beams; ++i) {
    const double bearing = mount.yaw + scan.bearing(size_t(i));
    const Vec2 u{std::cos(bearing), std::sin(bearing)};
    for (size_t t = 0; t < cylinders.size(); ++t) {
      const Vec2 d = cylinders[t]->footprint.center - mount.position();
      const double along = d.x * u.x + d.y * u.y, r = cylinders[t]->footprint.radius;
      if (along > 0.0 && norm(d) * norm(d) - along * along < r * r && along < p.laser.range_max) ++out[t].beams_alone;
    }
  }
  for (Table& t : out)
    t.in_view = t.beams >= p.min_beams_on_table && t.farthest_hit <= p.view_range &&
                t.beams >= p.clear_view_fraction * t.beams_alone;
  return out;
}

std::string checkStartBox(const sim::World& world, const GeneratorParams& p) {
  // The robot is a disc, so its yaw cannot matter: sample its centre over the box; the distance
  // changes by at most the step's half diagonal between samples, which the margin covers.
  const int n = 12;
  const double step = 2.0 * p.start_box_xy / n, margin = step * std::sqrt(0.5);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const Vec2 c{world.start.x - p.start_box_xy + i * step, world.start.y - p.start_box_xy + j * step};
      for (const sim::Obstacle& o : world.obstacles) {
        const double d = o.footprint.signedDistance(c);
        if (d < p.robot_radius + margin)
          return "a start at (" + num(c.x) + ", " + num(c.y) + ") is " + num(d) + " m from " + o.label + " (needs " +
                 num(p.robot_radius + margin) + " m)";
      }
    }
  return "";
}

}  // namespace assignment1::worldgen
