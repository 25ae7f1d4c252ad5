// The layout's rooms and corridor: the start room around the origin, the corridor out of its
// doorway with its bends, and the main room's walls; then the main room is furnished
// (furniture_and_tables.cpp). Every value is drawn from the seed's stream in a fixed order.
#include <cmath>
#include <string>
#include <vector>

#include "layout.h"

namespace assignment1::worldgen::detail {

void addWall(Layout* l, Vec2 a, Vec2 b, const std::string& comment, SolidKind kind) {
  a = {mm(a.x), mm(a.y)};
  b = {mm(b.x), mm(b.y)};
  l->walls.push_back({a, b, comment});
  l->solids.push_back({wallFootprint(a, b), kind});
}

namespace {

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

}  // namespace

Layout drawLayout(Rng& rng, const GeneratorParams& p) {
  Layout l;
  drawStartRoomAndCorridor(rng, p, &l);
  drawMainRoom(rng, p, &l);
  if ((l.failure = checkRoomIsClear(l)).empty()) furnishMainRoom(rng, p, &l);
  return l;
}

}  // namespace assignment1::worldgen::detail
