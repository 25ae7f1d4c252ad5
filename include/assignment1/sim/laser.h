// A planar scanning laser (default: Tiago's SICK TiM571) cast into a Scene.
#pragma once

#include <random>
#include <vector>

#include "assignment1/common/geometry.h"
#include "assignment1/common/scan.h"
#include "assignment1/sim/scene.h"

namespace assignment1::sim {

struct LaserConfig {
  int beams = 666;
  double angle_min = -1.9199;
  double angle_max = 1.9199;
  double range_min = 0.05;
  double range_max = 25.0;
  double rate = 10.0;      // scans per second
  double mount_x = 0.202;  // laser origin in base_link
  double mount_y = 0.0;
  double height = 0.095;          // beam plane above the floor
  double noise_stddev = 0.005;    // Gaussian range noise, metres
  bool sweep = true;              // a rotating mirror: each beam at its own time; false: all at
                                  //   once, as Gazebo's ray sensor casts them
  bool chassis_occlusion = true;  // the outermost beams see the robot's own body
  int chassis_beams = 20;         // how many beams at each end
  double chassis_radius = 0.27;   // the body they see: a circle around base_link
  // Or, when not empty, the body as segments in base_link (a, b, a, b, ...): every beam that
  // meets one sees it there, whatever chassis_beams says (tiagoChassis()).
  std::vector<Vec2> chassis_segments;

  double angleIncrement() const { return (angle_max - angle_min) / (beams - 1); }
  /// A rotating mirror sweeps 2*pi per scan period; the field of view takes this long.
  double sweepDuration() const { return sweep ? (angle_max - angle_min) / (2.0 * kPi) / rate : 0.0; }
  double timeIncrement() const { return sweepDuration() / (beams - 1); }
};

/// TIAGo's base (PMB2) where its laser's outermost beams meet it, in base_link: the groove in
/// each flank of the front wedge, from a cut of pmb2_description's base.stl at the laser plane
/// (faces towards the laser only, as a renderer culls). Beams 0-18 and 647-665 of the TiM571
/// see it, 0.107-0.125 m from the laser (doc/simulator.md, "Laser").
std::vector<Vec2> tiagoChassis();

/// Returns an empty string when the configuration is usable, or the reason it is not.
std::string validate(const LaserConfig& c);

class Laser {
 public:
  explicit Laser(const LaserConfig& config);
  const LaserConfig& config() const { return config_; }

  /// One scan while base_link moves from `start` to `end` (map frame) during the sweep:
  /// beam i is cast from the pose interpolated at its own time, as a rotating laser does.
  /// REP 117: +inf for no return within range_max, -inf for a return under range_min.
  /// `rng` may be null for a noise-free scan. Fills all of `out` but its stamp: the laser
  /// keeps no clock.
  void scan(const Scene& scene, const Pose2D& start, const Pose2D& end, std::mt19937* rng, Scan* out) const;

  /// The scan a laser sees from a standing robot at `pose` (stamp 0).
  Scan scanAt(const Scene& scene, const Pose2D& pose, std::mt19937* rng = nullptr) const {
    Scan s;
    scan(scene, pose, pose, rng, &s);
    return s;
  }

 private:
  LaserConfig config_;
  std::vector<Vec2> local_directions_;  // each beam's direction in the laser frame
  std::vector<double> max_ranges_;      // range_max, or the chassis' rim for occluded beams
};

}  // namespace assignment1::sim
