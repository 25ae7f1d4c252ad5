// One mission goal from start to end (report, 1-1.4): the corridor with the control law,
// Pose_B through move_base, the tables at Pose_B. ROS-free and stepped like nav::Navigator:
// the server node feeds it scans, time and move_base's news, and carries out what each call
// returns (a command, feedback lines, a goal for move_base, the outcome). The stage order,
// the limits, the texts and every decision live here, so the node, the unit tests' closed
// loop and any in-process evaluation run the same mission.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "assignment1/common/geometry.h"
#include "assignment1/common/scan.h"
#include "assignment1/common/twist.h"
#include "assignment1/mission/corridor_law.h"
#include "assignment1/mission/table_detector.h"

namespace assignment1::mission {

// The report's feedback, word for word, in the order it is sent.
inline constexpr const char* kStartedLaw = "The robot started moving using the motion control law";
inline constexpr const char* kCorridorEnd = "The robot has reached the end of the corridor";
inline constexpr const char* kStartedMoveBase = "The robot started moving using move_base";
inline constexpr const char* kArrived = "The robot has arrived at the goal location and it stopped";
inline constexpr const char* kStartingDetection = "The robot is starting the detection of the obstacles";
inline constexpr const char* kFinishedDetection = "The robot has finished the detection of the obstacles";

struct MissionConfig {
  CorridorLawConfig law;
  CorridorEndConfig corridor_end;
  DetectorConfig detector;
  int detection_scans = 100;           // averaged at standstill (10 s of the 10 Hz laser)
  double scan_timeout = 2.0;           // s without a scan in the corridor or at detection: abort
  double move_base_timeout = 10.0;     // s for a move_base server to answer
  double corridor_time_limit = 200.0;  // s per stage
  double navigation_time_limit = 300.0;
  double detection_time_limit = 20.0;
  double progress_period = 1.0;           // s between two "Distance to Pose_B" lines, at least
  double corridor_progress_period = 5.0;  // s between two "In the corridor" lines; 0: none
  double time_jump_tolerance = 0.5;       // s: time going back by more than this aborts the goal
  double move_base_lost_patience = 1.0;   // s without a move_base server while it drives: abort
  // Names for the texts only (the node knows them: resolved topic and action names).
  std::string scan_topic = "scan";
  std::string move_base_name = "move_base";
  std::string result_frame = "base_link";
};

struct MissionGoal {
  double x = 0.0, y = 0.0, yaw = 0.0;  // Pose_B in the global frame (m, rad)
  bool motion_control_law = true;      // drive the corridor with the law first
};

struct Table {
  Vec2 position;        // in result_frame
  double radius = 0.0;  // fitted radius (0 where the detector does not fit one)
};

/// Feedback lines that report progress rather than a stage: they come and go with timing and
/// the route, so a client that checks the report's six lines skips them.
inline constexpr const char* kCorridorProgressPrefix = "In the corridor: ";
inline constexpr const char* kDistancePrefix = "Distance to Pose_B: ";
inline bool isProgressLine(const std::string& line) {
  return line.rfind(kCorridorProgressPrefix, 0) == 0 || line.rfind(kDistancePrefix, 0) == 0;
}

/// The length of the way from `from` to the end of `path` along it: the straight bit to the
/// nearest point of the polyline, then the polyline from there on. NaN for an empty path.
double remainingLength(const std::vector<Vec2>& path, Vec2 from);

/// Where the laser was, in result_frame, when it took the scan stamped `stamp` in `frame`;
/// false, with the reason in `why`, when that is not known.
using LaserLocator = std::function<bool(const std::string& frame, double stamp, Pose2D* laser, std::string* why)>;

class Mission {
 public:
  enum class Stage { kIdle, kCorridor, kWaitingForMoveBase, kNavigation, kDetection, kDone };
  enum class Outcome { kActive, kSucceeded, kAborted, kPreempted };

  /// What one call asks the node to do, in this order: publish `cmd`, cancel move_base's goal,
  /// send each feedback line, send `move_base_goal`, and end the goal when not kActive.
  struct Step {
    std::optional<Twist> cmd;
    bool cancel_move_base = false;
    std::vector<std::string> feedback;
    std::optional<Pose2D> move_base_goal;
    Outcome outcome = Outcome::kActive;
    std::string text;           // the goal's final status text
    std::vector<Table> tables;  // on success: the result, in result_frame
    Detection detection;        // on success: every cluster, in the laser's frame
    Pose2D laser;               // on success: the laser's pose in result_frame
    std::string scan_frame;     // on success: the laser frame of the averaged scans,
    double scan_stamp = 0.0;    //   and the stamp of the first one
    /// The corridor law acted on a scan: its terms, which gave `cmd`, and the scan's stamp and
    /// frame (for the server's `~corridor_law_terms`).
    struct LawTerms {
      CorridorCommand terms;
      double stamp = 0.0;
      std::string frame;
    };
    std::optional<LawTerms> law;
  };

