// The world generator's own parts, private to src/worldgen: the random stream, the rounding
// to what the file says, and the layout a world is drawn as before it is written as a file.
// generateWorld (world_generator.cpp) draws a layout (layout.cpp: the rooms and the corridor;
// furniture_and_tables.cpp: what stands in the main room), writes it, and checks the world the
// file gives (checks.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "assignment1/worldgen/world_generator.h"

namespace assignment1::worldgen::detail {

using sim::Footprint;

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
inline double mm(double v) { return std::round(v * 1000.0) / 1000.0; }
inline double rad4(double v) { return std::round(v * 10000.0) / 10000.0; }

inline std::string num(double v) { return formatFixed(v, 3); }
inline std::string deg(double rad) { return formatFixed(rad * 180.0 / kPi, 1); }

// The parser's footprint of a wall: a box of the segment's length, no end caps.
inline Footprint wallFootprint(Vec2 a, Vec2 b) {
  return Footprint::rectangle(0.5 * (a + b), 0.5 * norm(b - a), kHalfWall, std::atan2(b.y - a.y, b.x - a.x));
}

// A rectangle's four corners (checks.cpp).
std::array<Vec2, 4> corners(const Footprint& f);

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

// A wall from a to b, rounded as the file writes it, and its footprint among the solids.
void addWall(Layout* l, Vec2 a, Vec2 b, const std::string& comment, SolidKind kind = SolidKind::kWall);

// A whole layout drawn from `rng`: the rooms and the corridor, then what stands in the main
// room; `failure` says why it was given up (layout.cpp).
Layout drawLayout(Rng& rng, const GeneratorParams& p);

// The main room's partitions, furniture and tables, in that order; on a failure it stops with
// l->failure set (furniture_and_tables.cpp).
void furnishMainRoom(Rng& rng, const GeneratorParams& p, Layout* l);

// The checks (checks.cpp): "" when they pass, else why not.
std::string checkRoomIsClear(const Layout& l);
std::string validate(const GeneratorParams& p);

}  // namespace assignment1::worldgen::detail
