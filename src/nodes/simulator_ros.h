// The stage-like simulator's ROS shell around sim::Simulation. It owns time (/clock), steps
// the core Simulation at a fixed rate and translates its state into the standard topics and tf.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "assignment1/LockstepReport.h"
#include "assignment1/LockstepTick.h"
#include "assignment1/SetPose.h"
#include "assignment1/ros/simulator_config.h"
#include "assignment1/sim/lockstep.h"
#include "assignment1/sim/simulation.h"
#include "assignment1/sim/twist_mux.h"

namespace assignment1 {

/// The arguments' remappings for ros::init, plus the one that keeps this node off its own
/// /clock (see simulator_ros.cpp) unless the user remapped clock.
ros::M_string simulatorRemappings(int argc, char** argv);

class SimulatorNode {
 public:
  SimulatorNode(SimulatorConfig config, std::unique_ptr<sim::Simulation> sim);

  /// Steps the simulation until shutdown or requestStop(); the exit code.
  int run();
  /// Async-signal-safe (for SIGINT): run() finishes its step, reports and shuts ROS down.
  static void requestStop();
  static bool stopRequested();
  /// `f` runs once the loop has ended, before ROS shuts down.
  void onStopped(std::function<void()> f) { on_stopped_ = std::move(f); }

 private:
  ros::Time now() const { return ros::Time(sim_->time()); }

  /// A velocity command on input `input` (of sim::tiagoTwistMux()): to the base if the mux lets it.
  void onCmdVel(size_t input, const ros::MessageEvent<geometry_msgs::Twist const>& event);
  void onLockstepReport(const LockstepReport::ConstPtr& msg);
  /// Lockstep: gives the turns due at this instant and waits until they are done and every
  /// message between participants has arrived; false at shutdown.
  bool settleInstant();
  /// It is `node`'s turn at this instant; `coming`: the topics about to get their message of it.
  void publishTick(const std::string& node, const std::set<std::string>& coming);
  /// Lockstep with no participant asking for time: sim time stands still; false at shutdown.
  bool standStill();
  /// The nodes of ~lockstep_wait_for that have not joined yet ("" when all have).
  std::string waitingFor();
  void published(const ros::Publisher& pub);
  void published(const std::string& topic);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onSetPose(SetPose::Request& req, SetPose::Response& res);

  void publishClock();
  void setOwnTime();
  void publishStatic();
  void publishMap();
  void publishCollisions();
  nav_msgs::Odometry odometry(const std::string& frame, const Pose2D& pose, const Twist& twist) const;
  void publishOdometry();
  /// robot_pose at every odometry; amcl_pose (latched) when the robot moved as far as amcl's
  /// update_min_d / update_min_a since the last one, as TIAGo's localisation publishes them.
  void publishLocalisation();
  bool amclDue() const;  // the next odometry instant also sends amcl_pose
  void publishScan();

  SimulatorConfig cfg_;
  std::unique_ptr<sim::Simulation> sim_;
  ros::NodeHandle nh_, pnh_;
  ros::Publisher clock_pub_, scan_pub_, scan_raw_pub_, odom_pub_, truth_pub_, map_pub_, collisions_pub_, tf_pub_;
  ros::Publisher robot_pose_pub_, amcl_pose_pub_;  // TIAGo's localisation topics, from ground truth
  Pose2D amcl_sent_;                               // the pose of the last amcl_pose
  bool amcl_sent_once_ = false;
  sim::TwistMux twist_mux_;
  std::map<std::string, ros::Publisher> tick_pubs_;  // per participant
  std::vector<ros::Subscriber> cmd_subs_;            // one per velocity input, in twist_mux_'s order
  ros::Subscriber report_sub_;
  ros::ServiceServer reset_srv_, set_pose_srv_;
  ros::Publisher static_tf_pub_;  // /tf_static, latched (as tf2_ros's static broadcaster)
  int64_t odom_every_ = 1;
  ros::Time last_odom_stamp_;  // the stamp of the last odometry and tf sent,
  bool odom_sent_ = false;     //   if any
  bool rest_sent_ = false;     // the latest odometry out shows the base at rest
  // Lockstep: the participants, and what this node published (per topic, and at this instant).
  std::unique_ptr<sim::LockstepScheduler> lockstep_;
  std::map<std::string, uint64_t> published_;
  std::function<void()> on_stopped_;
  std::set<std::string> published_now_;
  std::map<std::string, std::map<std::string, int64_t>>
      missed_;  // participant -> topic -> messages it joined too late for
  bool said_standing_ = false;
  bool all_joined_ = false;       // everyone of ~lockstep_wait_for joined once
  ros::WallTime standing_since_;  // sim time has stood still since (zero: it runs)
  ros::Time clock_sent_;          // the last /clock published
};

}  // namespace assignment1
