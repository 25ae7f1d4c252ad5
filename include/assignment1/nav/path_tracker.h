// Local control: pure pursuit along the global plan, then an in-place turn to the goal yaw,
// under velocity and acceleration limits; and a check that a command's arc stays clear.
#pragma once

#include <vector>

#include "assignment1/common/geometry.h"
#include "assignment1/common/twist.h"
#include "assignment1/nav/costmap.h"

namespace assignment1::nav {

struct TrackerConfig {
  double max_vel_x = 0.55;              // m/s
  double min_vel_x = 0.05;              // m/s, slowest forward speed while following
  double max_vel_theta = 1.0;           // rad/s
  double min_in_place_vel_theta = 0.2;  // rad/s, so the final turn does not stall
  double acc_lim_x = 1.0;               // m/s^2
  double acc_lim_theta = 2.0;           // rad/s^2
  double lookahead = 0.4;               // m, pure pursuit carrot distance
  double rotate_in_place_angle = 0.8;   // rad: turn on the spot when the carrot is further off
  double slowdown_distance = 0.6;       // m: slow down within this distance of the goal
  double xy_goal_tolerance = 0.10;      // m
  double yaw_goal_tolerance = 0.05;     // rad
  double stopped_vel_x = 0.01;          // m/s: below this (and the next) the robot counts as stopped
  double stopped_vel_theta = 0.02;      // rad/s
};

class PathTracker {
 public:
  enum class Phase { kFollowing, kTurning, kReached };

  explicit PathTracker(const TrackerConfig& config) : config_(config) {}

  void setPath(std::vector<Vec2> path, double goal_yaw);
  const std::vector<Vec2>& path() const { return path_; }

  /// One control period of length dt: the command, given the pose and the measured twist.
  Twist update(const Pose2D& pose, const Twist& measured, double dt) { return commit(propose(pose, measured, dt)); }
  /// The command update() would give with the carrot `lookahead` metres away (<= 0: the
  /// configured one), within the acceleration limits, without making it the last command:
  /// the navigator tries nearer carrots when the arc to the far one is blocked.
  Twist propose(const Pose2D& pose, const Twist& measured, double dt, double lookahead = 0.0);
  /// A turn on the spot towards the carrot `lookahead` metres away (none once facing it).
  Twist proposeTurn(const Pose2D& pose, double dt, double lookahead);
  /// Makes `cmd` the command sent (the acceleration limits start from it); returns it.
  Twist commit(const Twist& cmd) { return last_ = cmd; }
  Phase phase() const { return phase_; }
  size_t progress() const { return progress_; }
  /// Remaining length along the path from the robot's closest point.
  double remainingDistance(const Pose2D& pose) const;
  void stop() { last_ = {}; }

 private:
  Twist limit(Twist wanted, double dt) const;
  /// Moves progress() to the path point nearest the robot; the carrot's bearing from the
  /// robot (rad) and its distance.
  double carrotBearing(const Pose2D& pose, double lookahead, double* dist);

  TrackerConfig config_;
  std::vector<Vec2> path_;
  double goal_yaw_ = 0.0;
  size_t progress_ = 0;  // index of the path point the robot is closest to
  Phase phase_ = Phase::kFollowing;
  Twist last_;  // last command, for the acceleration limits
};

/// Whether driving `cmd` from `pose` for `horizon` seconds keeps the robot's centre off lethal
/// cells (checked every `step` seconds); moving away from an obstacle it is already too close
/// to is allowed.
bool trajectoryIsFree(const Costmap& costmap, const Pose2D& pose, const Twist& cmd, double horizon, double step);

/// Whether the path, from index `from` on and up to `length` metres ahead, is clear.
bool pathIsFree(const Costmap& costmap, const std::vector<Vec2>& path, size_t from, double length);

}  // namespace assignment1::nav
