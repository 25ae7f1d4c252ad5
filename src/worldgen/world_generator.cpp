#include "assignment1/worldgen/world_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "assignment1/nav/costmap.h"
#include "assignment1/nav/planner.h"
#include "assignment1/sim/occupancy_grid.h"

namespace assignment1::worldgen {

using sim::Footprint;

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

namespace {

constexpr double kWall = sim::kDefaultWallThickness;
constexpr double kHalfWall = 0.5 * kWall;

// Uniform numbers from mt19937_64's raw outputs: the engine's sequence is fixed by the
// standard, the library's distributions are not (libstdc++ and libc++ differ).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double unit() { return double(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double uniform(const Range& r) { return uniform(r.min, r.max); }
  int integer(int lo, int hi) {  // [lo, hi]; bias of order 2^-53, irrelevant here
    return std::min(hi, lo + int(unit() * double(hi - lo + 1)));
  }
  bool chance(double p) { return unit() < p; }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
};

// Values are rounded when drawn to what the file will say, so the checks see the file's world.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }
double rad4(double v) { return std::round(v * 10000.0) / 10000.0; }

std::string num(double v) { return formatFixed(v, 3); }
std::string deg(double rad) { return formatFixed(rad * 180.0 / kPi, 1); }

// The parser's footprint of a wall: a box of the segment's length, no end caps.
Footprint wallFootprint(Vec2 a, Vec2 b) {
  return Footprint::rectangle(0.5 * (a + b), 0.5 * norm(b - a), kHalfWall, std::atan2(b.y - a.y, b.x - a.x));
}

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

namespace {

// A frame for the main room: u along the corridor's last heading, v to its left.
struct Frame {
  Vec2 origin;
  double heading = 0.0;
  Vec2 toMap(double u, double v) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return {origin.x + c * u - s * v, origin.y + s * u + c * v};
  }
  Vec2 toLocal(Vec2 p) const {
    const double c = std::cos(heading), s = std::sin(heading);
    const Vec2 d = p - origin;
    return {c * d.x + s * d.y, -s * d.x + c * d.y};
  }
};

struct WallEntry {
  Vec2 from, to;
  std::string comment;
};
struct BoxEntry {
  Vec2 center;
  double size_x = 0, size_y = 0, yaw = 0, height = 1.0;
  std::string comment;
};

// What a placed thing is, for the gaps it must keep.
enum class SolidKind { kWall, kPartition, kFurniture };
struct Solid {
  Footprint footprint;  // the desk's whole top for a desk, though only its legs are written
  SolidKind kind;
};

struct Layout {
  std::vector<WallEntry> walls;
  std::vector<BoxEntry> boxes;
  std::vector<Vec2> table_centers;
  std::vector<double> table_radii;
  std::vector<Solid> solids;
  double width = 0, length = 0;
  std::vector<double> bends;
  std::vector<Vec2> axis;
  std::vector<int> left_walls, right_walls;  // indices into walls
  Frame room;
  double depth = 0, side_left = 0, side_right = 0;     // the room's wall centre lines in its frame
  int room_left = -1, room_right = -1, room_far = -1;  // indices into walls (and solids)
  std::vector<int> partition_walls;                    // indices into walls
  int shelves = 0, box_count = 0, desks = 0, partitions = 0;
  std::string failure;  // why the layout was given up, empty when complete
};

void addWall(Layout* l, Vec2 a, Vec2 b, const std::string& comment, SolidKind kind = SolidKind::kWall) {
  a = {mm(a.x), mm(a.y)};
  b = {mm(b.x), mm(b.y)};
  l->walls.push_back({a, b, comment});
  l->solids.push_back({wallFootprint(a, b), kind});
}

// The start room around the origin and the corridor from its doorway, with the axis' corners.
void drawStartRoomAndCorridor(Rng& rng, const GeneratorParams& p, Layout* l) {
  const double front = mm(rng.uniform(p.start_room_front));
  const double back = -mm(rng.uniform(p.start_room_back));
  const double left = mm(rng.uniform(p.start_room_side));
  const double right = -mm(rng.uniform(p.start_room_side));
  l->width = mm(rng.uniform(p.corridor_width));
  const double offset = 0.5 * l->width + kHalfWall;  // the corridor walls' centre lines from the axis

  // Side walls run past the corners by half a thickness, so the corners have no notch.
  addWall(l, {back, left}, {back, right}, "start room, back wall");
  addWall(l, {back - kHalfWall, left}, {front + kHalfWall, left}, "start room, left wall");
  addWall(l, {back - kHalfWall, right}, {front + kHalfWall, right}, "start room, right wall");
  // The front wall stops at the corridor walls' centre lines: its ends are the door posts.
  addWall(l, {front, left}, {front, offset}, "start room, front wall left of the doorway (door post)");
  addWall(l, {front, right}, {front, -offset}, "start room, front wall right of the doorway (door post)");

  // Corridor: first piece along +x out of the doorway, then up to max_bends bends.
  const double length = rng.uniform(p.corridor_length);
  int bends = rng.integer(0, p.max_bends);
  while (bends > 0 && length < (bends + 1) * p.min_segment_length) --bends;
  std::vector<double> weights(size_t(bends) + 1);
  double total = 0.0;
  for (double& w : weights) total += (w = rng.uniform(0.3, 1.0));
  std::vector<double> pieces;
  for (const double w : weights)
    pieces.push_back(mm(p.min_segment_length + (length - (bends + 1) * p.min_segment_length) * w / total));
  for (int i = 0; i < bends; ++i) l->bends.push_back(rad4(rng.sign() * rng.uniform(p.min_bend, p.max_bend)));

  std::vector<double> headings{0.0};
  for (const double b : l->bends) headings.push_back(headings.back() + b);
  l->axis = {{front, 0.0}};
  l->length = 0.0;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Vec2 d{std::cos(headings[i]), std::sin(headings[i])};
    l->axis.push_back(l->axis.back() + pieces[i] * d);
    l->length += pieces[i];
  }

