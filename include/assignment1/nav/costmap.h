// A 2D costmap in the spirit of costmap_2d: a static layer from /map, an obstacle layer from
// the laser (what the map lacks, such as the tables), and inflation by the robot's radius.
#pragma once

#include <cstdint>
#include <vector>

#include "assignment1/common/geometry.h"
#include "assignment1/common/grid.h"
#include "assignment1/common/scan.h"

namespace assignment1::nav {

struct Cell {
  int x = 0, y = 0;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
};

struct CostmapConfig {
  double robot_radius = 0.27;        // cells closer than this to an obstacle are lethal
  double inflation_radius = 0.55;    // cost decays to zero at this distance
  double cost_scaling = 5.0;         // 1/m: how fast the cost falls beyond the robot's radius
  double obstacle_range = 2.5;       // m: laser hits nearer than this are marked
  double raytrace_range = 3.0;       // m: beams clear the cells they cross up to this far,
  double clear_tolerance = 0.02;     // m:   a mark when they pass this near where it was seen
  double static_refine_range = 1.0;  // m: returns on the static map's small obstacles this near
                                     //   the robot are marked too, at the very return;
  int small_obstacle_cells = 16;     //   small: at most this many cells (8-connected)
};

class Costmap {
 public:
  static constexpr uint8_t kLethal = 254;  // the robot's centre here means contact
  static constexpr uint8_t kMaxInflated = 252;

  /// `map` is the static layer, as /map gives it; unknown cells count as free.
  Costmap(const Grid& map, const CostmapConfig& config);

  int width() const { return map_.width; }
  int height() const { return map_.height; }
  double resolution() const { return map_.resolution; }
  const CostmapConfig& config() const { return config_; }

  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < map_.width && c.y < map_.height; }
  bool toCell(Vec2 p, Cell* c) const;
  Vec2 toWorld(Cell c) const;  // the cell's centre

  /// Distance from the cell's centre to the nearest obstacle, metres: to the nearest occupied
  /// cell's centre of the static layer, and to the very return of a seen one.
  double clearance(Cell c) const { return clearance_[index(c)]; }
  /// 0 (free, far from obstacles) .. kMaxInflated (inflated) .. kLethal: lethal where the
  /// clearance, less half a cell (the robot's centre may be anywhere in it), is robot_radius or less.
  uint8_t cost(Cell c) const;
  bool lethal(Cell c) const { return cost(c) >= kLethal; }
  /// Whether the robot could stand with its centre at p: inside the map and not lethal.
  bool freeAt(Vec2 p) const;
  /// Within two cells of a small obstacle of the static layer (at most small_obstacle_cells
  /// cells, 8-connected) and of no other: where returns near the robot refine the map.
  bool nearSmallObstacle(Cell c) const { return near_small_[index(c)] != 0; }

  /// Obstacle layer from one scan in the map frame: each beam clears the marks it passes (within
  /// clear_tolerance of the return that made them) from `sensor` towards `ends[i]` (up to
  /// raytrace_range), and marks its end when `is_hit[i]` (a
  /// return, not "nothing up to here") and it lies within obstacle_range. Returns off the
  /// static map's obstacles are what gets marked. Returns within robot_radius plus one cell of
  /// `robot` (its chassis, seen by the outermost beams) are never marked; marks within
  /// robot_radius are cleared, as costmap_2d clears the footprint (no wider: an obstacle the
  /// robot passes close by must keep its near edge).
  /// Returns whether the obstacle layer changed, and with it the clearances: they then run to
  /// every mark's latest return (a cell marked again, and nothing else, keeps its distances).
  bool updateFromScan(Vec2 sensor, Vec2 robot, const std::vector<Vec2>& ends, const std::vector<bool>& is_hit);
  /// The obstacle layer's marks off the static map's obstacles (those on them, near the robot,
  /// are not counted).
  int markedCells() const;

  struct Mark {
    Cell cell;
    Vec2 point;      // the latest return in the cell
    bool on_static;  // on one of the map's own (small) obstacles, near the robot
  };
  /// Every mark of the obstacle layer, in no particular order.
  std::vector<Mark> marks() const;

 private:
  size_t index(Cell c) const { return size_t(c.y) * size_t(map_.width) + size_t(c.x); }
  void mark(size_t k, uint8_t kind, Vec2 point);
  void unmark(size_t k);
  enum class Clearing { kNone, kSome, kAll };
  Clearing clearingDirections(Vec2 sensor);
  void clearAlong(Cell s, Vec2 sensor, Vec2 end, bool* changed);
  void recomputeClearance();

  Grid map_;
  CostmapConfig config_;
  std::vector<float> static_clearance_;  // from the static layer only, computed once
  std::vector<float> clearance_;         // static and obstacle layers
  std::vector<uint8_t> marked_;          // obstacle layer: 0 none, 1 a mark, 2 a mark on a static obstacle
  std::vector<Vec2> mark_point_;         // where the latest return in each marked cell was
  std::vector<size_t> marks_;            // every marked cell, and those unmarked since the last recompute
  std::vector<uint8_t> listed_;          //   (which it drops): whether a cell is in marks_
  std::vector<size_t> static_marks_;     // exactly the cells marked 2 (on static obstacles, near the robot)
  std::vector<uint8_t> near_small_;      // within two cells of a small static obstacle only
  // The recompute's own: per cell the squared distance to the nearest return whose reach covers
  // it (inf where none does); the cells whose mark or return changed since (pending_), and the
  // blocks of kBlock x kBlock cells their reach touches, which the next recompute redoes.
  static constexpr int kBlock = 16;
  std::vector<double> mark_d2_;
  std::vector<size_t> pending_;
  std::vector<uint8_t> is_pending_;
  int blocks_x_ = 0, blocks_y_ = 0;
  std::vector<uint8_t> block_dirty_;
  std::vector<size_t> dirty_blocks_;
  std::vector<double> column_d2_;  // scratch: one mark's squared distances along x
  // The directions from the sensor in which a beam can clear a mark (Clearing::kSome), as bins
  // of the pseudo-angle.
  std::vector<uint8_t> clearing_bins_;
};

/// A laser scan as beam end points in the map frame, for Costmap::updateFromScan.
class ScanBeams {
 public:
  /// From a scan, given the laser's pose in the map frame when it took it: a valid return
  /// (Scan::valid) is a hit; +inf (nothing in range) clears up to `clear_range`; NaN and -inf
  /// say nothing and are skipped. The bearings' cosines and sines are kept for the next scan.
  void set(const Pose2D& laser, const Scan& scan, double clear_range);
  const std::vector<Vec2>& ends() const { return ends_; }
  const std::vector<bool>& isHit() const { return is_hit_; }

 private:
  std::vector<Vec2> ends_;
  std::vector<bool> is_hit_;
  double angle_min_ = 0.0, angle_increment_ = 0.0;
  std::vector<Vec2> bearings_;  // (cos, sin) of each bearing of a scan with those angles
};

/// Exact Euclidean distance (in cells) from every cell to the nearest cell with `occupied`
/// set (Felzenszwalb-Huttenlocher), +inf-like large values where there is none.
std::vector<float> distanceTransform(const std::vector<uint8_t>& occupied, int width, int height);

}  // namespace assignment1::nav
