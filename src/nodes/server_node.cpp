// server: the mission's action server (action/Info.action at /assignment1). It drives through
// the corridor with the laser control law, hands Pose_B to move_base, forwards its progress,
// and at Pose_B finds the cylindrical tables in the laser scan. Only standard topics, actions
// and tf: it runs the same against the simulator and against Tiago with the real move_base.
#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>

#include "assignment1/InfoAction.h"
#include "assignment1/mission/cluster_plot.h"
#include "assignment1/mission/corridor_law.h"
#include "assignment1/mission/table_detector.h"
#include "conversions.h"
#include "param_reader.h"

namespace assignment1 {
namespace {

using Server = actionlib::SimpleActionServer<InfoAction>;
using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

// The report's feedback, word for word, in the order it is sent.
const char* const kStartedLaw = "The robot started moving using the motion control law";
const char* const kCorridorEnd = "The robot has reached the end of the corridor";
const char* const kStartedMoveBase = "The robot started moving using move_base";
const char* const kArrived = "The robot has arrived at the goal location and it stopped";
const char* const kStartingDetection = "The robot is starting the detection of the obstacles";
const char* const kFinishedDetection = "The robot has finished the detection of the obstacles";

struct Config {
  mission::CorridorLawConfig law;
  mission::CorridorEndConfig corridor_end;
  mission::DetectorConfig detector;
  int detection_scans = 5;
  std::string result_frame = "base_link", global_frame = "map";
  double scan_timeout = 2.0, move_base_timeout = 10.0;
  double corridor_time_limit = 200.0, navigation_time_limit = 300.0, detection_time_limit = 10.0;
  double progress_period = 1.0;
  double feedback_grace = 0.2;  // wall s between the last feedback line and the result
  std::string plot_path;
  mission::PlotConfig plot;
  std::string move_base_action = "move_base";
};

std::string defaultPlotPath() {
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  const std::string dir = ros_home ? ros_home : std::string(home ? home : "/tmp") + "/.ros";
  return dir + "/assignment1_clusters.png";
}

Config readConfig(ParamReader& p) {
  Config c;
  mission::CorridorLawConfig& l = c.law;
  const std::string law_mode = p.text("control_law_mode", "centering");
  if (law_mode == "report") l.mode = mission::CorridorLawConfig::Mode::kReport;
  else if (law_mode != "centering") p.problem("control_law_mode", "must be 'centering' or 'report', got '" + law_mode + "'");
  l.linear_velocity = p.number("linear_velocity", l.linear_velocity, 0.0, 2.0);
  l.kp = p.number("kp", l.kp, -100.0, 100.0);
  l.kd = p.number("kd", l.kd, -100.0, 100.0);
  l.ignored_beams = p.integer("ignored_beams", l.ignored_beams, 0, 10000);
  l.collision_x = p.number("collision_x", l.collision_x, 0.0, 10.0);
  l.collision_y = p.number("collision_y", l.collision_y, 0.0, 10.0);
  l.avoidance_gain = p.number("avoidance_gain", l.avoidance_gain, 0.0, 100.0);
  l.centering_gain = p.number("centering_gain", l.centering_gain, 0.0, 100.0);
  l.heading_gain = p.number("heading_gain", l.heading_gain, 0.0, 100.0);
  l.max_goal_angle = p.number("max_goal_angle", l.max_goal_angle, 0.0, kPi);
  l.max_angular_velocity = p.number("max_angular_velocity", l.max_angular_velocity, 0.0, 10.0);
  l.side_sector_min = p.number("side_sector_min", l.side_sector_min, 0.0, kPi);
  l.side_sector_max = p.number("side_sector_max", l.side_sector_max, l.side_sector_min, kPi);
  mission::CorridorEndConfig& e = c.corridor_end;
  e.near = p.number("corridor_near", e.near, 0.0, 100.0);
  e.far = p.number("corridor_far", e.far, e.near, 100.0);
  e.enter_scans = p.integer("corridor_enter_scans", e.enter_scans, 1, 100000);
  e.exit_scans = p.integer("corridor_exit_scans", e.exit_scans, 1, 100000);
  e.ignored_beams = l.ignored_beams;
  e.side_sector_min = l.side_sector_min;
  e.side_sector_max = l.side_sector_max;
  mission::DetectorConfig& d = c.detector;
  const std::string det_mode = p.text("detector_mode", "circle_fit");
  if (det_mode == "report") d.mode = mission::DetectorConfig::Mode::kReport;
  else if (det_mode != "circle_fit") p.problem("detector_mode", "must be 'circle_fit' or 'report', got '" + det_mode + "'");
  d.ignored_beams = l.ignored_beams;
  d.eps = p.number("eps", d.eps, 1e-3, 100.0);
  d.min_points = p.integer("min_points", d.min_points, 1, 10000);
  d.variance_threshold = p.number("variance_threshold", d.variance_threshold, 0.0, 100.0);
  d.jump_distance = p.number("jump_distance", d.jump_distance, 1e-3, 10.0);
  d.jump_ratio = p.number("jump_ratio", d.jump_ratio, 1.0, 1000.0);
  d.min_segment_points = p.integer("min_segment_points", d.min_segment_points, 3, 10000);
  d.table_radius = p.number("table_radius", d.table_radius, 1e-3, 10.0);
  d.radius_tolerance = p.number("radius_tolerance", d.radius_tolerance, 0.0, 10.0);
  d.max_residual = p.number("max_residual", d.max_residual, 0.0, 1.0);
  d.max_range = p.number("max_detection_range", d.max_range, 0.1, 100.0);
  c.detection_scans = p.integer("detection_scans", c.detection_scans, 1, 100);
  c.result_frame = p.text("result_frame", c.result_frame);
  c.global_frame = p.text("global_frame", c.global_frame);
  c.scan_timeout = p.number("scan_timeout", c.scan_timeout, 0.01, 1e6);
  c.move_base_timeout = p.number("move_base_timeout", c.move_base_timeout, 0.0, 1e6);
  c.corridor_time_limit = p.number("corridor_time_limit", c.corridor_time_limit, 0.0, 1e6);
  c.navigation_time_limit = p.number("navigation_time_limit", c.navigation_time_limit, 0.0, 1e6);
  c.detection_time_limit = p.number("detection_time_limit", c.detection_time_limit, 0.0, 1e6);
  c.progress_period = p.number("progress_period", c.progress_period, 1.0, 1e6);
  c.feedback_grace = p.number("feedback_grace", c.feedback_grace, 0.0, 10.0);
  c.plot_path = p.text("plot_path", defaultPlotPath());
  c.plot.size = p.integer("plot_size", c.plot.size, 50, 5000);
  c.plot.range = p.number("plot_range", c.plot.range, 0.5, 100.0);
  c.move_base_action = p.text("move_base_action", c.move_base_action);
  return c;
}

std::string fixed(double v, int digits = 1) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

// Why a goal cannot run ("" when it can).
std::string goalProblem(const InfoGoal& g) {
  const std::pair<const char*, float> fields[] = {{"pose_B_x", g.pose_B_x}, {"pose_B_y", g.pose_B_y}, {"pose_B_yaw", g.pose_B_yaw}};
  for (const auto& [name, value] : fields)
    if (!std::isfinite(value)) return std::string("Invalid goal: ") + name + " is " + std::to_string(value) + ", not a finite number";
  return "";
}

// A stage ended early: the text for the client, and whether it was a cancel/preemption.
struct Stop {
  bool preempted = false;
  std::string why;
  static Stop preempt() { return {true, "Preempted"}; }
  static Stop abort(std::string w) { return {false, std::move(w)}; }
};

class MissionServer {
 public:
  explicit MissionServer(Config config)
      : cfg_(std::move(config)),
        pnh_("~"),
        listener_(tf_),
        move_base_(cfg_.move_base_action, true),
        server_(nh_, "assignment1", [this](const InfoGoalConstPtr& goal) { execute(goal); }, false) {
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    image_pub_ = pnh_.advertise<sensor_msgs::Image>("clusters_image", 1, true);
    markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("tables", 1, true);
    scan_sub_ = nh_.subscribe("scan", 5, &MissionServer::onScan, this);
    // Clients print the frame of the positions they get: it lives beside the action.
    nh_.setParam("assignment1/result_frame", cfg_.result_frame);
    nh_.setParam("assignment1/cluster_image", cfg_.plot_path);
    server_.start();
    ROS_INFO("mission server ready at %s (control law: %s, detector: %s, results in %s)",
             nh_.resolveName("assignment1").c_str(),
             cfg_.law.mode == mission::CorridorLawConfig::Mode::kReport ? "report" : "centering",
             cfg_.detector.mode == mission::DetectorConfig::Mode::kReport ? "report" : "circle_fit",
             cfg_.result_frame.c_str());
  }

