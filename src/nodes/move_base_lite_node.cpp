// move_base_lite: a minimal stand-in for move_base. It serves move_base_msgs/MoveBase at
// /move_base, plans with A* on /map plus what the laser sees, and drives through cmd_vel.
// Swapping in the real navigation stack changes a launch file and nothing else.
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/UInt32.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "assignment1/nav/costmap.h"
#include "assignment1/nav/path_tracker.h"
#include "assignment1/nav/planner.h"
#include "param_reader.h"

namespace assignment1 {
namespace {

using move_base_msgs::MoveBaseAction;
using move_base_msgs::MoveBaseGoal;
using move_base_msgs::MoveBaseGoalConstPtr;
using Server = actionlib::SimpleActionServer<MoveBaseAction>;

struct Config {
  double controller_frequency = 20.0;
  double planner_patience = 5.0;
  double controller_patience = 15.0;
  double planner_frequency = 0.0;  // 0: plan on a new goal and when the path is blocked
  double scan_timeout = 1.0;       // s: an older scan is stale, the robot stops
  double map_timeout = 10.0;       // s: how long a goal waits for the first map
  double blocked_path_lookahead = 2.0;  // m of path checked against new obstacles
  double arc_check_margin = 0.15;  // m beyond the stopping distance that must stay clear
  double progress_distance = 0.05; // m or
  double progress_angle = 0.1;     // rad: moving this much counts as progress
  std::string global_frame = "map", robot_base_frame = "base_footprint";
  nav::CostmapConfig costmap;
  nav::PlannerConfig planner;
  nav::TrackerConfig tracker;
};

Config readConfig(ParamReader& p) {
  Config c;
  c.controller_frequency = p.number("controller_frequency", c.controller_frequency, 1.0, 1000.0);
  c.planner_patience = p.number("planner_patience", c.planner_patience, 0.0, 1e6);
  c.controller_patience = p.number("controller_patience", c.controller_patience, 0.0, 1e6);
  c.planner_frequency = p.number("planner_frequency", c.planner_frequency, 0.0, 100.0);
  c.scan_timeout = p.number("scan_timeout", c.scan_timeout, 0.01, 1e6);
  c.map_timeout = p.number("map_timeout", c.map_timeout, 0.0, 1e6);
  c.blocked_path_lookahead = p.number("blocked_path_lookahead", c.blocked_path_lookahead, 0.0, 100.0);
  c.arc_check_margin = p.number("arc_check_margin", c.arc_check_margin, 0.0, 10.0);
  c.global_frame = p.text("global_frame", c.global_frame);
  c.robot_base_frame = p.text("robot_base_frame", c.robot_base_frame);
  nav::CostmapConfig& m = c.costmap;
  m.robot_radius = p.number("robot_radius", m.robot_radius, 0.01, 10.0);
  m.inflation_radius = p.number("inflation_radius", m.inflation_radius, m.robot_radius, 20.0);
  m.cost_scaling = p.number("cost_scaling_factor", m.cost_scaling, 0.0, 1000.0);
  m.obstacle_range = p.number("obstacle_range", m.obstacle_range, 0.0, 100.0);
  m.raytrace_range = p.number("raytrace_range", m.raytrace_range, 0.0, 100.0);
  c.planner.cost_factor = p.number("cost_factor", c.planner.cost_factor, 0.0, 1000.0);
  nav::TrackerConfig& t = c.tracker;
  t.max_vel_x = p.number("max_vel_x", t.max_vel_x, 0.01, 10.0);
  t.min_vel_x = p.number("min_vel_x", t.min_vel_x, 0.0, t.max_vel_x);
  t.max_vel_theta = p.number("max_vel_theta", t.max_vel_theta, 0.01, 20.0);
  t.min_in_place_vel_theta = p.number("min_in_place_vel_theta", t.min_in_place_vel_theta, 0.0, t.max_vel_theta);
  t.acc_lim_x = p.number("acc_lim_x", t.acc_lim_x, 0.01, 100.0);
  t.acc_lim_theta = p.number("acc_lim_theta", t.acc_lim_theta, 0.01, 100.0);
  t.lookahead = p.number("lookahead", t.lookahead, 0.05, 10.0);
  t.rotate_in_place_angle = p.number("rotate_in_place_angle", t.rotate_in_place_angle, 0.0, kPi);
  t.xy_goal_tolerance = p.number("xy_goal_tolerance", t.xy_goal_tolerance, 0.001, 10.0);
  t.yaw_goal_tolerance = p.number("yaw_goal_tolerance", t.yaw_goal_tolerance, 0.001, kPi);
  return c;
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// move_base's own test: finite, not near zero length, and a rotation about the vertical only.
bool isPlanarQuaternion(const geometry_msgs::Quaternion& q) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) return false;
  tf2::Quaternion t(q.x, q.y, q.z, q.w);
  if (t.length2() < 1e-6) return false;
  t.normalize();
  const tf2::Vector3 up = tf2::Matrix3x3(t) * tf2::Vector3(0, 0, 1);
  return std::abs(up.z() - 1.0) < 1e-3;
}

class MoveBaseLite {
 public:
  MoveBaseLite(Config config)
      : cfg_(std::move(config)),
        pnh_("~"),
        listener_(tf_),
        server_(nh_, "move_base", [this](const MoveBaseGoalConstPtr& goal) { execute(goal); }, false) {
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    plan_pub_ = pnh_.advertise<nav_msgs::Path>("plan", 1, true);
    goal_pub_ = pnh_.advertise<geometry_msgs::PoseStamped>("current_goal", 1, true);
    own_goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
    map_sub_ = nh_.subscribe("map", 1, &MoveBaseLite::onMap, this);
    scan_sub_ = nh_.subscribe("scan", 1, &MoveBaseLite::onScan, this);
    odom_sub_ = nh_.subscribe("odom", 1, &MoveBaseLite::onOdom, this);
    collisions_sub_ = nh_.subscribe("collisions", 1, &MoveBaseLite::onCollisions, this);
    simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &MoveBaseLite::onSimpleGoal, this);
    server_.start();
  }

