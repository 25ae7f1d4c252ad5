// The simulated robot in its world: kinematics, contact, odometry and laser timing, stepped
// at a fixed rate. Time is counted in steps, so it never drifts.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "assignment1/common/scan.h"
#include "assignment1/common/twist.h"
#include "assignment1/sim/laser.h"
#include "assignment1/sim/scene.h"
#include "assignment1/sim/unicycle.h"
#include "assignment1/sim/world.h"

namespace assignment1::sim {

struct SimulationConfig {
  double step = 0.01;                     // physics step, s
  double robot_radius = 0.27;             // the base's disc
  double cmd_timeout = 0.5;               // no command for this long: stop (sim time)
  double contact_skin = 0.001;            // gap left at contact, so the next sweep starts free
  double contact_clearance = 0.01;        // a contact ends when the robot is this far from everything
  double odom_scale_error_linear = 0.0;   // odometry drift: relative error of distance
  double odom_scale_error_angular = 0.0;  // and of rotation
  unsigned seed = 1;                      // laser noise: each sweep's is drawn from (seed, its start time)
  UnicycleLimits limits;
  LaserConfig laser;
};

std::string validate(const SimulationConfig& c);

/// What one step brought: a new collision (its obstacle), a finished scan.
struct StepEvents {
  std::string collision;  // non-empty on the step a contact begins
  bool scan_ready = false;
};

class Simulation {
 public:
  /// Throws WorldError when the configuration is unusable or the start pose touches an obstacle.
  Simulation(World world, const SimulationConfig& config);

  /// The velocity asked for from now on (the watchdog stops it after cmd_timeout).
  void command(const Twist& cmd);
  StepEvents step();

  /// Moves the robot to `pose` at rest; returns "" or the reason it refused.
  std::string teleport(const Pose2D& pose);
  void reset() { teleport(world_.start); }

  double time() const { return double(steps_) * config_.step; }
  const Pose2D& pose() const { return pose_; }   // ground truth, map frame
  const Twist& twist() const { return twist_; }  // actual, base frame
  /// The base stands and no fresh command will move it: the world changes no more by itself.
  bool atRest() const;
  const Pose2D& odomPose() const { return odom_; }  // odom frame
  Twist odomTwist() const;
  uint32_t collisions() const { return collisions_; }
  const Scan& lastScan() const { return scan_; }  // the latest sweep, stamped at its first beam
  const World& world() const { return world_; }
  const Scene& scene() const { return *scene_; }
  const Laser& laser() const { return laser_; }
  const SimulationConfig& config() const { return config_; }

  /// Why a disc at `pose` cannot stand there ("" when it can).
  std::string poseProblem(const Pose2D& pose) const;

 private:
  void moveTo(const Pose2D& next);
  bool commandFresh() const;  // the last command is younger than cmd_timeout

  World world_;
  SimulationConfig config_;
  std::unique_ptr<Scene> scene_;
  Laser laser_;
  std::mt19937 rng_;  // reseeded for each sweep

  int64_t steps_ = 0;
  Pose2D pose_, odom_;
  Twist twist_, command_;
  int64_t command_step_ = -1;  // when the last command came; -1: none yet
  bool in_contact_ = false;
  uint32_t collisions_ = 0;

  int64_t scan_period_steps_ = 1, sweep_steps_ = 1;
  double sweep_fraction_last_step_ = 1.0;  // where the sweep ends inside its last step
  Pose2D sweep_start_;
  int64_t sweep_start_step_ = -1;  // -1: no sweep under way
  Scan scan_;
};

}  // namespace assignment1::sim
