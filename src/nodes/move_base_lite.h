// move_base_lite: a minimal stand-in for move_base, the ROS shell around nav::Navigator. It
// serves move_base_msgs/MoveBase at /move_base, plans with A* on /map plus what the laser
// sees, and drives through cmd_vel. Swapping in the real navigation stack changes a launch
// file and nothing else.
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/UInt32.h>
#include <tf2_ros/buffer.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "assignment1/nav/costmap.h"
#include "assignment1/nav/navigator.h"
#include "assignment1/ros/goal_sender_watch.h"
#include "assignment1/ros/lockstep_participant.h"
#include "assignment1/ros/move_base_lite_config.h"
#include "assignment1/ros/tf_feed.h"

namespace assignment1 {

class MoveBaseLite {
 public:
  /// `nh`: the node's namespace, remappings and callback queue (one thread must serve it:
  /// lockstep counts on it); `pnh`: its private namespace, whose name is the node's. By default
  /// a node of its own; sim_stack hosts one beside the simulator.
  explicit MoveBaseLite(MoveBaseLiteConfig config, const ros::NodeHandle& nh = ros::NodeHandle(),
                        const ros::NodeHandle& pnh = ros::NodeHandle("~"));
  ~MoveBaseLite();

 private:
  using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

  // ---- inputs ----
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onCollisions(const std_msgs::UInt32::ConstPtr& msg);
  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);

  /// Folds the newest scan into the obstacle layer, once tf knows where the laser was.
  void updateCostmap(const Pose2D& robot);
  bool robotPose(Pose2D* pose, std::string* why);

  void publishStop();
  void publishPlan(const std::vector<Vec2>& path);
  void publishFeedback(const Pose2D& pose, const ros::Time& now);

  /// Lockstep: waits for this node's next turn (false at shutdown); a no-op otherwise.
  bool waitTurn();

  // ---- one goal, from acceptance to its end ----
  void execute(const move_base_msgs::MoveBaseGoalConstPtr& first);
  void abort(const std::string& why);
  /// Validates a goal and brings it into the global frame; "" on success, else the reason.
  std::string accept(const move_base_msgs::MoveBaseGoal& goal, Pose2D* target);
  /// Waits for the first map; false when the goal ended meanwhile (aborted or preempted).
  bool waitForMap();
  uint32_t collisionCount();

  MoveBaseLiteConfig cfg_;
  ros::NodeHandle nh_, pnh_;
  LockstepParticipant lockstep_;
  tf2_ros::Buffer tf_;
  std::unique_ptr<TfFeed> listener_;  // on nh_'s queue, served by one thread (lockstep counts)
  std::unique_ptr<Server> server_;    // made once its topics are declared to lockstep
  ros::Publisher cmd_pub_, plan_pub_, goal_pub_, own_goal_pub_;
  ros::Subscriber map_sub_, scan_sub_, odom_sub_, collisions_sub_, simple_goal_sub_;
  std::unique_ptr<GoalSenderWatch> sender_;

  std::mutex mutex_;  // guards what the callbacks write and the control loop reads
  std::unique_ptr<nav::Costmap> costmap_;
  sensor_msgs::LaserScan::ConstPtr pending_scan_;
  ros::Time last_scan_time_;
  Twist measured_;
  uint32_t collisions_ = 0;
  bool goal_running_ = false;  // a cancel gets a turn while a goal runs
  nav::ScanBeams beams_;       // updateCostmap's
};

}  // namespace assignment1
