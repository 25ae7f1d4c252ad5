// A deterministic generator of worlds of the mission's family: a start room around the robot, a
// corridor (straight or with bends) and a main room with tables and furniture, plus a Pose_B
// from which the robot can see at least three tables. Every world is checked before it is
// returned (doc/worlds.md, "World generator"); a candidate that fails a check is re-drawn from
// the same random stream, so a seed always gives the same world. No ROS in here.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "assignment1/common/geometry.h"
#include "assignment1/sim/laser.h"
#include "assignment1/sim/scene.h"
#include "assignment1/sim/world.h"

namespace assignment1::worldgen {

/// A closed interval [min, max] to draw from.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

/// Every range of the family; the defaults are the family the mission is meant for.
/// Lengths in metres, angles in radians.
struct GeneratorParams {
  // Start room around the origin (wall centre lines); the robot starts at the origin facing +x.
  Range start_room_front{0.75, 1.0};  // x of the front wall, the one with the doorway
  Range start_room_back{0.75, 1.3};   // distance of the back wall behind the origin
  Range start_room_side{1.2, 2.0};    // distance of each side wall from the origin

  // Corridor: clear width between the wall faces, length along its axis from the start room's
  // front wall to the main room's entry wall, and up to max_bends bends.
  Range corridor_width{0.9, 1.6};
  Range corridor_length{3.0, 12.0};
  int max_bends = 2;
  double min_bend = 3.0 * kPi / 180.0;   // each bend's size is drawn from [min_bend, max_bend],
  double max_bend = 15.0 * kPi / 180.0;  //   to the left or the right
  double min_segment_length = 1.0;       // a straight piece between bends is at least this long

  // Main room, in its own frame: u along the corridor's last heading from the entry wall,
  // v to the left. Depth along u; each side wall's centre line lies this far beyond the
  // corridor's wall faces (so the corridor ends in an opening the laser sees on both sides).
  Range room_depth{5.0, 9.0};
  Range room_side_beyond_corridor{1.3, 4.5};
  double entry_keepout_depth = 2.0;  // nothing stands within this depth in front of the
  double entry_keepout_side = 1.2;   // corridor's mouth, nor this far beside its walls

  // Tables: cylinders, not on /map (in_map false) as in the reference world.
  int min_tables = 4;
  int max_tables = 7;
  Range table_radius{0.10, 0.40};
  double table_wall_gap = 0.15;    // surface to the face of any wall or furniture
  double table_table_gap = 0.30;   // surface to surface
  double near_probability = 0.35;  // share of tables placed deliberately near the limit
  double near_band = 0.05;         // "near": within this much of the limit

  // Furniture (each kind at least min): tall shelves against walls, boxes, desks (only their
  // four legs are obstacles: the laser plane passes under the top) and partitions (walls with
  // at least one free end).
  int min_shelves = 1, max_shelves = 3;
  int min_boxes = 1, max_boxes = 2;
  int min_desks = 1, max_desks = 1;
  int min_partitions = 1, max_partitions = 2;
  Range partition_length{1.2, 3.0};
  double furniture_gap = 0.6;  // between pieces of furniture; boxes and desks to walls
  double passage_gap = 0.9;    // a partition's free ends to every other wall

  // The robot and the checks.
  double robot_radius = 0.27;                 // move_base_lite's robot_radius
  double start_box_xy = 0.3;                  // every start within this of the start in x and y
  double start_box_yaw = 20.0 * kPi / 180.0;  //   and this in yaw must be collision-free (the
                                              //   robot is a disc: its yaw cannot change that)
  double pose_b_clearance = 0.15;             // Pose_B: the robot's disc this far from everything
  double route_margin = 0.05;                 // Pose_B is reachable for a disc this much wider
                                              //   than the robot: a gap that leaves the robot
                                              //   less is one a 5 cm costmap cannot tell from a
                                              //   wall, and must not be the only way
  int min_tables_in_view = 3;
  int min_beams_on_table = 8;        // a table is in clear view when this many beams hit it,
  double view_range = 4.0;           //   every one of those hits is within this range,
  double clear_view_fraction = 0.9;  //   and nothing nearer hides it: this share at least of the
                                     //   beams that would end on it alone do
  double map_resolution = 0.05;      // the rasterised map the reachability check plans on
  double map_margin = 0.5;
  sim::LaserConfig laser;  // config/simulator.yaml's laser; noise is never used