  // Each wall is the axis offset by `offset`, mitred at the bends: the centre lines meet on the
  // bisector, and each piece runs on by half a thickness times tan(bend / 2), which closes the
  // outer wedge exactly and adds nothing on the inner side.
  for (const double side : {1.0, -1.0}) {
    const char* name = side > 0 ? "left" : "right";
    std::vector<Vec2> corner;
    std::vector<double> extend_start, extend_end;
    corner.push_back({front - kHalfWall, side * offset});  // flush with the start room's inner face
    for (size_t j = 1; j + 1 < l->axis.size(); ++j) {
      const double bisector = 0.5 * (headings[j - 1] + headings[j]);
      const double reach = offset / std::cos(0.5 * l->bends[j - 1]);
      corner.push_back(l->axis[j] + side * reach * Vec2{-std::sin(bisector), std::cos(bisector)});
    }
    const double last = headings.back();
    const Vec2 d{std::cos(last), std::sin(last)};
    corner.push_back(l->axis.back() + side * offset * Vec2{-d.y, d.x} +
                     kHalfWall * d);  // flush with the room's inner face
    for (size_t j = 0; j + 1 < corner.size(); ++j) {
      const Vec2 dir{std::cos(headings[j]), std::sin(headings[j])};
      const double run_in = j == 0 ? 0.0 : kHalfWall * std::tan(0.5 * std::abs(l->bends[j - 1]));
      const double run_on = j + 2 == corner.size() ? 0.0 : kHalfWall * std::tan(0.5 * std::abs(l->bends[j]));
      (side > 0 ? l->left_walls : l->right_walls).push_back(int(l->walls.size()));
      addWall(l, corner[j] - run_in * dir, corner[j + 1] + run_on * dir,
              std::string("corridor, ") + name + " side" +
                  (corner.size() > 2 ? ", piece " + std::to_string(j + 1) + " of " + std::to_string(corner.size() - 1)
                                     : ""));
    }
  }
  l->room.origin = l->axis.back();
  l->room.heading = headings.back();
}

