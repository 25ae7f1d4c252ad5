// Rasterises a world's map entries into an occupancy grid (the /map a map_server would serve).
#pragma once

#include <cstdint>
#include <vector>

#include "assignment1/sim/world.h"

namespace assignment1::sim {

struct Grid {
  double resolution = 0.05;  // metres per cell
  Vec2 origin;               // map-frame position of cell (0, 0)'s outer corner
  int width = 0, height = 0;
  std::vector<int8_t> cells; // row-major from the origin; 0 free, 100 occupied

  int8_t at(int col, int row) const { return cells[size_t(row) * size_t(width) + size_t(col)]; }
  /// Occupancy of the cell holding a map-frame point; -1 outside the grid.
  int8_t atPoint(Vec2 p) const;
};

/// Cells that an in_map obstacle reaches are occupied (a 5 cm desk leg still shows); the grid
/// spans every obstacle and the start pose plus `margin` around them.
Grid rasterise(const World& world, double resolution, double margin);

}  // namespace assignment1::sim