  int max_attempts = 200;  // layouts drawn before giving up
  int pose_b_tries = 60;   // Pose_B candidates per layout
};

/// One table as generated, with its measured clearances.
struct Table {
  Vec2 center;
  double radius = 0.0;
  double wall_gap = 0.0;   // surface to the nearest non-table obstacle's face
  double table_gap = 0.0;  // surface to the nearest other table's surface
  int beams = 0;           // beams from Pose_B's laser that end on it
  int beams_alone = 0;     // beams that would end on it were nothing else in the way
  double farthest_hit = 0.0;
  bool in_view = false;  // beams >= min_beams_on_table, farthest_hit <= view_range, and
                         //   beams >= clear_view_fraction * beams_alone
};

struct GeneratedWorld {
  std::uint64_t seed = 0;
  int attempts = 0;                 // layouts drawn, the accepted one included
  std::string yaml;                 // the world file
  sim::World world;                 // parsed back from yaml (so the checks saw what the file says)
  Pose2D pose_b;                    // also world.pose_b
  double corridor_width = 0.0;      // clear, face to face
  double corridor_length = 0.0;     // along the axis
  std::vector<double> bends;        // radians, + to the left; one per bend
  std::vector<Vec2> corridor_axis;  // the axis' corners, start room front wall to main room entry
  std::vector<std::string> corridor_left, corridor_right;  // labels of the corridor's wall segments
  std::vector<std::string> partition_labels;               // the walls with free ends
  Pose2D main_room;                           // the main room's frame: entry wall centre, corridor's last heading
  double room_depth = 0.0, room_width = 0.0;  // centre lines
  double room_left = 0.0, room_right = 0.0;   // the side walls' centre lines, v = +left and v = -right
  std::vector<Table> tables;                  // in the order of the file's cylinders
  int tables_in_view = 0;
  int shelves = 0, boxes = 0, desks = 0, partitions = 0;
  std::vector<Vec2> path;  // the A* path from the start to Pose_B that proved it reachable

  /// One line: the corridor, the room, the tables, what Pose_B sees.
  std::string summary() const;
};

/// The world of `seed`: the same seed gives a byte-identical `yaml` on every platform (the
/// numbers come from std::mt19937_64's raw outputs, which the standard fixes, and are written
/// rounded to a millimetre). Throws std::invalid_argument for unusable params and
/// std::runtime_error when max_attempts layouts all fail a check (the message says which).
GeneratedWorld generateWorld(std::uint64_t seed, const GeneratorParams& params = {});

/// What the laser at `base` sees of each cylinder of `world` (noise-free, the package's own
/// laser model): one entry per cylinder, in the world's order (beams, farthest_hit, in_view).
std::vector<Table> tablesInView(const sim::World& world, const sim::Scene& scene, const Pose2D& base,
                                const GeneratorParams& params = {});

/// "" when a disc of the robot's radius is free of every obstacle (tables too) at every start
/// within the start box around world.start, or the reason it is not.
std::string checkStartBox(const sim::World& world, const GeneratorParams& params = {});

/// Signed distance between two footprints' boundaries (negative: they overlap; exact for
/// circles and for non-overlapping rectangles).
double gap(const sim::Footprint& a, const sim::Footprint& b);

/// Writes a number rounded to `decimals` places, without locale and without "-0".
std::string formatFixed(double value, int decimals);

}  // namespace assignment1::worldgen