 private:
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    if (!std::isfinite(msg->angle_min) || !std::isfinite(msg->angle_increment) || msg->ranges.empty()) {
      ROS_WARN_THROTTLE(5.0, "ignoring a malformed scan (non-finite angles or no ranges)");
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_scan_ = msg;
      ++scan_count_;
    }
    scan_cv_.notify_all();
  }

  // The next scan after `*seen`, or null when none comes within scan_timeout of sim time.
  sensor_msgs::LaserScan::ConstPtr nextScan(uint64_t* seen) {
    const ros::Time deadline = ros::Time::now() + ros::Duration(cfg_.scan_timeout);
    std::unique_lock<std::mutex> lock(mutex_);
    while (scan_count_ == *seen) {
      if (!ros::ok() || ros::Time::now() > deadline || server_.isPreemptRequested()) return nullptr;
      scan_cv_.wait_for(lock, std::chrono::milliseconds(20));
    }
    *seen = scan_count_;
    return latest_scan_;
  }

  uint64_t scanCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return scan_count_;
  }

  static mission::Scan toScan(const sensor_msgs::LaserScan& m) {
    mission::Scan s;
    s.angle_min = m.angle_min;
    s.angle_increment = m.angle_increment;
    s.range_min = m.range_min;
    s.range_max = m.range_max;
    s.ranges = m.ranges;
    return s;
  }

