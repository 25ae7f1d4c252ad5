// The mission's action server (action/Info.action at /info, as the seed's client looks for it): the ROS shell around
// mission::Mission. It turns scans, move_base's news and time into calls of the mission and
// carries out what they return. Only standard topics, actions and tf, so it runs the same
// against the simulator and against Tiago with the real move_base.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <dynamic_reconfigure/server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>

#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "assignment1/InfoAction.h"
#include "assignment1/ServerTuningConfig.h"
#include "assignment1/mission/cluster_plot.h"
#include "assignment1/mission/mission.h"
#include "assignment1/ros/lockstep_participant.h"
#include "assignment1/ros/mission_events.h"
#include "assignment1/ros/server_config.h"
#include "assignment1/ros/tf_feed.h"

namespace assignment1 {

class MissionServer {
 public:
  /// `nh`: the node's namespace, remappings and callback queue (one thread must serve it:
  /// lockstep counts on it); `pnh`: its private namespace, whose name is the node's. By default
  /// a node of its own; sim_stack hosts one beside the simulator.
  explicit MissionServer(const ServerConfig& config, const ros::NodeHandle& nh = ros::NodeHandle(),
                         const ros::NodeHandle& pnh = ros::NodeHandle("~"));
  /// Waits for the goal's thread (which ends at shutdown) before the members go.
  ~MissionServer() {
    clock_watch_.stop();
    tuning_spinner_.stop();
    server_->shutdown();
    move_base_spinner_.stop();
  }

 private:
  using ActionServer = actionlib::SimpleActionServer<InfoAction>;
  using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

  std::unique_ptr<ActionServer> makeActionServer();
  /// Restarts the action server after sim time went back, once no goal runs.
  void watchClock();
  void execute(ActionServer* server, const InfoGoalConstPtr& goal);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onPlan(const std::string& topic, const nav_msgs::Path::ConstPtr& msg);
  /// dynamic_reconfigure's callback, on a thread of its own: it only hands the change over.
  void onTuning(ServerTuningConfig& config, uint32_t level);
  /// Carries out one step of the mission; true when the goal is over.
  bool apply(const mission::Mission::Step& step);
  void sendMoveBaseGoal(const Pose2D& pose_b);
  void finish(const mission::Mission::Step& step);
  void publishPictures(const mission::Mission::Step& step);
  /// The map view's data from the step and tf; false (with why) when tf cannot place it in the map.
  bool mapPicture(const mission::Mission::Step& step, mission::MapPlotInput* input, std::string* why);
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  /// The base's pose in the global frame at `stamp` (or the latest), into the picture's path.
  void recordPath(double stamp);
  bool locateLaser(const std::string& frame, double stamp, Pose2D* laser, std::string* why);
  /// Lockstep: ends the goal thread's turn, if it is in one, asking for the next at >= `next`.
  void endTurn(double next);
  // In a turn: until move_base's action server is connected, for at most `most` of wall time.
  void holdForMoveBase(ros::WallDuration most);
  /// Hands one turn's (or, paced, one wait's) events to `mission`; true when the goal is over.
  bool dispatch(std::deque<MissionEvent> events, mission::Mission& mission);

  ServerConfig cfg_;
  // What the callbacks share with the goal's thread: declared before the action client and
  // server, whose threads use it, so that it outlives them.
  MissionEvents events_;
  std::mutex mutex_;  // guards live_ and map_

  ros::NodeHandle nh_, pnh_;
  ros::CallbackQueue move_base_queue_;  // move_base's news on a queue and thread of their own
  LockstepParticipant lockstep_;        //   (declared first: lockstep_ subscribes on it)
  tf2_ros::Buffer tf_;
  std::unique_ptr<TfFeed> listener_;  // on nh_'s queue, served by one thread (lockstep counts)
  ros::NodeHandle move_base_nh_;
  std::unique_ptr<MoveBaseClient> move_base_;  // made once its topics are declared to lockstep
  ros::AsyncSpinner move_base_spinner_{1, &move_base_queue_};
  std::unique_ptr<ActionServer> server_;
  ActionServer* goal_server_ = nullptr;  // the one whose goal thread runs execute(); only that thread uses it
  ros::WallTime last_feedback_;          // when the goal thread last sent a feedback line
  ros::WallTimer clock_watch_;
  ros::Time clock_seen_;      // sim time at the last look of watchClock
  bool jumped_back_ = false;  // it went back since; the action server is to be restarted
  ros::Publisher cmd_pub_, image_pub_, markers_pub_;
  ros::Subscriber scan_sub_;
  std::vector<ros::Subscriber> plan_subs_;
  // Live tuning (doc/server.md, "Live tuning"): dynamic_reconfigure on a queue and thread of
  // its own, so that a call never runs between the lockstep-counted callbacks of nh_'s queue.
  // live_ is the configuration the next goal starts with (under mutex_); a running goal gets
  // each change through the event queue, at its next turn.
  mission::MissionConfig live_;
  ServerTuningConfig tuning_;                      // as last reported (the callback's thread only)
  mission::CorridorLawConfig::Mode law_mode_{};    // the running goal's (its thread only)
  mission::DetectorConfig::Mode detector_mode_{};  // likewise, for the picture's title
  ros::Publisher terms_pub_;                       // ~corridor_law_terms: not a lockstep input of anyone
  ros::CallbackQueue tuning_queue_;
  boost::recursive_mutex tuning_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<ServerTuningConfig>> tuning_server_;
  ros::AsyncSpinner tuning_spinner_{1, &tuning_queue_};
  // The map view's: the latest map (under mutex_) and the goal's path (the goal thread's only).
  ros::Subscriber map_sub_;
  nav_msgs::OccupancyGrid::ConstPtr map_;
  mission::PathRecorder path_;
  Pose2D pose_b_;
};

}  // namespace assignment1
