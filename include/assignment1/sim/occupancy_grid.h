// Rasterises a world's map entries into an occupancy grid (the /map a map_server would serve).
#pragma once

#include "assignment1/common/grid.h"
#include "assignment1/sim/world.h"

namespace assignment1::sim {

/// Cells that an in_map obstacle reaches are occupied (a 5 cm desk leg still shows), the others
/// free (none unknown); the grid spans every obstacle and the start pose plus `margin` around them.
Grid rasterise(const World& world, double resolution, double margin);

}  // namespace assignment1::sim