  void feedback(const std::string& status) {
    ROS_INFO("%s", status.c_str());
    InfoFeedback f;
    f.status = status;
    server_.publishFeedback(f);
  }

  void stopRobot() { cmd_pub_.publish(geometry_msgs::Twist()); }

  Stop noScan() {
    if (server_.isPreemptRequested()) return Stop::preempt();
    return Stop::abort("No laser scan on " + scan_sub_.getTopic() + " for " + fixed(cfg_.scan_timeout) + " s");
  }

  // ---- stage 1: the corridor ----
  bool corridor(Stop* stop) {
    feedback(kStartedLaw);
    mission::CorridorLaw law(cfg_.law);
    mission::CorridorEndDetector end(cfg_.corridor_end);
    const ros::Time started = ros::Time::now();
    uint64_t seen = scanCount();
    while (ros::ok()) {
      const sensor_msgs::LaserScan::ConstPtr msg = nextScan(&seen);
      if (!msg) {
        stopRobot();
        *stop = noScan();
        return false;
      }
      if ((ros::Time::now() - started).toSec() > cfg_.corridor_time_limit) {
        stopRobot();
        *stop = Stop::abort("The robot did not reach the end of the corridor within " + fixed(cfg_.corridor_time_limit) +
                            " s (corridor_time_limit)");
        return false;
      }
      const mission::Scan scan = toScan(*msg);
      if (end.update(scan)) break;
      const mission::CorridorCommand cmd = law.update(scan);
      geometry_msgs::Twist out;
      out.linear.x = cmd.linear;
      out.angular.z = cmd.angular;
      cmd_pub_.publish(out);
    }
    stopRobot();
    feedback(kCorridorEnd);
    return true;
  }

