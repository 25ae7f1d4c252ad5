#include "move_base_lite.h"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_msgs/TFMessage.h>
#include <boost/make_shared.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "assignment1/common/format.h"
#include "assignment1/nav/move_base_layout.h"
#include "assignment1/ros/conversions.h"

namespace assignment1 {

using move_base_msgs::MoveBaseGoal;
using move_base_msgs::MoveBaseGoalConstPtr;

MoveBaseLite::MoveBaseLite(MoveBaseLiteConfig config, const ros::NodeHandle& nh, const ros::NodeHandle& pnh)
    : cfg_(withLockstepResolved(std::move(config), nh)),
      nh_(nh),
      pnh_(pnh),
      lockstep_(cfg_.lockstep, nh_, pnh_.getNamespace()) {
  // Every topic lockstep counts is declared once, through lockstep_; all on nh_'s queue, which
  // one thread serves (ros::spin, or sim_stack's spinner): tf lookups may wait.
  tf_.setUsingDedicatedThread(true);
  listener_ = lockstep_.feedTf(tf_, nh_);
  cmd_pub_ = lockstep_.advertise<geometry_msgs::Twist>(nh_, "cmd_vel", 10);
  plan_pub_ = lockstep_.advertise<nav_msgs::Path>(pnh_, "plan", 1, true);  // the mission server's distance lines
  goal_pub_ = pnh_.advertise<geometry_msgs::PoseStamped>("current_goal", 1, true);
  own_goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
  map_sub_ = lockstep_.subscribe(nh_, "map", 1, &MoveBaseLite::onMap, this);
  scan_sub_ = lockstep_.subscribe(nh_, "scan", 1, &MoveBaseLite::onScan, this);
  odom_sub_ = lockstep_.subscribe(nh_, "odom", 1, &MoveBaseLite::onOdom, this);
  collisions_sub_ = lockstep_.subscribe(nh_, "collisions", 1, &MoveBaseLite::onCollisions, this);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &MoveBaseLite::onSimpleGoal, this);
  sender_ = std::make_unique<GoalSenderWatch>(nh_, "move_base/goal", cfg_.sender_check_period);
  // The action server's topics: a goal actionlib took (it refuses some, e.g. one older than the
  // last cancel) gets a turn at once; so does a cancel while a goal runs.
  lockstep_.libraryInput<move_base_msgs::MoveBaseActionGoal>(nh_, "move_base/goal", [this] {
    if (server_->isNewGoalAvailable() || server_->isActive()) lockstep_.turnSoon();
  });
  lockstep_.libraryInput<actionlib_msgs::GoalID>(nh_, "move_base/cancel", [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    if (goal_running_) lockstep_.turnSoon();
  });
  lockstep_.libraryOutput<move_base_msgs::MoveBaseActionFeedback>(nh_, "move_base/feedback");
  lockstep_.libraryOutput<move_base_msgs::MoveBaseActionResult>(nh_, "move_base/result");
  server_ = std::make_unique<Server>(
      nh_, "move_base", [this](const MoveBaseGoalConstPtr& goal) { execute(goal); }, false);
  server_->start();
  lockstep_.start();
  if (cfg_.lockstep) ROS_INFO("taking part in the simulator's lockstep");
}

bool MoveBaseLite::waitTurn() {
  if (!lockstep_.enabled()) return true;
  while (ros::ok())
    if (lockstep_.waitTurn(ros::WallDuration(0.5))) return true;
  return false;
}

MoveBaseLite::~MoveBaseLite() {
  server_->shutdown();  // the goal's thread (which ends at shutdown) first, then the members
  publishStop();
}

void MoveBaseLite::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  const Grid m = ros_conversions::toGrid(*msg);
  if (m.width <= 0 || m.height <= 0 || !(m.resolution > 0) || m.cells.size() != size_t(m.width) * size_t(m.height)) {
    ROS_ERROR("ignoring a malformed map (%d x %d cells, %zu values, resolution %g)", m.width, m.height, m.cells.size(),
              m.resolution);
    return;
  }
  if (std::abs(ros_conversions::yawOf(msg->info.origin.orientation)) > 1e-6)
    ROS_WARN("the map's origin is rotated; the rotation is ignored");
  std::lock_guard<std::mutex> lock(mutex_);
  costmap_ = std::make_unique<nav::Costmap>(m, cfg_.costmap);
  ROS_INFO("map received: %d x %d cells at %.3f m", m.width, m.height, m.resolution);
}

