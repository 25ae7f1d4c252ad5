// A map_server map file (YAML + PGM, what the course's map and every SLAM tool's map_saver
// write) read into an occupancy grid, with map_server's rules: `image` relative to the YAML,
// `resolution`, `origin` [x, y, yaw], `negate`, `occupied_thresh`, `free_thresh`, `mode`
// (trinary, scale, raw). The image's top row is the map's far (+y) edge.
#pragma once

#include <string>

#include "assignment1/common/grid.h"
#include "assignment1/sim/world.h"

namespace assignment1::sim {

/// The grid `yaml_path` describes. Throws WorldError with one line naming the file and what is
/// wrong: a missing or malformed key, a threshold outside [0, 1] or free_thresh above
/// occupied_thresh, an unknown mode, an origin yaw other than 0 (this grid has none), an image
/// that is missing, not a PGM (P2 or P5), truncated, or larger than kMaxGridCells.
Grid loadMapFile(const std::string& yaml_path);

/// The same from the YAML's text and the image's bytes (`image_name` for messages).
Grid parseMapFile(const std::string& yaml_text, const std::string& source, const std::string& image_bytes,
                  const std::string& image_name);

}  // namespace assignment1::sim
