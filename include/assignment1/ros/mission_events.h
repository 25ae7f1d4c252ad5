// What a mission server's callbacks hand to its goal's thread, in the order they came. The queue
// takes events only while a goal runs; move_base's news carries the number of the move_base goal
// it belongs to, because actionlib's callbacks may run after that goal is over (even in the next
// mission's time), and the goal's thread drops the news of an older one.
#pragma once

#include <sensor_msgs/LaserScan.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "assignment1/common/geometry.h"
#include "assignment1/mission/mission.h"

namespace assignment1 {

struct MissionEvent {
  enum class Kind { kScan, kRejectedScan, kMoveBaseFeedback, kMoveBaseDone, kPlan, kTuning };
  explicit MissionEvent(Kind k, unsigned id = 0) : kind(k), move_base_goal(id) {}
  bool fromMoveBase() const { return kind == Kind::kMoveBaseFeedback || kind == Kind::kMoveBaseDone; }

  Kind kind;
  unsigned move_base_goal;  // the move_base goal a move_base event belongs to
  sensor_msgs::LaserScan::ConstPtr scan;
  Vec2 robot;
  std::vector<Vec2> plan;
  bool succeeded = false;
  std::string state, text;                               // move_base's state and text; why a scan was rejected
  std::shared_ptr<const mission::MissionConfig> tuning;  // live tuning: the law and detector to use
};

class MissionEvents {
 public:
  /// A goal starts: the queue is emptied and takes what comes from now on.
  void open();
  /// The goal is over: the queue is emptied and drops what comes, and whatever move_base still
  /// says of the goal's move_base goal is stale.
  void close();
  bool isOpen() const;
  /// Queues `e` while a goal runs (from any thread); drops it otherwise.
  void push(MissionEvent e);
  /// The number of a new move_base goal, for its events: from now on it is the current one.
  unsigned newMoveBaseGoal();
  /// The news of a move_base goal that is no longer the current one.
  bool isStale(const MissionEvent& e) const;
  /// What is queued, in the order it came; first waiting up to `timeout` for something.
  std::deque<MissionEvent> take(std::chrono::milliseconds timeout = std::chrono::milliseconds(0));

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<MissionEvent> events_;
  bool open_ = false;
  unsigned move_base_goal_ = 0;
};

}  // namespace assignment1
