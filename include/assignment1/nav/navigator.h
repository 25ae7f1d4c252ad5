// One navigation goal from start to end, as move_base runs it: plan, follow, replan when the
// path is blocked, give up after the planner's or the controller's patience. ROS-free: the
// node feeds it poses and time and sends what it returns.
#pragma once

#include <string>
#include <vector>

#include "assignment1/nav/costmap.h"
#include "assignment1/nav/path_tracker.h"
#include "assignment1/nav/planner.h"

namespace assignment1::nav {

struct NavigatorConfig {
  double planner_patience = 5.0;        // s without a valid plan: abort
  double controller_patience = 15.0;    // s without progress: abort
  double planner_frequency = 0.0;       // Hz; 0: plan on a new goal and when blocked
  double blocked_path_lookahead = 2.0;  // m of the plan checked against new obstacles
  double arc_check_margin = 0.15;       // m beyond the stopping distance that must be clear
  int narrow_carrots = 3;               // when that arc is blocked: carrots 2, 4 ... 2^n times
                                        //   nearer, then a turn on the spot, before stopping
                                        //   to replan
  double progress_distance = 0.05;      // m moved, or
  double progress_angle = 0.1;          // rad turned, counts as progress
  PlannerConfig planner;
  TrackerConfig tracker;
};

class Navigator {
 public:
  enum class Outcome { kActive, kSucceeded, kAborted };
  struct Step {
    Twist cmd;
    Outcome outcome = Outcome::kActive;
    std::string text;       // "Goal reached." or why it was aborted
    bool new_plan = false;  // path() changed in this step
  };

  explicit Navigator(const NavigatorConfig& config) : config_(config), tracker_(config.tracker) {}

  /// Starts a goal, or replaces the current one without stopping (as a new move_base goal).
  void setGoal(const Pose2D& goal, double now);
  /// One control period: the command for the robot at `pose`.
  Step step(const Costmap& costmap, const Pose2D& pose, const Twist& measured, double now, double dt);
  /// A period in which an input is missing (no pose, stale scan): stop; abort with `why` once
  /// the controller's patience has run out.
  Step hold(double now, const std::string& why);

  const std::vector<Vec2>& path() const { return tracker_.path(); }

 private:
  Step abort(std::string why);

  NavigatorConfig config_;
  PathTracker tracker_;
  Pose2D goal_;
  double last_valid_plan_ = 0.0, last_progress_ = 0.0, last_plan_time_ = -1e9;
  Pose2D progress_pose_;
  bool have_progress_pose_ = false;
  bool need_plan_ = true;
};

}  // namespace assignment1::nav