  ~MoveBaseLite() { publishStop(); }

 private:
  // ---- inputs ----
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    nav::StaticMap m;
    m.width = int(msg->info.width);
    m.height = int(msg->info.height);
    m.resolution = msg->info.resolution;
    m.origin = {msg->info.origin.position.x, msg->info.origin.position.y};
    m.cells = msg->data;
    if (m.width <= 0 || m.height <= 0 || !(m.resolution > 0) || m.cells.size() != size_t(m.width) * size_t(m.height)) {
      ROS_ERROR("ignoring a malformed map (%d x %d cells, %zu values, resolution %g)", m.width, m.height,
                m.cells.size(), m.resolution);
      return;
    }
    if (std::abs(yawOf(msg->info.origin.orientation)) > 1e-6) ROS_WARN("the map's origin is rotated; the rotation is ignored");
    std::lock_guard<std::mutex> lock(mutex_);
    costmap_ = std::make_unique<nav::Costmap>(m, cfg_.costmap);
    ROS_INFO("map received: %d x %d cells at %.3f m", m.width, m.height, m.resolution);
  }

  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_scan_ = msg;
    last_scan_time_ = ros::Time::now();
  }

  void onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    measured_ = {msg->twist.twist.linear.x, msg->twist.twist.angular.z};
  }

  void onCollisions(const std_msgs::UInt32::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    collisions_ = msg->data;
  }

  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    // As move_base does: a goal from RViz becomes a goal of the action server itself.
    move_base_msgs::MoveBaseActionGoal g;
    g.header.stamp = ros::Time::now();
    g.goal_id.stamp = g.header.stamp;
    g.goal.target_pose = *msg;
    own_goal_pub_.publish(g);
  }

  // Folds the newest scan into the obstacle layer, once tf knows where the laser was.
  void updateCostmap(const Pose2D& robot) {
    sensor_msgs::LaserScan::ConstPtr scan;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      scan = pending_scan_;
    }
    if (!scan || !costmap_) return;
    geometry_msgs::TransformStamped t;
    try {
      t = tf_.lookupTransform(cfg_.global_frame, scan->header.frame_id, scan->header.stamp);
    } catch (const tf2::TransformException&) {
      return;  // not yet: try again next cycle
    }
    const Pose2D laser{t.transform.translation.x, t.transform.translation.y, yawOf(t.transform.rotation)};
    std::vector<Vec2> ends;
    std::vector<bool> hits;
    ends.reserve(scan->ranges.size());
    for (size_t i = 0; i < scan->ranges.size(); ++i) {
      const float r = scan->ranges[i];
      const double bearing = scan->angle_min + double(i) * scan->angle_increment;
      const bool hit = std::isfinite(r) && r >= scan->range_min && r <= scan->range_max;
      if (!hit && !(std::isinf(r) && r > 0)) continue;  // NaN or too close: says nothing
      const double reach = hit ? r : cfg_.costmap.raytrace_range;
      ends.push_back(laser.transform(polarToCartesian(reach, bearing)));
      hits.push_back(hit);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    costmap_->updateFromScan(laser.position(), robot.position(), ends, hits);
    if (pending_scan_ == scan) pending_scan_.reset();
  }

  bool robotPose(Pose2D* pose, std::string* why) {
    try {
      const geometry_msgs::TransformStamped t = tf_.lookupTransform(cfg_.global_frame, cfg_.robot_base_frame, ros::Time(0));
      *pose = {t.transform.translation.x, t.transform.translation.y, yawOf(t.transform.rotation)};
      return true;
    } catch (const tf2::TransformException& e) {
      *why = e.what();
      return false;
    }
  }

  void publishStop() { cmd_pub_.publish(geometry_msgs::Twist()); }

  void publishPlan(const std::vector<Vec2>& path) {
    nav_msgs::Path msg;
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = cfg_.global_frame;
    for (const Vec2& p : path) {
      geometry_msgs::PoseStamped s;
      s.header = msg.header;
      s.pose.position.x = p.x;
      s.pose.position.y = p.y;
      s.pose.orientation.w = 1.0;
      msg.poses.push_back(s);
    }
    plan_pub_.publish(msg);
  }

  // ---- one goal, from acceptance to its end ----
  struct ActiveGoal {
    Pose2D target;
    ros::Time started, last_valid_plan, last_progress;
    Pose2D progress_pose;
    bool need_plan = true;
    uint32_t collisions_at_start = 0;
  };

  void abort(const std::string& why) {
    publishStop();
    ROS_WARN("goal aborted: %s", why.c_str());
    server_.setAborted(move_base_msgs::MoveBaseResult(), why);
  }

  // Validates and converts a goal into the global frame; "" on success, else the reason.
  std::string accept(const MoveBaseGoal& goal, ActiveGoal* active) {
    if (!isPlanarQuaternion(goal.target_pose.pose.orientation))
      return "Aborting on goal because it was sent with an invalid quaternion";
    if (!std::isfinite(goal.target_pose.pose.position.x) || !std::isfinite(goal.target_pose.pose.position.y))
      return "Aborting on goal because its position is not a finite number";
    geometry_msgs::PoseStamped in_map;
    try {
      in_map = tf_.transform(goal.target_pose, cfg_.global_frame, ros::Duration(1.0));
    } catch (const tf2::TransformException& e) {
      return "Failed to transform the goal pose from '" + goal.target_pose.header.frame_id + "' into the '" +
             cfg_.global_frame + "' frame: " + e.what();
    }
    active->target = {in_map.pose.position.x, in_map.pose.position.y, yawOf(in_map.pose.orientation)};
    const ros::Time now = ros::Time::now();
    active->started = active->last_valid_plan = active->last_progress = now;
    active->need_plan = true;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      active->collisions_at_start = collisions_;
    }
    goal_pub_.publish(in_map);
    return "";
  }

  bool waitForMap(ActiveGoal* active) {
    bool said = false;
    ros::Rate rate(cfg_.controller_frequency);
    while (ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (costmap_) return true;
      }
      if (!said) ROS_WARN("waiting for the map on %s", map_sub_.getTopic().c_str());
      said = true;
      if (server_.isPreemptRequested()) return false;
      if ((ros::Time::now() - active->started).toSec() > cfg_.map_timeout) {
        abort("No map received on " + map_sub_.getTopic() + " within " + std::to_string(int(cfg_.map_timeout)) + " s");
        return false;
      }
      rate.sleep();
    }
    return false;
  }

  void execute(const MoveBaseGoalConstPtr& first) {
    ActiveGoal active;
    if (std::string why = accept(*first, &active); !why.empty()) return abort(why);
    if (!waitForMap(&active)) {
      if (server_.isActive() && server_.isPreemptRequested()) {
        publishStop();
        server_.setPreempted();
      }
      return;
    }
    nav::PathTracker tracker(cfg_.tracker);
    const double dt = 1.0 / cfg_.controller_frequency;
    ros::Rate rate(cfg_.controller_frequency);
    ros::Time last_plan_time;
    bool warned_stale = false;

    while (ros::ok()) {
      if (server_.isPreemptRequested()) {
        if (!server_.isNewGoalAvailable()) {
          publishStop();
          server_.setPreempted(move_base_msgs::MoveBaseResult(), "Goal canceled");
          return;
        }
        // A new goal replaces this one without stopping, as move_base does.
        const MoveBaseGoalConstPtr next = server_.acceptNewGoal();
        if (std::string why = accept(*next, &active); !why.empty()) return abort(why);
        tracker = nav::PathTracker(cfg_.tracker);
      }
      const ros::Time now = ros::Time::now();
      Pose2D pose;
      std::string why;
      if (!robotPose(&pose, &why)) {
        publishStop();
        ROS_WARN_THROTTLE(2.0, "no robot pose from tf: %s", why.c_str());
        if ((now - active.last_progress).toSec() > cfg_.controller_patience)
          return abort("No robot pose from tf for " + std::to_string(int(cfg_.controller_patience)) + " s: " + why);
        rate.sleep();
        continue;
      }
      nav::Twist measured;
      uint32_t collisions;
      ros::Time last_scan;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        measured = measured_;
        collisions = collisions_;
        last_scan = last_scan_time_;
      }
      if (collisions > active.collisions_at_start) return abort("The robot base reported a collision");
      if (last_scan.isZero() || (now - last_scan).toSec() > cfg_.scan_timeout) {
        publishStop();
        tracker.stop();
        if (!warned_stale) ROS_WARN("no fresh scan on %s: stopped until one arrives", scan_sub_.getTopic().c_str());
        warned_stale = true;
        if ((now - active.last_progress).toSec() > cfg_.controller_patience)
          return abort("No laser scan for " + std::to_string(int(cfg_.controller_patience)) + " s (controller_patience)");
        rate.sleep();
        continue;
      }
      warned_stale = false;
      updateCostmap(pose);

      // Progress: moving or turning a little resets the controller's patience.
      if (norm(pose.position() - active.progress_pose.position()) > cfg_.progress_distance ||
          std::abs(normalizeAngle(pose.yaw - active.progress_pose.yaw)) > cfg_.progress_angle) {
        active.progress_pose = pose;
        active.last_progress = now;
      }

      {
        std::lock_guard<std::mutex> lock(mutex_);
        const nav::Costmap& cm = *costmap_;
        if (!active.need_plan && !tracker.path().empty() &&
            !nav::pathIsFree(cm, tracker.path(), tracker.progress(), cfg_.blocked_path_lookahead))
          active.need_plan = true;
        if (cfg_.planner_frequency > 0 && (now - last_plan_time).toSec() >= 1.0 / cfg_.planner_frequency)
          active.need_plan = true;
        if (active.need_plan) {
          const nav::PlanResult plan = nav::plan(cm, pose.position(), active.target.position(), cfg_.planner);
          last_plan_time = now;
          if (plan.status == nav::PlanResult::Status::kOk) {
            tracker.setPath(plan.path, active.target.yaw);
            active.last_valid_plan = now;
            active.need_plan = false;
            publishPlan(plan.path);
          } else if (plan.status == nav::PlanResult::Status::kGoalOutsideMap ||
                     (plan.status == nav::PlanResult::Status::kGoalBlocked && tracker.path().empty())) {
            // The map itself rules the goal out: no point in waiting.
            return abort(capitalised(plan.reason));
          } else if ((now - active.last_valid_plan).toSec() > cfg_.planner_patience) {
            return abort("Failed to find a valid plan within planner_patience (" + fixed(cfg_.planner_patience) +
                         " s): " + plan.reason);
          } else {
            publishStop();
            tracker.stop();
            rate.sleep();
            continue;
          }
        }
      }

      nav::Twist cmd = tracker.update(pose, measured, dt);
      if (tracker.phase() == nav::PathTracker::Phase::kReached) {
        publishStop();
        server_.setSucceeded(move_base_msgs::MoveBaseResult(), "Goal reached.");
        return;
      }
      bool clear;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        // The arc must be clear for as far as the robot needs to stop, plus a margin: a longer
        // look at a constant-curvature arc would leave the path it is following.
        const double stop_distance = cmd.v * cmd.v / (2.0 * cfg_.tracker.acc_lim_x) + cfg_.arc_check_margin;
        const double horizon = cmd.v > 1e-3 ? stop_distance / cmd.v : 0.0;
        clear = nav::trajectoryIsFree(*costmap_, pose, cmd, horizon, 0.05);
      }
      if (!clear) {
        // Something the plan did not know about is in the way: stop and plan around it.
        cmd = {};
        tracker.stop();
        active.need_plan = true;
      }
      if ((now - active.last_progress).toSec() > cfg_.controller_patience)
        return abort("The robot made no progress for " + fixed(cfg_.controller_patience) + " s (controller_patience)");

      geometry_msgs::Twist out;
      out.linear.x = cmd.v;
      out.angular.z = cmd.w;
      cmd_pub_.publish(out);
      move_base_msgs::MoveBaseFeedback feedback;
      feedback.base_position.header.stamp = now;
      feedback.base_position.header.frame_id = cfg_.global_frame;
      feedback.base_position.pose.position.x = pose.x;
      feedback.base_position.pose.position.y = pose.y;
      feedback.base_position.pose.orientation.z = std::sin(0.5 * pose.yaw);
      feedback.base_position.pose.orientation.w = std::cos(0.5 * pose.yaw);
      server_.publishFeedback(feedback);
      rate.sleep();
    }
    publishStop();
    if (server_.isActive()) server_.setAborted(move_base_msgs::MoveBaseResult(), "move_base_lite is shutting down");
  }

  static std::string capitalised(std::string s) {
    if (!s.empty()) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
    return s;
  }
  static std::string fixed(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return text;
  }

  Config cfg_;
  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  Server server_;
  ros::Publisher cmd_pub_, plan_pub_, goal_pub_, own_goal_pub_;
  ros::Subscriber map_sub_, scan_sub_, odom_sub_, collisions_sub_, simple_goal_sub_;

  std::mutex mutex_;  // guards what the callbacks write and the control loop reads
  std::unique_ptr<nav::Costmap> costmap_;
  sensor_msgs::LaserScan::ConstPtr pending_scan_;
  ros::Time last_scan_time_;
  nav::Twist measured_;
  uint32_t collisions_ = 0;
};

}  // namespace
}  // namespace assignment1

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "move_base");
  ros::NodeHandle pnh("~");
  assignment1::ParamReader params(pnh);
  const assignment1::Config cfg = assignment1::readConfig(params);
  if (!params.problems().empty()) {
    for (const std::string& p : params.problems()) ROS_FATAL("bad parameter %s", p.c_str());
    return 1;
  }
  assignment1::MoveBaseLite node(cfg);
  ros::spin();
  return 0;
}