  Mission(const MissionConfig& config, LaserLocator locate_laser);

  /// Why a goal cannot run ("" when it can).
  static std::string goalProblem(const MissionGoal& goal);

  /// Starts a goal (a valid one: see goalProblem) at sim time `now`.
  Step start(const MissionGoal& goal, double now);
  /// A laser scan in `frame`, received at `now` (its stamp on the same clock).
  Step onScan(const Scan& scan, const std::string& frame, double now);
  /// A scan the node dropped, and why (see scanGeometryProblem): it counts for nothing, but
  /// a stage that runs out of scans says so.
  Step onRejectedScan(const std::string& why, double now);
  /// move_base's feedback: where the robot is, in the global frame.
  Step onMoveBaseFeedback(Vec2 robot, double now);
  /// move_base's global plan (in the global frame; empty: none), for the distance lines:
  /// used from the next move_base feedback on, while move_base drives.
  void onPlan(std::vector<Vec2> plan);
  /// move_base's goal ended: SUCCEEDED or not, its state's name and its text.
  Step onMoveBaseDone(bool succeeded, const std::string& state, const std::string& text, double now);
  /// Time passes (call it at a few Hz at least): limits, timeouts, move_base's arrival, and
  /// move_base's server going away while it drives.
  Step tick(double now, bool move_base_connected);
  /// The node saw sim time stand still for `wall_seconds` of wall time (a simulator that died
  /// or hangs): nothing the mission waits for can happen, so the goal ends now.
  Step onClockStalled(double wall_seconds);
  /// The client cancelled, or a new goal preempts this one.
  Step cancel();

  /// Live tuning: the corridor law's configuration from the next scan on, in this goal and the
  /// next ones (the previous error is kept: see CorridorLaw::setConfig for the derivative).
  void setLawConfig(const CorridorLawConfig& law);
  /// Live tuning: the detector's configuration, for the next detection (the scans averaged so
  /// far are kept: the detector runs once, on their mean, when the last one is in).
  void setDetectorConfig(const DetectorConfig& detector) { config_.detector = detector; }
  const MissionConfig& config() const { return config_; }

  Stage stage() const { return stage_; }
  bool active() const { return stage_ != Stage::kIdle && stage_ != Stage::kDone; }
  /// Whether each scan may change what the mission does (in the corridor and at detection);
  /// while move_base drives, only its news and time do.
  bool readsEveryScan() const { return stage_ == Stage::kCorridor || stage_ == Stage::kDetection; }

 private:
  void enter(Stage stage, double now);
  /// Ends the goal; `move_base_done`: move_base has no goal of ours left to cancel.
  Step finish(Step step, Outcome outcome, std::string text, bool move_base_done = false);
  Step abort(std::string why) { return finish({}, Outcome::kAborted, std::move(why)); }
  /// What a stage short of scans adds to its abort text ("" when no scan was rejected).
  std::string rejections() const;
  /// The abort that time going back calls for, if any.
  std::optional<Step> checkTimeJump(double now);
  /// The abort that a time jump, a stage's limit or a missing scan calls for, if any.
  std::optional<Step> checkTime(double now);
  Step detect();

  MissionConfig config_;
  LaserLocator locate_laser_;
  MissionGoal goal_;
  Stage stage_ = Stage::kIdle;
  double stage_started_ = 0.0, last_scan_ = 0.0, last_now_ = 0.0;
  CorridorLaw law_;
  CorridorEndDetector corridor_end_;
  double last_progress_ = 0.0;          // when the last "Distance to Pose_B" line went out
  double move_base_lost_since_ = -1.0;  // when move_base's server went away; -1: it is there
  bool progress_sent_ = false;
  std::vector<Vec2> plan_;        // move_base's latest plan for this goal (empty: none yet)
  double corridor_driven_ = 0.0;  // m: the commanded speed integrated over the corridor
  double corridor_speed_ = 0.0;   // the speed commanded at corridor_speed_since_
  double corridor_speed_since_ = 0.0;
  int corridor_lines_ = 0;                    // "In the corridor" lines sent
  std::string last_progress_line_;            // the robot turning on the spot at Pose_B would repeat it
  int scans_taken_ = 0, scans_rejected_ = 0;  // in the current stage
  std::string last_rejection_;
  std::vector<Scan> detection_scans_;
  std::string detection_frame_;
  double detection_stamp_ = 0.0;
};

}  // namespace assignment1::mission
