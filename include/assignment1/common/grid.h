// An occupancy grid as plain data, laid out as nav_msgs/OccupancyGrid: what the simulator
// rasterises its world into and what the costmap's static layer reads.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "assignment1/common/geometry.h"

namespace assignment1 {

struct Grid {
  int width = 0, height = 0;
  double resolution = 0.05;   // metres per cell
  Vec2 origin;                // map-frame position of cell (0, 0)'s outer corner
  std::vector<int8_t> cells;  // row-major from the origin; 0 free, 100 occupied, -1 unknown

  int8_t at(int col, int row) const { return cells[size_t(row) * size_t(width) + size_t(col)]; }
  /// Occupancy of the cell holding a map-frame point; -1 outside the grid.
  int8_t atPoint(Vec2 p) const {
    const int col = int(std::floor((p.x - origin.x) / resolution));
    const int row = int(std::floor((p.y - origin.y) / resolution));
    if (col < 0 || row < 0 || col >= width || row >= height) return -1;
    return at(col, row);
  }
};

}  // namespace assignment1