void drawMainRoom(Rng& rng, const GeneratorParams& p, Layout* l) {
  const Frame& f = l->room;
  l->depth = mm(rng.uniform(p.room_depth));
  l->side_left = mm(0.5 * l->width + rng.uniform(p.room_side_beyond_corridor));
  l->side_right = mm(0.5 * l->width + rng.uniform(p.room_side_beyond_corridor));
  const double offset = 0.5 * l->width + kHalfWall, D = l->depth, L = l->side_left, R = l->side_right;
  // The entry wall's pieces run from the corridor walls' centre lines out to the side walls:
  // the corridor ends in an opening, with open space on both sides of the robot.
  addWall(l, f.toMap(0, L + kHalfWall), f.toMap(0, offset), "main room, entry wall left of the corridor");
  addWall(l, f.toMap(0, -R - kHalfWall), f.toMap(0, -offset), "main room, entry wall right of the corridor");
  l->room_left = int(l->walls.size());
  addWall(l, f.toMap(0, L), f.toMap(D, L), "main room, left wall");
  l->room_right = int(l->walls.size());
  addWall(l, f.toMap(0, -R), f.toMap(D, -R), "main room, right wall");
  l->room_far = int(l->walls.size());
  addWall(l, f.toMap(D, L + kHalfWall), f.toMap(D, -R - kHalfWall), "main room, far wall");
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

struct RoomBox {                     // a rectangle in the room's frame
  double u, v, half_u, half_v, yaw;  // yaw relative to the room
};

Footprint toMap(const Frame& f, const RoomBox& b) {
  return Footprint::rectangle(f.toMap(b.u, b.v), b.half_u, b.half_v, f.heading + b.yaw);
}

class Placer {
 public:
  Placer(const GeneratorParams& p, Layout* l) : p_(p), l_(l) {
    const double hw = 0.5 * l->width + p.entry_keepout_side;
    keepout_ = toMap(l->room, {0.5 * p.entry_keepout_depth, 0.0, 0.5 * p.entry_keepout_depth, hw, 0.0});
  }

  // The room's inside, faces: u in [u0, u1], v in [v0, v1].
  double u0() const { return kHalfWall; }
  double u1() const { return l_->depth - kHalfWall; }
  double v0() const { return -l_->side_right + kHalfWall; }
  double v1() const { return l_->side_left - kHalfWall; }

  bool inside(const Footprint& f, double margin) const {
    auto ok = [&](Vec2 m) {
      const Vec2 q = l_->room.toLocal(m);
      return q.x >= u0() + margin && q.x <= u1() - margin && q.y >= v0() + margin && q.y <= v1() - margin;
    };
    if (f.kind == Footprint::Kind::kCircle) {
      const Vec2 q = l_->room.toLocal(f.center);
      const double m = margin + f.radius;
      return q.x >= u0() + m && q.x <= u1() - m && q.y >= v0() + m && q.y <= v1() - m;
    }
    for (const Vec2& c : corners(f))
      if (!ok(c)) return false;
    return true;
  }
  bool clearOfEntry(const Footprint& f) const { return gap(f, keepout_) > 0.0; }

  // The smallest gap from f to the solids of the given kind (skipping index `skip`).
  double gapTo(const Footprint& f, SolidKind kind, int skip = -1) const {
    double g = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < l_->solids.size(); ++i)
      if (l_->solids[i].kind == kind && int(i) != skip) g = std::min(g, gap(f, l_->solids[i].footprint));
    return g;
  }
  double gapToAny(const Footprint& f) const {
    return std::min({gapTo(f, SolidKind::kWall), gapTo(f, SolidKind::kPartition), gapTo(f, SolidKind::kFurniture)});
  }

  void addBox(const Footprint& f, double height, const std::string& comment, bool solid = true) {
    l_->boxes.push_back(
        {{mm(f.center.x), mm(f.center.y)}, mm(2 * f.half_x), mm(2 * f.half_y), rad4(f.yaw), height, comment});
    if (solid) l_->solids.push_back({f, SolidKind::kFurniture});
  }

  // Rounded as the file writes it, so the gaps checked are the file's.
  static Footprint rounded(const Footprint& f) {
    return Footprint::rectangle({mm(f.center.x), mm(f.center.y)}, 0.5 * mm(2 * f.half_x), 0.5 * mm(2 * f.half_y),
                                rad4(f.yaw));
  }

  const GeneratorParams& p_;
  Layout* l_;
  Footprint keepout_;
};

