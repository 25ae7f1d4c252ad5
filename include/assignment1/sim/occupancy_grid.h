// Rasterises a world's map entries into an occupancy grid (the /map a map_server would serve).
#pragma once

#include "assignment1/common/grid.h"
#include "assignment1/sim/world.h"

namespace assignment1::sim {

/// The most cells rasterise makes (50 MB of map): at 0.05 m per cell, about a 350 m square.
constexpr long kMaxGridCells = 50'000'000;

/// Cells that an in_map obstacle reaches are occupied (a 5 cm desk leg still shows), the others
/// free (none unknown); the grid spans every obstacle and the start pose plus `margin` around them.
/// Throws WorldError (one line, starting with world.source) for a resolution that is not > 0, a
/// margin that is not >= 0, or a grid of more than kMaxGridCells cells.
Grid rasterise(const World& world, double resolution, double margin);

}  // namespace assignment1::sim
