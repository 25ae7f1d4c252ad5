#include "assignment1/sim/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace assignment1::sim {

namespace {
std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}
[[noreturn]] void refuse(const World& world, const std::string& what) {
  throw WorldError(world.source + ": cannot rasterise the map: " + what);
}
}  // namespace

Grid rasterise(const World& world, double resolution, double margin) {
  if (!(resolution > 0.0) || !std::isfinite(resolution) || !(margin >= 0.0) || !std::isfinite(margin))
    refuse(world, "resolution " + num(resolution) + " m and margin " + num(margin) +
                      " m (the resolution must be > 0, the margin >= 0, both finite)");
  Grid g;
  g.resolution = resolution;
  if (!std::isfinite(world.start.x) || !std::isfinite(world.start.y)) refuse(world, "the start is not finite");
  Vec2 lo{world.start.x, world.start.y}, hi = lo;
  for (const Obstacle& o : world.obstacles) {
    Vec2 a, b;
    o.footprint.bounds(&a, &b);
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
      refuse(world, o.label + " has no finite bounds");
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y)};
  }
  // Snap the origin to the resolution so cells line up with round coordinates.
  g.origin = {std::floor((lo.x - margin) / resolution) * resolution,
              std::floor((lo.y - margin) / resolution) * resolution};
  // Sized in doubles first: a world built without parseWorld's limits (or a fine resolution)
  // must not overflow the int sizes or ask for gigabytes.
  const double width = std::ceil((hi.x + margin - g.origin.x) / resolution);
  const double height = std::ceil((hi.y + margin - g.origin.y) / resolution);
  const double limit = double(kMaxGridCells);
  if (!(width <= limit && height <= limit && width * height <= limit))
    refuse(world, "it would be " + num(width) + " x " + num(height) + " cells at " + num(resolution) +
                      " m per cell, more than the limit of " + std::to_string(kMaxGridCells) +
                      " cells (use a smaller world or a coarser map_resolution)");
  g.width = int(width);
  g.height = int(height);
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