constexpr int kPlacementTries = 200;

void drawPartitions(Rng& rng, Placer& pl) {
  const GeneratorParams& p = pl.p_;
  Layout* l = pl.l_;
  const Frame& f = l->room;
  const int wanted = rng.integer(p.min_partitions, p.max_partitions);
  const double passage = p.passage_gap;
  for (int k = 0; k < wanted; ++k) {
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed; ++t) {
      const double length = rng.uniform(p.partition_length);
      const int style = rng.integer(0, 3);  // 0, 1: from a side wall; 2: from the far wall; 3: free-standing
      Vec2 a, b;
      int attached = -1;  // the wall it starts in
      std::string what;
      if (style <= 1) {
        const double u = rng.uniform(p.entry_keepout_depth + 0.5, l->depth - kHalfWall - passage - kHalfWall);
        const double from = style == 0 ? l->side_left : -l->side_right;
        const double dir = style == 0 ? -1.0 : 1.0;
        a = f.toMap(u, from);
        b = f.toMap(u, from + dir * length);
        attached = style == 0 ? l->room_left : l->room_right;
        what = std::string("partition from the ") + (style == 0 ? "left" : "right") + " wall (free end in the room)";
      } else if (style == 2) {
        const double v = rng.uniform(pl.v0() + passage, pl.v1() - passage);
        a = f.toMap(l->depth, v);
        b = f.toMap(l->depth - length, v);
        attached = l->room_far;
        what = "partition from the far wall (free end in the room)";
      } else {
        const bool along = rng.chance(0.5);
        const Vec2 c{rng.uniform(pl.u0(), pl.u1()), rng.uniform(pl.v0(), pl.v1())};
        const Vec2 h = along ? Vec2{0.5 * length, 0} : Vec2{0, 0.5 * length};
        a = f.toMap(c.x - h.x, c.y - h.y);
        b = f.toMap(c.x + h.x, c.y + h.y);
        what = "partition, free-standing (both ends free)";
      }
      const Footprint fp = wallFootprint({mm(a.x), mm(a.y)}, {mm(b.x), mm(b.y)});
      // Attached ones begin on the wall's centre line and leave the room through no other wall.
      if (attached < 0 && !pl.inside(fp, passage)) continue;
      if (attached >= 0 && pl.gapTo(fp, SolidKind::kWall, attached) < passage) continue;
      if (!pl.clearOfEntry(fp) || pl.gapTo(fp, SolidKind::kPartition) < passage) continue;
      l->partition_walls.push_back(int(l->walls.size()));
      addWall(l, a, b, what, SolidKind::kPartition);
      ++l->partitions;
      placed = true;
    }
    if (!placed && k < p.min_partitions) {
      l->failure = "no room for partition " + std::to_string(k + 1);
      return;
    }
  }
}

