#include "assignment1/mission/mission.h"

#include <algorithm>
#include <cmath>

#include "assignment1/common/format.h"

namespace assignment1::mission {

double remainingLength(const std::vector<Vec2>& path, Vec2 from) {
  if (path.empty()) return std::nan("");
  if (path.size() == 1) return norm(path[0] - from);
  // The nearest point over every segment; ties go to the earlier one (the way still ahead).
  double best = INFINITY, rest = 0.0;
  size_t best_segment = 0;
  Vec2 nearest = path[0];
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], d = path[i + 1] - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0.0 ? std::clamp(dot(from - a, d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 p = a + t * d;
    if (const double dist = norm(from - p); dist < best) {
      best = dist;
      best_segment = i;
      nearest = p;
    }
  }
  rest = norm(path[best_segment + 1] - nearest);
  for (size_t i = best_segment + 1; i + 1 < path.size(); ++i) rest += norm(path[i + 1] - path[i]);
  return best + rest;
}

Mission::Mission(const MissionConfig& config, LaserLocator locate_laser)
    : config_(config), locate_laser_(std::move(locate_laser)), law_(config.law), corridor_end_(config.corridor_end) {}

std::string Mission::goalProblem(const MissionGoal& g) {
  const std::pair<const char*, double> fields[] = {{"pose_B_x", g.x}, {"pose_B_y", g.y}, {"pose_B_yaw", g.yaw}};
  for (const auto& [name, value] : fields)
    if (!std::isfinite(value))
      return std::string("Invalid goal: ") + name + " is " + std::to_string(value) + ", not a finite number";
  return "";
}

void Mission::enter(Stage stage, double now) {
  stage_ = stage;
  stage_started_ = now;
  last_scan_ = now;  // the scan timeout counts from the stage's start
  scans_taken_ = scans_rejected_ = 0;
}

std::string Mission::rejections() const {
  if (scans_rejected_ == 0) return "";
  return ": " + std::to_string(scans_rejected_) + " of the last " + std::to_string(scans_rejected_ + scans_taken_) +
         " scans were rejected (" + last_rejection_ + ")";
}

Mission::Step Mission::onRejectedScan(const std::string& why, double now) {
  if (!active()) return {};
  if (std::optional<Step> stop = checkTime(now)) return *stop;
  ++scans_rejected_;
  last_rejection_ = why;
  return {};
}

Mission::Step Mission::start(const MissionGoal& goal, double now) {
  goal_ = goal;
  last_now_ = now;
  law_ = CorridorLaw(config_.law);
  corridor_end_ = CorridorEndDetector(config_.corridor_end);
  detection_scans_.clear();
  progress_sent_ = false;
  last_progress_line_.clear();
  plan_.clear();
  corridor_driven_ = corridor_speed_ = 0.0;
  corridor_speed_since_ = now;
  corridor_lines_ = 0;
  Step s;
  if (goal.motion_control_law) {
    enter(Stage::kCorridor, now);
    s.feedback.push_back(kStartedLaw);
    return s;
  }
  enter(Stage::kWaitingForMoveBase, now);
  return s;
}

Mission::Step Mission::finish(Step step, Outcome outcome, std::string text, bool move_base_done) {
  // Every way out leaves the robot stopped, and move_base without a goal of ours.
  if (stage_ == Stage::kNavigation && !move_base_done) step.cancel_move_base = true;
  step.cmd = Twist{};
  step.outcome = outcome;
  step.text = std::move(text);
  stage_ = Stage::kDone;
  return step;
}

std::optional<Mission::Step> Mission::checkTimeJump(double now) {
  if (now < last_now_ - config_.time_jump_tolerance)
    return abort("Time jumped back from " + fixed(last_now_) + " s to " + fixed(now) +
                 " s (did the simulator restart?)");
  last_now_ = std::max(last_now_, now);
  return std::nullopt;
}

std::optional<Mission::Step> Mission::checkTime(double now) {
  if (std::optional<Step> stop = checkTimeJump(now)) return stop;
  const double in_stage = now - stage_started_;
  switch (stage_) {
    case Stage::kCorridor:
      if (in_stage > config_.corridor_time_limit)
        return abort("The robot did not reach the end of the corridor within " + fixed(config_.corridor_time_limit) +
                     " s (corridor_time_limit)" + rejections());
      break;
    case Stage::kWaitingForMoveBase:
      if (in_stage > config_.move_base_timeout)
        return abort("No move_base action server at " + config_.move_base_name + " within " +
                     fixed(config_.move_base_timeout) + " s");
      break;
    case Stage::kNavigation:
      if (in_stage > config_.navigation_time_limit)
        return abort("move_base did not reach Pose_B within " + fixed(config_.navigation_time_limit) +
                     " s (navigation_time_limit)");
      break;
    case Stage::kDetection:
      if (in_stage > config_.detection_time_limit)
        return abort("The detection did not finish within " + fixed(config_.detection_time_limit) +
                     " s (detection_time_limit)" + rejections());
      break;
    default:
      break;
  }
  if ((stage_ == Stage::kCorridor || stage_ == Stage::kDetection) && now - last_scan_ > config_.scan_timeout)
    return abort("No laser scan on " + config_.scan_topic + " for " + fixed(config_.scan_timeout) + " s" +
                 rejections());
  return std::nullopt;
}

Mission::Step Mission::onScan(const Scan& scan, const std::string& frame, double now) {
  if (!active()) return {};
  if (std::optional<Step> stop = checkTime(now)) return *stop;
  last_scan_ = now;
  ++scans_taken_;
  Step s;
  if (stage_ == Stage::kCorridor) {
    // No odometry here: the distance is the commanded speed integrated over time, which the
    // robot follows up to its acceleration limits (a stop at contact would not show).
    corridor_driven_ += corridor_speed_ * std::max(0.0, now - corridor_speed_since_);
    corridor_speed_since_ = now;
    const double period = config_.corridor_progress_period;
    if (period > 0.0 && now - stage_started_ >= period * (corridor_lines_ + 1)) {
      ++corridor_lines_;
      s.feedback.push_back(kCorridorProgressPrefix + fixed(corridor_driven_) + " m driven in " +
                           fixed(now - stage_started_, 0) + " s (commanded speed x time)");
    }
    // The end is checked before the law: the scan that shows the end commands no more.
    if (corridor_end_.update(scan)) {
      s.cmd = Twist{};
      s.feedback.push_back(kCorridorEnd);
      enter(Stage::kWaitingForMoveBase, now);
      return s;
    }
    const CorridorCommand c = law_.update(scan);
    s.cmd = Twist{c.linear, c.angular};
    corridor_speed_ = c.linear;
    s.law = Step::LawTerms{c, scan.stamp, frame};
  } else if (stage_ == Stage::kDetection) {
    // Only scans taken at standstill: a scan still in flight when move_base reported the
    // arrival may have been taken while the robot moved.
    if (scan.stamp < stage_started_) return s;
    if (detection_scans_.empty()) {
      detection_frame_ = frame;
      detection_stamp_ = scan.stamp;
    } else if (scan.ranges.size() != detection_scans_.front().ranges.size() || frame != detection_frame_) {
      return s;  // another laser: keep the averaged scans comparable
    }
    detection_scans_.push_back(scan);
    if (int(detection_scans_.size()) >= config_.detection_scans) return detect();
  }
  return s;
}

Mission::Step Mission::detect() {
  Step s;
  s.scan_frame = detection_frame_;
  s.scan_stamp = detection_stamp_;
  s.detection = detectTables(averageScans(detection_scans_), config_.detector);
  std::string why;
  if (!locate_laser_(detection_frame_, detection_stamp_, &s.laser, &why))
    return abort("Cannot express the tables in '" + config_.result_frame + "': " + why);
  for (const Cluster& c : s.detection.clusters)
    if (c.is_table) s.tables.push_back({s.laser.transform(c.center), c.radius});
  s.feedback.push_back(kFinishedDetection);
  const std::string text = "Found " + std::to_string(s.tables.size()) + " tables (" + config_.result_frame + " frame)";
  return finish(std::move(s), Outcome::kSucceeded, text, /*move_base_done=*/true);
}

Mission::Step Mission::onMoveBaseFeedback(Vec2 robot, double now) {
  if (stage_ != Stage::kNavigation) return {};
  if (std::optional<Step> stop = checkTime(now)) return *stop;
  Step s;
  if (!progress_sent_ || now - last_progress_ >= config_.progress_period) {
    // Along the plan when move_base gave one (the way the robot goes round the partition);
    // the straight line otherwise, which grows while the robot drives round an obstacle.
    std::string line = kDistancePrefix;
    if (!plan_.empty())
      line += fixed(remainingLength(plan_, robot), 2) + " m along move_base's plan";
    else
      line += fixed(norm(robot - Vec2{goal_.x, goal_.y}), 2) + " m (straight line, no plan)";
    last_progress_ = now;
    progress_sent_ = true;
    if (line != last_progress_line_) s.feedback.push_back(line);  // a line the user has read is not news
    last_progress_line_ = std::move(line);
  }
  return s;
}

void Mission::onPlan(std::vector<Vec2> plan) {
  if (stage_ == Stage::kNavigation) plan_ = std::move(plan);
}

Mission::Step Mission::onMoveBaseDone(bool succeeded, const std::string& state, const std::string& text, double now) {
  if (stage_ != Stage::kNavigation) return {};
  if (std::optional<Step> stop = checkTime(now)) return *stop;
  if (!succeeded)
    return finish({}, Outcome::kAborted,
                  "move_base did not reach Pose_B (" + state + (text.empty() ? std::string(")") : "): " + text),
                  /*move_base_done=*/true);
  Step s;
  s.cmd = Twist{};
  s.feedback = {kArrived, kStartingDetection};
  enter(Stage::kDetection, now);  // only scans that come from now on, at standstill
  detection_scans_.clear();
  return s;
}

Mission::Step Mission::tick(double now, bool move_base_connected) {
  if (!active()) return {};
  // A server that answers in time is used, even on the deadline's tick.
  if (stage_ != Stage::kWaitingForMoveBase || !move_base_connected) {
    if (std::optional<Step> stop = checkTime(now)) return *stop;
    if (stage_ == Stage::kNavigation) {
      // A move_base that died leaves the robot with its last command: stop it, say who left.
      if (move_base_connected)
        move_base_lost_since_ = -1.0;
      else if (move_base_lost_since_ < 0.0)
        move_base_lost_since_ = now;
      else if (now - move_base_lost_since_ > config_.move_base_lost_patience)
        return abort("The move_base action server at " + config_.move_base_name +
                     " went away while the robot drove to Pose_B (no server for " +
                     fixed(config_.move_base_lost_patience) + " s, move_base_lost_patience); the robot was stopped");
    }
    return {};
  }
  if (std::optional<Step> stop = checkTimeJump(now)) return *stop;
  Step s;
  s.feedback.push_back(kStartedMoveBase);
  s.move_base_goal = Pose2D{goal_.x, goal_.y, goal_.yaw};
  enter(Stage::kNavigation, now);
  move_base_lost_since_ = -1.0;
  return s;
}

Mission::Step Mission::onClockStalled(double wall_seconds) {
  if (!active()) return {};
  return abort("Sim time stood still for " + fixed(wall_seconds) +
               " s of wall time (is the simulator running?); the robot was told to stop");
}

void Mission::setLawConfig(const CorridorLawConfig& law) {
  config_.law = law;
  law_.setConfig(law);
}

Mission::Step Mission::cancel() {
  if (!active()) return {};
  return finish({}, Outcome::kPreempted, "Canceled");
}

}  // namespace assignment1::mission
