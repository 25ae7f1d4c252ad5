// The laser-driven PD control law that takes the robot through the corridor (report, 1.4),
// and the end-of-corridor detector.
#pragma once

#include <string>

#include "assignment1/common/scan.h"

namespace assignment1::mission {

struct CorridorLawConfig {
  enum class Mode { kReport, kCentering };
  Mode mode = Mode::kCentering;
  double linear_velocity = 0.1;  // m/s, constant (report: 0.1)
  double kp = 1.0;               // report: 1
  double kd = 0.66;              // report: 0.66
  int ignored_beams = 20;        // at each end of the scan (the chassis)
  double collision_x = 0.7;      // m: a point with |x| below this and
  double collision_y = 0.2;      // m: |y| below this is on the collision path
  double avoidance_gain = 1.0;   // rad/s * m: a collision point turns by gain / distance
  // centering mode
  double centering_gain = 0.8;        // rad/s at a wall (offset from the middle / half-width = 1)
  double centering_max_width = 2.0;   // m: side walls nearer than this in sum: a corridor's
  double path_length = 1.2;           // m: the goal's bearing must be free straight ahead this far
  double path_half_width = 0.3;       // m:   for the robot's disc (its radius and a margin)
  double laser_offset = 0.202;        // m: the laser ahead of the robot's centre (base_link)
  double heading_gain = 1.0;          // rad/s per rad of the goal angle
  double side_sector_min = 1.0;       // rad: the side walls are looked for between these
  double side_sector_max = 1.8;       //   bearings (either side; the chassis beams begin past 1.8)
  double max_goal_angle = 0.6;        // rad: the goal angle is clipped to this in centering mode
  double max_angular_velocity = 1.0;  // rad/s, in centering mode
};

/// The mode's name in parameters, messages and pictures: "centering" or "report".
const char* modeName(CorridorLawConfig::Mode mode);
/// The mode called `name`; false (and `mode` untouched) when no mode is called so.
bool parseMode(const std::string& name, CorridorLawConfig::Mode* mode);

/// What the law computed on one scan, with its terms, so tests, logs and the server's
/// `~corridor_law_terms` topic can show why the robot turned. They add up as
///   error = heading + centering + z_rot_clockwise + z_rot_counterclockwise,
///   proportional = kp error, derivative = -kd (error - prev_error),
///   angular = proportional + derivative (centering mode: limited to max_angular_velocity).
struct CorridorCommand {
  double linear = 0.0, angular = 0.0;
  double goal_angle = 0.0;  // rad, the goal's bearing (report: the farthest reading's)
  bool goal_clear = false;  // centering mode: the goal's path is clear
  double heading = 0.0;     // the goal's part of the error: report goal_angle; centering
                            //   heading_gain x goal_angle clipped to max_goal_angle
  double centering = 0.0;   // centering mode, between walls: centering_gain x the offset
  double z_rot_clockwise = 0.0, z_rot_counterclockwise = 0.0;
  double error = 0.0;
  double prev_error = 0.0;  // what the derivative is taken against
  double proportional = 0.0, derivative = 0.0;
  bool saturated = false;          // centering mode: angular was limited to max_angular_velocity
  double left = 0.0, right = 0.0;  // lateral distances to the side walls (centering mode)
  bool valid = false;              // false: the scan had no usable return (the robot stops)
};

class CorridorLaw {
 public:
  explicit CorridorLaw(const CorridorLawConfig& config) : config_(config) {}
  /// One scan in, one command out; keeps the previous error for the derivative term.
  CorridorCommand update(const Scan& scan);
  void reset() {
    prev_error_ = 0.0;
    restart_derivative_ = false;
  }
  /// New gains and terms, from the next scan on (live tuning). The previous error is kept, so
  /// a new kp, kd, speed or limit changes the command by exactly what the law says. A change
  /// that redefines the error itself (a mode, gain or threshold of its terms) would make the
  /// derivative kick by kd times the jump in the error's definition, so the next scan takes its
  /// derivative against its own error (0) and the one after against that: a bumpless restart.
  void setConfig(const CorridorLawConfig& config);
  const CorridorLawConfig& config() const { return config_; }

 private:
  CorridorCommand report(const Scan& scan);
  CorridorCommand centering(const Scan& scan);

  CorridorLawConfig config_;
  double prev_error_ = 0.0;          // as in the report: zero before the first scan
  bool restart_derivative_ = false;  // the error was redefined: no derivative at the next scan
};

/// Lateral distance to the nearest return on each side, within the side sectors:
/// left = min r sin(b) over b in [min, max], right the same mirrored; +inf when none.
void sideDistances(const Scan& scan, int ignored_beams, double sector_min, double sector_max, double* left,
                   double* right);

struct CorridorEndConfig {
  double max_width = 2.0;    // m: the side walls nearer than this in sum: in a corridor
  double far = 1.0;          // m: both farther than this (or gone) after being in it: the end; at
                             //   least max_width / 2, so that no pose in a corridor looks like its end
  double exit_width = 2.5;   // m: or the two sides farther than this in sum for exit_wide_scans:
                             //   a robot turned towards one side at the mouth keeps the corner of
                             //   the entry wall in view on the other
  int enter_scans = 30;      // scans in a row between two walls: in the corridor (3 s at 0.1 m/s,
                             //   longer than a doorway's posts take to pass)
  int exit_scans = 3;        // scans in a row with both far after that: the end
  int exit_wide_scans = 15;  // scans in a row wider than exit_width after that: the end too
                             //   (1.5 s at 0.1 m/s: an angled robot measures a wide corridor's
                             //   mouth that wide up to 10 cm before its end)
  int ignored_beams = 20;
  double side_sector_min = 1.0;
  double side_sector_max = 1.8;
};

/// Detects the end of the corridor from the laser alone: the side walls were those of a
/// corridor (together nearer than max_width, whatever the robot's offset) for a few scans,
/// and then both are far (or gone) for a few scans.
class CorridorEndDetector {
 public:
  explicit CorridorEndDetector(const CorridorEndConfig& config) : config_(config) {}
  /// True once the end has been reached (and stays true).
  bool update(const Scan& scan);

 private:
  CorridorEndConfig config_;
  int near_count_ = 0, far_count_ = 0, wide_count_ = 0;
  bool in_corridor_ = false, done_ = false;
};

}  // namespace assignment1::mission