void drawFurniture(Rng& rng, Placer& pl) {
  const GeneratorParams& p = pl.p_;
  Layout* l = pl.l_;
  auto fits = [&](const Footprint& f, double wall_gap) {
    return pl.inside(f, wall_gap) && pl.clearOfEntry(f) && pl.gapTo(f, SolidKind::kWall) >= wall_gap &&
           pl.gapTo(f, SolidKind::kPartition) >= p.furniture_gap &&
           pl.gapTo(f, SolidKind::kFurniture) >= p.furniture_gap;
  };
  auto fail = [&](const char* what, int k) {
    l->failure = std::string("no room for ") + what + " " + std::to_string(k + 1);
  };

  // Tall shelves, standing 2 cm off the far or a side wall, their long side along it.
  const int shelves = rng.integer(p.min_shelves, p.max_shelves);
  for (int k = 0; k < shelves; ++k) {
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed; ++t) {
      const double len = rng.uniform(1.0, 2.0), dep = rng.uniform(0.3, 0.45);
      const int wall = rng.integer(0, 2);  // far, left, right
      RoomBox b{};
      if (wall == 0)
        b = {pl.u1() - 0.02 - 0.5 * dep, rng.uniform(pl.v0() + 0.5 * len, pl.v1() - 0.5 * len), 0.5 * dep, 0.5 * len,
             0};
      else
        b = {rng.uniform(pl.u0() + 0.5 * len, pl.u1() - 0.5 * len),
             wall == 1 ? pl.v1() - 0.02 - 0.5 * dep : pl.v0() + 0.02 + 0.5 * dep, 0.5 * len, 0.5 * dep, 0};
      const Footprint fp = Placer::rounded(toMap(l->room, b));
      if (!fits(fp, 0.01)) continue;
      pl.addBox(fp, 2.0,
                std::string("tall shelf against the ") +
                    (wall == 0   ? "far"
                     : wall == 1 ? "left"
                                 : "right") +
                    " wall");
      ++l->shelves;
      placed = true;
    }
    if (!placed && k < p.min_shelves) return fail("shelf", k);
  }

  // Boxes anywhere, at any angle.
  const int boxes = rng.integer(p.min_boxes, p.max_boxes);
  for (int k = 0; k < boxes; ++k) {
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed; ++t) {
      const RoomBox b{rng.uniform(pl.u0(), pl.u1()), rng.uniform(pl.v0(), pl.v1()), 0.5 * rng.uniform(0.3, 0.9),
                      0.5 * rng.uniform(0.3, 0.9), rng.uniform(-0.5 * kPi, 0.5 * kPi)};
      const Footprint fp = Placer::rounded(toMap(l->room, b));
      if (!fits(fp, p.furniture_gap)) continue;
      pl.addBox(fp, mm(rng.uniform(0.6, 1.2)), "box");
      ++l->box_count;
      placed = true;
    }
    if (!placed && k < p.min_boxes) return fail("box", k);
  }

  // Desks: the top is above the laser plane, which sees only the four 5 cm legs.
  const int desks = rng.integer(p.min_desks, p.max_desks);
  for (int k = 0; k < desks; ++k) {
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed; ++t) {
      const double len = mm(rng.uniform(1.0, 1.6)), wid = mm(rng.uniform(0.5, 0.8));
      const RoomBox b{rng.uniform(pl.u0(), pl.u1()), rng.uniform(pl.v0(), pl.v1()), 0.5 * len, 0.5 * wid,
                      rng.chance(0.5) ? 0.0 : 0.5 * kPi};
      const Footprint top = Placer::rounded(toMap(l->room, b));
      if (!fits(top, p.furniture_gap)) continue;
      l->solids.push_back({top, SolidKind::kFurniture});  // tables keep off the whole desk
      const std::string name =
          "desk " + num(len) + " x " + num(wid) + " at (" + num(top.center.x) + ", " + num(top.center.y) + ")";
      const double c = std::cos(top.yaw), s = std::sin(top.yaw);
      for (int leg = 0; leg < 4; ++leg) {
        const Vec2 local{(leg & 1 ? 1 : -1) * (top.half_x - 0.025), (leg & 2 ? 1 : -1) * (top.half_y - 0.025)};
        const Vec2 at{top.center.x + c * local.x - s * local.y, top.center.y + s * local.x + c * local.y};
        pl.addBox(
            Footprint::rectangle(at, 0.025, 0.025, top.yaw), 0.75,
            name + ": leg " + std::to_string(leg + 1) + " of 4" + (leg == 0 ? " (the laser passes under its top)" : ""),
            false);
      }
      ++l->desks;
      placed = true;
    }
    if (!placed && k < p.min_desks) return fail("desk", k);
  }
}