void MoveBaseLite::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  // A scan whose ranges do not fit its angles would mark phantom obstacles: never in the costmap.
  if (const std::string why = ros_conversions::scanProblem(*msg, tf_); !why.empty()) {
    ROS_WARN_THROTTLE(5.0, "dropping a scan on %s: %s", scan_sub_.getTopic().c_str(), why.c_str());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  pending_scan_ = msg;
  // In lockstep, /clock may not have caught up with the scan yet: its own stamp is the time.
  last_scan_time_ = lockstep_.enabled() ? msg->header.stamp : ros::Time::now();
}

void MoveBaseLite::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  measured_ = ros_conversions::toTwist(msg->twist.twist);
}

void MoveBaseLite::onCollisions(const std_msgs::UInt32::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  collisions_ = msg->data;
}

void MoveBaseLite::onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  // As move_base does: a goal from RViz becomes a goal of the action server itself.
  move_base_msgs::MoveBaseActionGoal g;
  g.header.stamp = ros::Time::now();
  g.goal_id.stamp = g.header.stamp;
  g.goal.target_pose = *msg;
  own_goal_pub_.publish(g);
}

void MoveBaseLite::updateCostmap(const Pose2D& robot) {
  sensor_msgs::LaserScan::ConstPtr scan;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    scan = pending_scan_;
  }
  if (!scan) return;
  geometry_msgs::TransformStamped t;
  try {
    t = tf_.lookupTransform(cfg_.global_frame, scan->header.frame_id, scan->header.stamp);
  } catch (const tf2::TransformException&) {
    return;  // not yet: try again next cycle
  }
  const Pose2D laser = ros_conversions::toPose2D(t.transform);
  beams_.set(laser, ros_conversions::toScan(*scan), cfg_.costmap.raytrace_range);
  std::lock_guard<std::mutex> lock(mutex_);
  costmap_->updateFromScan(laser.position(), robot.position(), beams_.ends(), beams_.isHit());
  if (pending_scan_ == scan) pending_scan_.reset();
}

bool MoveBaseLite::robotPose(Pose2D* pose, std::string* why) {
  try {
    const geometry_msgs::TransformStamped t =
        tf_.lookupTransform(cfg_.global_frame, cfg_.robot_base_frame, ros::Time(0));
    *pose = ros_conversions::toPose2D(t.transform);
    return true;
  } catch (const tf2::TransformException& e) {
    *why = e.what();
    return false;
  }
}

void MoveBaseLite::publishStop() { lockstep_.publish(cmd_pub_, ros_conversions::toTwistMsg(Twist{})); }

void MoveBaseLite::publishPlan(const std::vector<Vec2>& path) {
  std_msgs::Header header;
  header.stamp = ros::Time::now();
  header.frame_id = cfg_.global_frame;
  lockstep_.publish(plan_pub_, ros_conversions::toPathMsg(path, header));
}

void MoveBaseLite::abort(const std::string& why) {
  publishStop();
  ROS_WARN("goal aborted: %s", why.c_str());
  server_->setAborted(move_base_msgs::MoveBaseResult(), why);
}

std::string MoveBaseLite::accept(const MoveBaseGoal& goal, Pose2D* target) {
  if (std::string why = ros_conversions::moveBaseGoalProblem(goal, cfg_.global_frame); !why.empty()) return why;
  geometry_msgs::PoseStamped in_map;
  try {
    // In lockstep the data is in before the turn, and sim time stands still: no wait.
    in_map = tf_.transform(goal.target_pose, cfg_.global_frame, ros::Duration(cfg_.lockstep ? 0.0 : 1.0));
  } catch (const tf2::TransformException& e) {
    return "Failed to transform the goal pose from '" + goal.target_pose.header.frame_id + "' into the '" +
           cfg_.global_frame + "' frame: " + e.what();
  }
  *target = ros_conversions::toPose2D(in_map.pose);
  goal_pub_.publish(in_map);
  return "";
}

bool MoveBaseLite::waitForMap() {
  const ros::Time started = ros::Time::now();
  ros::Rate rate(cfg_.controller_frequency);
  for (bool said = false; ros::ok(); said = true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (costmap_) return true;
    }
    if (!said) ROS_WARN("waiting for the map on %s", map_sub_.getTopic().c_str());
    if (server_->isPreemptRequested()) {
      publishStop();
      server_->setPreempted();
      return false;
    }
    if ((ros::Time::now() - started).toSec() > cfg_.map_timeout) {
      abort("No map received on " + map_sub_.getTopic() + " within " + fixed(cfg_.map_timeout) + " s");
      return false;
    }
    rate.sleep();
  }
  return false;
}

