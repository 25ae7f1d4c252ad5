// What stands in the main room: partitions with free ends, tall shelves against the walls,
// boxes, desks (only their legs in the laser's plane), and the tables, some placed at random and
// some just outside the gaps they must keep, the hard cases to detect.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "layout.h"

namespace assignment1::worldgen::detail {

namespace {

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

}  // namespace

void furnishMainRoom(Rng& rng, const GeneratorParams& p, Layout* l) {
  Placer pl(p, l);
  drawPartitions(rng, pl);
  if (l->failure.empty()) drawFurniture(rng, pl);
  if (l->failure.empty()) drawTables(rng, pl);
}

}  // namespace assignment1::worldgen::detail
