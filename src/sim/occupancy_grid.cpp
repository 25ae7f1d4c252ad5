#include "assignment1/sim/occupancy_grid.h"

#include <algorithm>
#include <cmath>

namespace assignment1::sim {

Grid rasterise(const World& world, double resolution, double margin) {
  Grid g;
  g.resolution = resolution;
  Vec2 lo{world.start.x, world.start.y}, hi = lo;
  for (const Obstacle& o : world.obstacles) {
    Vec2 a, b;
    o.footprint.bounds(&a, &b);
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y)};
  }
  // Snap the origin to the resolution so cells line up with round coordinates.
  g.origin = {std::floor((lo.x - margin) / resolution) * resolution, std::floor((lo.y - margin) / resolution) * resolution};
  g.width = int(std::ceil((hi.x + margin - g.origin.x) / resolution));
  g.height = int(std::ceil((hi.y + margin - g.origin.y) / resolution));
  g.cells.assign(size_t(g.width) * size_t(g.height), 0);

  // A cell is occupied when the shape reaches within half a cell of its centre: conservative
  // enough that a 5 cm desk leg or a diagonal wall never falls between cells.
  const double reach = 0.5 * resolution;
  for (const Obstacle& o : world.obstacles) {
    if (!o.in_map) continue;
    Vec2 a, b;
    o.footprint.bounds(&a, &b);
    const int c0 = std::max(0, int(std::floor((a.x - g.origin.x - reach) / resolution)));
    const int c1 = std::min(g.width - 1, int(std::floor((b.x - g.origin.x + reach) / resolution)));
    const int r0 = std::max(0, int(std::floor((a.y - g.origin.y - reach) / resolution)));
    const int r1 = std::min(g.height - 1, int(std::floor((b.y - g.origin.y + reach) / resolution)));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const Vec2 centre{g.origin.x + (c + 0.5) * resolution, g.origin.y + (r + 0.5) * resolution};
        if (o.footprint.signedDistance(centre) <= reach) g.cells[size_t(r) * size_t(g.width) + size_t(c)] = 100;
      }
  }
  return g;
}

}  // namespace assignment1::sim