// Tables: some at random, some deliberately just outside the limits (near a wall's or a piece
// of furniture's face, or near another table), since those are the hard cases to detect.
void drawTables(Rng& rng, Placer& pl) {
  const GeneratorParams& p = pl.p_;
  Layout* l = pl.l_;
  const int wanted = rng.integer(p.min_tables, p.max_tables);
  for (int k = 0; k < wanted; ++k) {
    bool placed = false;
    for (int t = 0; t < kPlacementTries && !placed; ++t) {
      const double r = mm(rng.uniform(p.table_radius));
      Vec2 c{};
      const double mode = rng.unit();
      if (mode < p.near_probability) {
        // Near the nearest face to a random point: out along the normal from its closest point.
        const Vec2 q = l->room.toMap(rng.uniform(pl.u0(), pl.u1()), rng.uniform(pl.v0(), pl.v1()));
        const Solid* nearest = nullptr;
        double best = std::numeric_limits<double>::infinity();
        for (const Solid& s : l->solids) {
          const double d = s.footprint.signedDistance(q);
          if (d < best) best = d, nearest = &s;
        }
        if (!nearest || best <= 1e-3) continue;
        const double h = 1e-4;  // the distance's gradient is the outward normal
        const Vec2 n =
            (1.0 / (2 * h)) *
            Vec2{nearest->footprint.signedDistance(q + Vec2{h, 0}) - nearest->footprint.signedDistance(q - Vec2{h, 0}),
                 nearest->footprint.signedDistance(q + Vec2{0, h}) - nearest->footprint.signedDistance(q - Vec2{0, h})};
        if (!(norm(n) > 0.5)) continue;
        const Vec2 u = (1.0 / norm(n)) * n;
        const Vec2 face = q - best * u;
        c = face + (r + p.table_wall_gap + 0.002 + rng.uniform(0.0, p.near_band)) * u;
      } else if (mode < 2 * p.near_probability && !l->table_centers.empty()) {
        const int j = rng.integer(0, int(l->table_centers.size()) - 1);
        const double a = rng.uniform(-kPi, kPi);
        c = l->table_centers[size_t(j)] +
            (l->table_radii[size_t(j)] + r + p.table_table_gap + 0.002 + rng.uniform(0.0, p.near_band)) *
                Vec2{std::cos(a), std::sin(a)};
      } else {
        c = l->room.toMap(rng.uniform(pl.u0(), pl.u1()), rng.uniform(pl.v0(), pl.v1()));
      }
      c = {mm(c.x), mm(c.y)};
      const Footprint fp = Footprint::circle(c, r);
      if (!pl.inside(fp, p.table_wall_gap) || !pl.clearOfEntry(fp) || pl.gapToAny(fp) < p.table_wall_gap) continue;
      bool apart = true;
      for (size_t j = 0; j < l->table_centers.size() && apart; ++j)
        apart = norm(c - l->table_centers[j]) - r - l->table_radii[j] >= p.table_table_gap;
      if (!apart) continue;
      l->table_centers.push_back(c);
      l->table_radii.push_back(r);
      placed = true;
    }
    if (!placed && k < p.min_tables) {
      l->failure = "no room for table " + std::to_string(k + 1);
      return;
    }
  }
}

Layout drawLayout(Rng& rng, const GeneratorParams& p) {
  Layout l;
  drawStartRoomAndCorridor(rng, p, &l);
  drawMainRoom(rng, p, &l);
  if ((l.failure = checkRoomIsClear(l)).empty()) {
    Placer pl(p, &l);
    drawPartitions(rng, pl);
    if (l.failure.empty()) drawFurniture(rng, pl);
    if (l.failure.empty()) drawTables(rng, pl);
  }
  return l;
}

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

}  // namespace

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
