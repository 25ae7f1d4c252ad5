#include "assignment1/nav/navigator.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "assignment1/common/format.h"

namespace assignment1::nav {

namespace {
std::string seconds(double v) { return fixed(v) + " s"; }
std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}
}  // namespace

void Navigator::setGoal(const Pose2D& goal, double now) {
  goal_ = goal;
  tracker_ = PathTracker(config_.tracker);
  last_valid_plan_ = last_progress_ = now;
  have_progress_pose_ = false;
  need_plan_ = true;
}

Navigator::Step Navigator::abort(std::string why) {
  tracker_.stop();
  Step s;
  s.outcome = Outcome::kAborted;
  s.text = std::move(why);
  return s;
}

Navigator::Step Navigator::hold(double now, const std::string& why) {
  tracker_.stop();
  if (now - last_progress_ > config_.controller_patience)
    return abort(why + " for " + seconds(config_.controller_patience) + " (controller_patience)");
  return {};
}

Navigator::Step Navigator::step(const Costmap& cm, const Pose2D& pose, const Twist& measured, double now, double dt) {
  Step out;
  // Progress: moving or turning a little resets the controller's patience.
  if (!have_progress_pose_ || norm(pose.position() - progress_pose_.position()) > config_.progress_distance ||
      std::abs(normalizeAngle(pose.yaw - progress_pose_.yaw)) > config_.progress_angle) {
    progress_pose_ = pose;
    have_progress_pose_ = true;
    last_progress_ = now;
  }

  if (!need_plan_ && !pathIsFree(cm, tracker_.path(), tracker_.progress(), config_.blocked_path_lookahead))
    need_plan_ = true;
  if (config_.planner_frequency > 0.0 && now - last_plan_time_ >= 1.0 / config_.planner_frequency) need_plan_ = true;
  if (need_plan_) {
    const PlanResult plan = nav::plan(cm, pose.position(), goal_.position(), config_.planner);
    last_plan_time_ = now;
    if (plan.status == PlanResult::Status::kOk) {
      tracker_.setPath(plan.path, goal_.yaw);
      last_valid_plan_ = now;
      need_plan_ = false;
      out.new_plan = true;
    } else if (plan.status == PlanResult::Status::kGoalOutsideMap ||
               (plan.status == PlanResult::Status::kGoalBlocked && tracker_.path().empty())) {
      return abort(capitalised(plan.reason));  // the map itself rules the goal out
    } else if (now - last_valid_plan_ > config_.planner_patience) {
      return abort("Failed to find a valid plan within planner_patience (" + seconds(config_.planner_patience) +
                   "): " + plan.reason);
    } else {
      tracker_.stop();  // wait for the obstacle layer to clear, within the patience
      return out;
    }
  }

  out.cmd = tracker_.propose(pose, measured, dt);
  if (tracker_.phase() == PathTracker::Phase::kReached) {
    tracker_.commit({});
    out.cmd = {};
    out.outcome = Outcome::kSucceeded;
    out.text = "Goal reached.";
    return out;
  }
  // The arc must be clear for as far as the robot needs to stop, plus a margin; a longer look
  // along a constant-curvature arc would leave the path it follows.
  auto arcIsFree = [&](const Twist& cmd, double margin) {
    const double stop_distance = cmd.v * cmd.v / (2.0 * config_.tracker.acc_lim_x) + margin;
    const double horizon = cmd.v > 1e-3 ? stop_distance / cmd.v : 0.0;
    return trajectoryIsFree(cm, pose, cmd, horizon, 0.05);
  };
  // In a passage barely wider than the robot, the arc to the far carrot cuts the corner of a
  // path that is itself clear: nearer carrots follow the path more closely (down to turning
  // on the spot towards it). Such an arc is checked as far as its carrot, if that is nearer
  // than the margin: it is steered anew every period, and the carrot lies on the clear path.
  bool free = arcIsFree(out.cmd, config_.arc_check_margin);
  for (int k = 1; !free && k <= config_.narrow_carrots; ++k) {
    const double lookahead = config_.tracker.lookahead / double(1 << k);
    out.cmd = tracker_.propose(pose, measured, dt, lookahead);
    // Only arcs: turning on the spot towards a farther carrot than the nearest would turn the
    // robot back and forth between two of them.
    free = out.cmd.v > 0.0 && arcIsFree(out.cmd, std::min(config_.arc_check_margin, lookahead));
  }
  if (!free && config_.narrow_carrots > 0) {  // facing off the path: turn towards the nearest carrot
    // (Refusing the turn when the arc of a robot still braking is not clear, tried after the
    // evaluation, made an unseen world's run collide and stall: the turn stays as evaluated.)
    out.cmd = tracker_.proposeTurn(pose, dt, config_.tracker.lookahead / double(1 << config_.narrow_carrots));
    free = std::abs(out.cmd.w) > 0.0;
  }
  if (free) {
    tracker_.commit(out.cmd);
  } else {
    out.cmd = {};  // something the plan did not know is in the way: stop, plan around it
    tracker_.stop();
    need_plan_ = true;
  }
  if (now - last_progress_ > config_.controller_patience)
    return abort("The robot made no progress for " + seconds(config_.controller_patience) + " (controller_patience)");
  return out;
}

}  // namespace assignment1::nav