void MoveBaseLite::publishFeedback(const Pose2D& pose, const ros::Time& now) {
  move_base_msgs::MoveBaseFeedback feedback;
  feedback.base_position.header.stamp = now;
  feedback.base_position.header.frame_id = cfg_.global_frame;
  feedback.base_position.pose = ros_conversions::toPoseMsg(pose);
  server_->publishFeedback(feedback);
}

void MoveBaseLite::execute(const MoveBaseGoalConstPtr& first) {
  // Lockstep: all of a goal's work happens in this node's turns, the last one ends with the goal.
  struct LastTurn {
    LockstepParticipant* lockstep;
    ~LastTurn() {
      if (lockstep->inTurn()) lockstep->endTurn(0.0);  // outside one (at shutdown) there is nothing to end
    }
  } last_turn{&lockstep_};
  if (!waitTurn()) return;
  Pose2D target;
  if (std::string why = accept(*first, &target); !why.empty()) return abort(why);
  // A robot must not drive on for a node that is gone (sender_ pings it while the goal runs).
  struct Running {
    MoveBaseLite* self;
    explicit Running(MoveBaseLite* s) : self(s) { set(true); }
    ~Running() { set(false); }
    void set(bool on) {
      self->sender_->setRunning(on);
      std::lock_guard<std::mutex> lock(self->mutex_);
      self->goal_running_ = on;
    }
  } running(this);
  if (!waitForMap()) return;
  nav::Navigator navigator(cfg_.navigator);
  navigator.setGoal(target, ros::Time::now().toSec());
  uint32_t collisions_at_start = collisionCount();
  const double dt = 1.0 / cfg_.controller_frequency;
  ros::Rate rate(cfg_.controller_frequency);
  bool warned_stale = false;

  for (bool first_cycle = true; ros::ok(); first_cycle = false) {
    if (!first_cycle) {
      if (lockstep_.enabled()) {
        lockstep_.endTurn(lockstep_.turnTime() + dt);
        if (!waitTurn()) break;
      } else {
        rate.sleep();
        if (!ros::ok()) break;
      }
    }
    if (server_->isPreemptRequested()) {
      if (!server_->isNewGoalAvailable()) {
        publishStop();
        server_->setPreempted(move_base_msgs::MoveBaseResult(), "Goal canceled");
        return;
      }
      // A new goal replaces this one without stopping, as with move_base.
      if (std::string why = accept(*server_->acceptNewGoal(), &target); !why.empty()) return abort(why);
      navigator.setGoal(target, ros::Time::now().toSec());
      collisions_at_start = collisionCount();
    }
    if (const std::string gone = sender_->goneSender(); !gone.empty())
      return abort("The node that sent this goal (" + gone + ") left the ROS graph: the goal was dropped");
    const ros::Time now = ros::Time::now();
    nav::Navigator::Step step;
    Pose2D pose;
    std::string why;
    Twist measured;
    ros::Time last_scan;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      measured = measured_;
      last_scan = last_scan_time_;
    }
    if (collisionCount() > collisions_at_start) return abort("The robot base reported a collision");
    const bool stale = last_scan.isZero() || (now - last_scan).toSec() > cfg_.scan_timeout;
    if (stale && !warned_stale)
      ROS_WARN("no fresh scan on %s: stopped until one arrives", scan_sub_.getTopic().c_str());
    warned_stale = stale;
    const bool have_pose = robotPose(&pose, &why);
    if (!have_pose) {
      ROS_WARN_THROTTLE(2.0, "no robot pose from tf: %s", why.c_str());
      step = navigator.hold(now.toSec(), "No robot pose from tf (" + why + ")");
    } else if (stale) {
      step = navigator.hold(now.toSec(), "No fresh laser scan on " + scan_sub_.getTopic());
    } else {
      updateCostmap(pose);
      std::lock_guard<std::mutex> lock(mutex_);
      step = navigator.step(*costmap_, pose, measured, now.toSec(), dt);
    }
    if (step.new_plan) publishPlan(navigator.path());
    if (step.outcome == nav::Navigator::Outcome::kAborted) return abort(step.text);
    if (step.outcome == nav::Navigator::Outcome::kSucceeded) {
      publishStop();
      server_->setSucceeded(move_base_msgs::MoveBaseResult(), step.text);
      return;
    }
    lockstep_.publish(cmd_pub_, boost::make_shared<geometry_msgs::Twist>(ros_conversions::toTwistMsg(step.cmd)));
    if (have_pose) publishFeedback(pose, now);
  }
  publishStop();
  if (server_->isActive()) server_->setAborted(move_base_msgs::MoveBaseResult(), "move_base_lite is shutting down");
}

uint32_t MoveBaseLite::collisionCount() {
  std::lock_guard<std::mutex> lock(mutex_);
  return collisions_;
}

}  // namespace assignment1