  // ---- stage 2: move_base to Pose_B ----
  bool navigate(const InfoGoal& goal, Stop* stop) {
    if (!move_base_.waitForServer(ros::Duration(cfg_.move_base_timeout))) {
      *stop = Stop::abort("No move_base action server at " + nh_.resolveName(cfg_.move_base_action) + " within " +
                          fixed(cfg_.move_base_timeout) + " s");
      return false;
    }
    feedback(kStartedMoveBase);
    move_base_msgs::MoveBaseGoal mb;
    mb.target_pose.header.frame_id = cfg_.global_frame;
    mb.target_pose.header.stamp = ros::Time::now();
    mb.target_pose.pose.position.x = goal.pose_B_x;
    mb.target_pose.pose.position.y = goal.pose_B_y;
    mb.target_pose.pose.orientation = toQuaternion(goal.pose_B_yaw);
    ros::Time last_progress;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      remaining_ = -1.0;
    }
    // The callback may still run after this goal is over: it only touches members.
    const Vec2 target{goal.pose_B_x, goal.pose_B_y};
    move_base_.sendGoal(
        mb, MoveBaseClient::SimpleDoneCallback(), MoveBaseClient::SimpleActiveCallback(),
        [this, target](const move_base_msgs::MoveBaseFeedbackConstPtr& f) {
          std::lock_guard<std::mutex> lock(mutex_);
          remaining_ = norm(Vec2{f->base_position.pose.position.x, f->base_position.pose.position.y} - target);
        });
    const ros::Time started = ros::Time::now();
    for (ros::Rate rate(20.0); ros::ok(); rate.sleep()) {
      if (server_.isPreemptRequested()) {
        move_base_.cancelGoal();
        stopRobot();
        *stop = Stop::preempt();
        return false;
      }
      const actionlib::SimpleClientGoalState state = move_base_.getState();
      if (state.isDone()) {
        if (state == actionlib::SimpleClientGoalState::SUCCEEDED) break;
        stopRobot();
        *stop = Stop::abort("move_base did not reach Pose_B (" + state.toString() +
                            (state.getText().empty() ? std::string(")") : "): " + state.getText()));
        return false;
      }
      const ros::Time now = ros::Time::now();
      if ((now - started).toSec() > cfg_.navigation_time_limit) {
        move_base_.cancelGoal();
        stopRobot();
        *stop = Stop::abort("move_base did not reach Pose_B within " + fixed(cfg_.navigation_time_limit) +
                            " s (navigation_time_limit)");
        return false;
      }
      double left;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        left = remaining_;
      }
      if (left >= 0.0 && (last_progress.isZero() || (now - last_progress).toSec() >= cfg_.progress_period)) {
        feedback("Distance to Pose_B: " + fixed(left, 2) + " m");
        last_progress = now;
      }
    }
    stopRobot();
    feedback(kArrived);
    return true;
  }

  // ---- stage 3: the tables ----
  bool detect(InfoResult* result, Stop* stop) {
    feedback(kStartingDetection);
    const ros::Time started = ros::Time::now();
    std::vector<mission::Scan> scans;
    sensor_msgs::LaserScan::ConstPtr first;
    uint64_t seen = scanCount();  // only scans taken after arrival, at standstill
    while (int(scans.size()) < cfg_.detection_scans) {
      const sensor_msgs::LaserScan::ConstPtr msg = nextScan(&seen);
      if (!msg) {
        *stop = noScan();
        return false;
      }
      if ((ros::Time::now() - started).toSec() > cfg_.detection_time_limit) {
        *stop = Stop::abort("The detection did not finish within " + fixed(cfg_.detection_time_limit) +
                            " s (detection_time_limit)");
        return false;
      }
      if (first && (msg->ranges.size() != first->ranges.size() || msg->header.frame_id != first->header.frame_id))
        continue;  // a different laser: keep the scans comparable
      if (!first) first = msg;
      scans.push_back(toScan(*msg));
    }
    const mission::Detection detection = mission::detectTables(mission::averageScans(scans), cfg_.detector);

    // The positions, in the laser frame, into result_frame at the first scan's stamp.
    geometry_msgs::TransformStamped t;
    try {
      t = tf_.lookupTransform(cfg_.result_frame, first->header.frame_id, first->header.stamp, ros::Duration(1.0));
    } catch (const tf2::TransformException& e) {
      *stop = Stop::abort("Cannot express the tables in '" + cfg_.result_frame + "': " + e.what());
      return false;
    }
    const Pose2D laser = toPose2D(t.transform);
    for (size_t i = 0; i < detection.tables.size(); ++i) {
      const Vec2 p = laser.transform(detection.tables[i]);
      result->obstacles_positions_x.push_back(float(p.x));
      result->obstacles_positions_y.push_back(float(p.y));
      ROS_INFO("table %zu at (%.3f, %.3f) in %s", i + 1, p.x, p.y, cfg_.result_frame.c_str());
    }
    publishPictures(detection, *first, laser);
    feedback(kFinishedDetection);
    return true;
  }

  void publishPictures(const mission::Detection& detection, const sensor_msgs::LaserScan& scan, const Pose2D& laser) {
    const cv::Mat img = mission::plotClusters(detection, cfg_.plot);
    try {
      if (cv::imwrite(cfg_.plot_path, img)) ROS_INFO("cluster image written to %s", cfg_.plot_path.c_str());
      else ROS_WARN("could not write the cluster image to %s", cfg_.plot_path.c_str());
    } catch (const cv::Exception& e) {
      ROS_WARN("could not write the cluster image to %s: %s", cfg_.plot_path.c_str(), e.what());
    }
    sensor_msgs::Image msg;
    msg.header = scan.header;
    msg.height = uint32_t(img.rows);
    msg.width = uint32_t(img.cols);
    msg.encoding = "bgr8";
    msg.step = uint32_t(img.cols * 3);
    msg.data.assign(img.data, img.data + img.total() * img.elemSize());
    image_pub_.publish(msg);

    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.markers.push_back(clear);
    int id = 0;
    for (const mission::Cluster& c : detection.clusters) {
      if (!c.is_table) continue;
      const Vec2 p = laser.transform(c.center);
      visualization_msgs::Marker m;
      m.header.frame_id = cfg_.result_frame;
      m.header.stamp = scan.header.stamp;
      m.ns = "tables";
      m.id = id++;
      m.type = visualization_msgs::Marker::CYLINDER;
      m.pose.position.x = p.x;
      m.pose.position.y = p.y;
      m.pose.position.z = 0.4;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = 2.0 * (c.radius > 0 ? c.radius : cfg_.detector.table_radius);
      m.scale.z = 0.8;
      m.color.r = 1.0f;
      m.color.g = 0.6f;
      m.color.a = 0.8f;
      markers.markers.push_back(m);
      m.ns = "labels";
      m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
      m.text = std::to_string(id);
      m.pose.position.z = 1.0;
      m.scale.z = 0.3;
      m.color.r = m.color.g = m.color.b = 1.0f;
      markers.markers.push_back(m);
    }
    markers_pub_.publish(markers);
  }

  void execute(const InfoGoalConstPtr& goal) {
    if (std::string why = goalProblem(*goal); !why.empty()) {
      ROS_WARN("%s", why.c_str());
      server_.setAborted(InfoResult(), why);
      return;
    }
    ROS_INFO("new goal: Pose_B (%.3f, %.3f, %.3f rad), control law %s", goal->pose_B_x, goal->pose_B_y, goal->pose_B_yaw,
             goal->motion_control_law ? "on" : "off");
    Stop stop;
    InfoResult result;
    const bool ok = (!goal->motion_control_law || corridor(&stop)) && navigate(*goal, &stop) && detect(&result, &stop);
    if (ok) {
      // Feedback and result travel on separate topics, and actionlib clients drop feedback
      // that arrives after the result: give the last line time to get there first.
      ros::WallDuration(cfg_.feedback_grace).sleep();
      server_.setSucceeded(result, "Found " + std::to_string(result.obstacles_positions_x.size()) + " tables (" +
                                       cfg_.result_frame + " frame)");
    } else if (stop.preempted) {
      stopRobot();
      server_.setPreempted(InfoResult(), "Canceled");
    } else {
      stopRobot();
      ROS_WARN("goal aborted: %s", stop.why.c_str());
      server_.setAborted(InfoResult(), stop.why);
    }
  }

  Config cfg_;
  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  MoveBaseClient move_base_;
  Server server_;
  ros::Publisher cmd_pub_, image_pub_, markers_pub_;
  ros::Subscriber scan_sub_;

  std::mutex mutex_;
  std::condition_variable scan_cv_;
  sensor_msgs::LaserScan::ConstPtr latest_scan_;
  uint64_t scan_count_ = 0;
  double remaining_ = -1.0;  // straight-line distance to Pose_B from move_base's feedback; -1: none yet
};

}  // namespace
}  // namespace assignment1

int main(int argc, char** argv) {
  setvbuf(stdout, nullptr, _IOLBF, 0);
  ros::init(argc, argv, "server");
  ros::NodeHandle pnh("~");
  assignment1::ParamReader params(pnh);
  const assignment1::Config cfg = assignment1::readConfig(params);
  if (params.failed()) return 1;
  assignment1::MissionServer server(cfg);
  ros::AsyncSpinner spinner(2);  // callbacks keep flowing while a goal's thread waits
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
