#include "assignment1/nav/path_tracker.h"

#include <algorithm>
#include <cmath>

namespace assignment1::nav {

void PathTracker::setPath(std::vector<Vec2> path, double goal_yaw) {
  // Keep going if this is a replan of the same goal: only the path changes.
  const bool same_goal = !path_.empty() && !path.empty() && norm(path.back() - path_.back()) < 1e-6 &&
                         std::abs(normalizeAngle(goal_yaw - goal_yaw_)) < 1e-6;
  path_ = std::move(path);
  goal_yaw_ = goal_yaw;
  progress_ = 0;
  if (!same_goal) phase_ = Phase::kFollowing;
}

double PathTracker::remainingDistance(const Pose2D& pose) const {
  if (path_.empty()) return 0.0;
  double d = norm(path_[std::min(progress_, path_.size() - 1)] - pose.position());
  for (size_t i = progress_ + 1; i < path_.size(); ++i) d += norm(path_[i] - path_[i - 1]);
  return d;
}

Twist PathTracker::limit(Twist wanted, double dt) const {
  auto approach = [](double target, double current, double step) {
    return current + std::clamp(target - current, -step, step);
  };
  wanted.v = std::clamp(wanted.v, 0.0, config_.max_vel_x);
  wanted.w = std::clamp(wanted.w, -config_.max_vel_theta, config_.max_vel_theta);
  return {approach(wanted.v, last_.v, config_.acc_lim_x * dt), approach(wanted.w, last_.w, config_.acc_lim_theta * dt)};
}

Twist PathTracker::propose(const Pose2D& pose, const Twist& measured, double dt, double lookahead) {
  const TrackerConfig& c = config_;
  if (!(lookahead > 0.0)) lookahead = c.lookahead;
  if (path_.empty()) return limit({}, dt);
  const Vec2 goal = path_.back();
  const double to_goal = norm(goal - pose.position());

  // Once inside the position tolerance, only the heading is left (as move_base's
  // latch_xy_goal_tolerance), unless the robot drifts well out again.
  if (phase_ == Phase::kFollowing && to_goal <= c.xy_goal_tolerance) phase_ = Phase::kTurning;
  if (phase_ != Phase::kFollowing && to_goal > 2.0 * c.xy_goal_tolerance) phase_ = Phase::kFollowing;

  if (phase_ != Phase::kFollowing) {
    const double err = normalizeAngle(goal_yaw_ - pose.yaw);
    const bool stopped = std::abs(measured.v) < c.stopped_vel_x && std::abs(measured.w) < c.stopped_vel_theta;
    if (std::abs(err) <= c.yaw_goal_tolerance) {
      phase_ = stopped ? Phase::kReached : Phase::kTurning;
      return limit({}, dt);
    }
    phase_ = Phase::kTurning;
    // The fastest turn that can still stop at the goal heading, never slower than the minimum.
    const double speed = std::max(
        c.min_in_place_vel_theta,
        std::min({c.max_vel_theta, std::sqrt(2.0 * c.acc_lim_theta * std::abs(err)) * 0.8, 2.0 * std::abs(err)}));
    return limit({0.0, std::copysign(speed, err)}, dt);
  }

  double dist = 0.0;
  const double alpha = carrotBearing(pose, lookahead, &dist);
  if (std::abs(alpha) > c.rotate_in_place_angle) return limit({0.0, std::copysign(c.max_vel_theta, alpha)}, dt);

  const double remaining = remainingDistance(pose);
  double v = c.max_vel_x * std::min(1.0, remaining / c.slowdown_distance) * std::cos(alpha);
  // Never faster than can stop at the goal.
  v = std::min(v, std::sqrt(2.0 * c.acc_lim_x * std::max(0.0, remaining)));
  v = std::max(v, c.min_vel_x);
  double w = 2.0 * v * std::sin(alpha) / dist;  // pure pursuit curvature times speed
  if (std::abs(w) > c.max_vel_theta) {          // keep the curvature, slow down instead
    v *= c.max_vel_theta / std::abs(w);
    w = std::copysign(c.max_vel_theta, w);
  }
  return limit({v, w}, dt);
}

double PathTracker::carrotBearing(const Pose2D& pose, double lookahead, double* dist) {
  // Advance along the path to the point closest to the robot (never backwards).
  double best = norm(path_[progress_] - pose.position());
  for (size_t i = progress_ + 1; i < path_.size(); ++i) {
    const double d = norm(path_[i] - pose.position());
    if (d < best) best = d, progress_ = i;
    if (d > best + 2.0 * config_.lookahead) break;
  }
  // The carrot: the first point at least `lookahead` away, or the goal.
  Vec2 carrot = path_.back();
  for (size_t i = progress_; i < path_.size(); ++i)
    if (norm(path_[i] - pose.position()) >= lookahead) {
      carrot = path_[i];
      break;
    }
  const Vec2 local = pose.inverse().transform(carrot);
  *dist = std::max(norm(local), 1e-6);
  return std::atan2(local.y, local.x);
}

Twist PathTracker::proposeTurn(const Pose2D& pose, double dt, double lookahead) {
  if (path_.empty() || phase_ != Phase::kFollowing) return limit({}, dt);
  double dist = 0.0;
  const double alpha = carrotBearing(pose, lookahead, &dist);
  if (std::abs(alpha) < config_.yaw_goal_tolerance) return limit({}, dt);
  const double speed = std::clamp(2.0 * std::abs(alpha), config_.min_in_place_vel_theta, config_.max_vel_theta);
  return limit({0.0, std::copysign(speed, alpha)}, dt);
}

bool trajectoryIsFree(const Costmap& m, const Pose2D& pose, const Twist& cmd, double horizon, double step) {
  // A robot that already stands too close (after a replan or a push) may still move away:
  // a pose is refused only when it is lethal and no clearer than where the robot starts.
  Cell c;
  const double start_clearance = m.toCell(pose.position(), &c) ? m.clearance(c) : 0.0;
  Pose2D p = pose;
  for (double t = step; t <= horizon + 1e-9; t += step) {
    const double th = p.yaw + 0.5 * cmd.w * step;
    p = {p.x + cmd.v * step * std::cos(th), p.y + cmd.v * step * std::sin(th), p.yaw + cmd.w * step};
    if (!m.toCell(p.position(), &c)) return false;
    if (m.lethal(c) && m.clearance(c) < start_clearance - 1e-6) return false;
  }
  return true;
}

bool pathIsFree(const Costmap& m, const std::vector<Vec2>& path, size_t from, double length) {
  double travelled = 0.0;
  for (size_t i = from; i < path.size(); ++i) {
    if (i > from) travelled += norm(path[i] - path[i - 1]);
    if (travelled > length) break;
    if (!m.freeAt(path[i])) return false;
  }
  return true;
}

}  // namespace assignment1::nav
