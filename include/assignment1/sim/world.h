// The world a simulation runs in: obstacles as vertical prisms over 2D footprints, and the
// robot's start pose, read from a YAML world file (format: doc/worlds.md, "World files").
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "assignment1/common/geometry.h"

namespace assignment1::sim {

/// A problem with a world file: the message names the file, the entry and the problem.
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The footprint of an obstacle: an oriented rectangle or a circle, in the map frame.
struct Footprint {
  enum class Kind { kRectangle, kCircle };
  Kind kind = Kind::kRectangle;
  Vec2 center;
  double half_x = 0.0;  // rectangle half extents along its own axes
  double half_y = 0.0;
  double yaw = 0.0;     // rectangle orientation
  double radius = 0.0;  // circle radius

  static Footprint rectangle(Vec2 c, double hx, double hy, double yaw);
  static Footprint circle(Vec2 c, double r);

  /// Signed distance from p to the footprint's boundary: negative inside.
  double signedDistance(Vec2 p) const;
  /// Axis-aligned bounds: {min, max}.
  void bounds(Vec2* min, Vec2* max) const;
};

struct Obstacle {
  std::string label;  // "walls[3]", "cylinders[0]": how errors and tests name it
  Footprint footprint;
  double height = 1.0;  // metres above the floor
  bool in_map = true;   // drawn on /map
};

struct World {
  std::string name;
  std::string source;  // the file it came from, for messages
  std::vector<Obstacle> obstacles;
  Pose2D start;
  /// The mission's goal that travels with the world (`mission: {pose_b: [x, y, yaw]}`), when the
  /// file names one: generated worlds carry the Pose_B they were checked for.
  std::optional<Pose2D> pose_b;
};

/// Defaults for entries that do not set them.
constexpr double kDefaultWallThickness = 0.15;
constexpr double kDefaultWallHeight = 2.5;
constexpr double kDefaultBoxHeight = 1.0;
constexpr double kDefaultCylinderHeight = 0.874;  // the reference tables

/// Limits on a world's extent, checked by parseWorld so that no later stage (the rasterised
/// map, the Bullet scene) is asked for an absurd allocation: every coordinate (wall ends, box
/// and cylinder centres, the start) and every obstacle's whole footprint lie within
/// kMaxWorldCoordinate of the origin; sizes, thicknesses and radii are > 0 and at most
/// kMaxObstacleSize; heights are > 0 and at most kMaxObstacleHeight; all numbers are finite.
constexpr double kMaxWorldCoordinate = 1000.0;  // m, in x and in y
constexpr double kMaxObstacleSize = 1000.0;     // m
constexpr double kMaxObstacleHeight = 100.0;    // m

/// Parses a world from YAML text; `source` names it in error messages. Throws WorldError (one
/// line, starting with `source`) for anything malformed or outside the limits above.
World parseWorld(const std::string& yaml_text, const std::string& source);
/// Reads and parses a world file. Throws WorldError, also when the path cannot be read or is a
/// directory.
World loadWorldFile(const std::string& path);

}  // namespace assignment1::sim
