#include "assignment1/sim/simulation.h"

#include <cmath>
#include <cstdio>

namespace assignment1::sim {

std::string validate(const SimulationConfig& c) {
  if (!(c.step > 0.0)) return "step must be > 0";
  if (!(c.robot_radius > 0.0)) return "robot_radius must be > 0";
  if (!(c.cmd_timeout > 0.0)) return "cmd_timeout must be > 0";
  if (!(c.contact_skin >= 0.0)) return "contact_skin must be >= 0";
  if (!(c.contact_clearance > c.contact_skin)) return "contact_clearance must be > contact_skin";
  if (std::string why = validate(c.limits); !why.empty()) return why;
  return validate(c.laser);
}

namespace {
Pose2D lerp(const Pose2D& a, const Pose2D& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), normalizeAngle(a.yaw + s * normalizeAngle(b.yaw - a.yaw))};
}
}  // namespace

Simulation::Simulation(World world, const SimulationConfig& config)
    : world_(std::move(world)), config_(config), laser_(config.laser), rng_(config.seed) {
  if (std::string why = validate(config_); !why.empty()) throw WorldError("simulation: " + why);
  scene_ = std::make_unique<Scene>(world_);
  if (std::string why = poseProblem(world_.start); !why.empty())
    throw WorldError(world_.source + ": robot.start: " + why);
  pose_ = world_.start;
  scan_period_steps_ = std::max<int64_t>(1, std::llround(1.0 / (config_.laser.rate * config_.step)));
  const double sweep = config_.laser.sweepDuration() / config_.step;
  sweep_steps_ = std::max<int64_t>(1, int64_t(std::ceil(sweep - 1e-9)));
  sweep_fraction_last_step_ = sweep - double(sweep_steps_ - 1);
}

std::string Simulation::poseProblem(const Pose2D& p) const {
  if (!isFinite(p)) return "the pose is not a finite number";
  const std::string hit = scene_->discOverlap(p.position(), config_.robot_radius);
  if (hit.empty()) return "";
  char text[160];
  std::snprintf(text, sizeof text, "a robot of radius %.2f m at (%.3f, %.3f) overlaps ", config_.robot_radius, p.x,
                p.y);
  return text + hit;
}

void Simulation::command(const Twist& cmd) {
  command_ = cmd;
  command_step_ = steps_;
}

bool Simulation::commandFresh() const {
  return command_step_ >= 0 && double(steps_ - command_step_) * config_.step <= config_.cmd_timeout;
}

bool Simulation::atRest() const {
  const bool still = twist_.v == 0.0 && twist_.w == 0.0;
  return still && (!commandFresh() || (command_.v == 0.0 && command_.w == 0.0));
}

Twist Simulation::odomTwist() const {
  return {twist_.v * (1.0 + config_.odom_scale_error_linear), twist_.w * (1.0 + config_.odom_scale_error_angular)};
}

StepEvents Simulation::step() {
  StepEvents ev;
  const double dt = config_.step;
  twist_ = applyLimits(commandFresh() ? command_ : Twist{}, twist_, config_.limits, dt);

  const Pose2D before = pose_;
  const Pose2D wanted = integrate(pose_, twist_, dt);
  const SweepResult sweep = scene_->sweepDisc(pose_.position(), wanted.position(), config_.robot_radius);
  if (sweep.fraction >= 1.0) {
    pose_ = wanted;
    // A contact ends once the robot has backed off by the clearance, not when it merely
    // creeps forward inside the skin again: pushing on keeps it one collision.
    if (in_contact_)
      in_contact_ = !scene_->discOverlap(pose_.position(), config_.robot_radius + config_.contact_clearance).empty();
  } else {
    // Stop at contact, a skin's width short of it; the robot's own push is lost.
    const Vec2 d = wanted.position() - pose_.position();
    const double len = norm(d);
    const double s = len > 0.0 ? std::max(0.0, sweep.fraction * len - config_.contact_skin) / len : 0.0;
    pose_ = lerp(pose_, wanted, s);
    twist_ = {};
    if (!in_contact_) {
      in_contact_ = true;
      ++collisions_;
      ev.collision = sweep.obstacle;
    }
  }
  // Odometry sees the same motion in the robot's frame, scaled by its drift.
  const Pose2D delta = before.inverse().compose(pose_);
  const double kl = 1.0 + config_.odom_scale_error_linear, ka = 1.0 + config_.odom_scale_error_angular;
  odom_ = odom_.compose({delta.x * kl, delta.y * kl, delta.yaw * ka});

  ++steps_;
  // Laser: a sweep starts every scan period and ends sweepDuration() later.
  if (sweep_start_step_ < 0 && steps_ % scan_period_steps_ == 0) {
    sweep_start_step_ = steps_;
    sweep_start_ = pose_;
  }
  if (sweep_start_step_ >= 0 && steps_ - sweep_start_step_ == sweep_steps_) {
    const Pose2D end = lerp(before, pose_, sweep_fraction_last_step_);
    // The noise of a sweep is a function of the seed and of its start time alone, not of how
    // many scans came before (a teleport drops the sweep under way): the same run gives the
    // same scans however it got there.
    const uint64_t start = uint64_t(sweep_start_step_);
    std::seed_seq seed{config_.seed, uint32_t(start), uint32_t(start >> 32)};
    rng_.seed(seed);
    laser_.scan(*scene_, sweep_start_, end, &rng_, &scan_);
    scan_.stamp = double(sweep_start_step_) * dt;
    sweep_start_step_ = -1;
    ev.scan_ready = true;
  }
  return ev;
}

std::string Simulation::teleport(const Pose2D& p) {
  if (std::string why = poseProblem(p); !why.empty()) return why;
  pose_ = {p.x, p.y, normalizeAngle(p.yaw)};
  twist_ = command_ = {};
  command_step_ = -1;
  in_contact_ = false;
  sweep_start_step_ = -1;  // a sweep never spans a jump
  return "";
}

}  // namespace assignment1::sim
