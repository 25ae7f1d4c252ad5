// Who sent the goal an action server runs, and whether that node has left the ROS graph: a robot
// must not drive on for a node that is gone. actionlib does not say who sent a goal; the goal
// being run is the latest one received (a newer one preempts it), so its sender is the node that
// published the latest message on the action's goal topic. While a goal runs, a wall timer on a
// queue and thread of its own (a ping can block) asks that node whether it is still there.
#pragma once

#include <move_base_msgs/MoveBaseAction.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <mutex>
#include <string>

namespace assignment1 {

class GoalSenderWatch {
 public:
  /// Listens on `goal_topic` on `nh`'s queue; pings every `period` wall seconds (<= 0: never).
  GoalSenderWatch(ros::NodeHandle nh, const std::string& goal_topic, double period);
  ~GoalSenderWatch();

  /// A goal starts or ends: only while one runs is its sender pinged.
  void setRunning(bool running);
  /// The sender of the goal being run, once it has left the graph; "" while it is there.
  std::string goneSender();

  /// Whether `sender` has left the ROS graph (false when the master cannot be asked).
  static bool leftTheGraph(const std::string& sender);

 private:
  void onGoal(const ros::MessageEvent<move_base_msgs::MoveBaseActionGoal const>& event);
  void check();

  ros::Subscriber sub_;
  ros::CallbackQueue queue_;
  ros::AsyncSpinner spinner_{1, &queue_};
  ros::WallTimer timer_;
  std::mutex mutex_;
  std::string latest_;  // who sent the latest goal
  std::string gone_;    // a sender check() found gone
  bool running_ = false;
};

}  // namespace assignment1
