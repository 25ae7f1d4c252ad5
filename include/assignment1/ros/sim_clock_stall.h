// Sim time that stands still (a dead simulator) keeps every limit a node counts in sim time from
// firing: a watch on it in wall time.
#pragma once

#include <ros/ros.h>

namespace assignment1 {

class SimClockStall {
 public:
  /// `timeout`: wall seconds of unchanging sim time that make a stall (<= 0: never).
  explicit SimClockStall(double timeout) : timeout_(timeout) {}
  /// Whether sim time has not changed for longer than the timeout; never with a real clock.
  bool stalled() {
    const ros::WallTime wall = ros::WallTime::now();
    if (const ros::Time t = ros::Time::now(); t != last_time_) {
      last_time_ = t;
      last_change_ = wall;
    }
    return timeout_ > 0.0 && ros::Time::isSimTime() && (wall - last_change_).toSec() > timeout_;
  }

 private:
  double timeout_;
  ros::Time last_time_ = ros::Time::now();
  ros::WallTime last_change_ = ros::WallTime::now();
};

}  // namespace assignment1
