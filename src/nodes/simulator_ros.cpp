#include "simulator_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/callback_queue.h>
#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/UInt32.h>
#include <boost/make_shared.hpp>

#include <algorithm>
#include <csignal>
#include <sstream>

#include "assignment1/ros/conversions.h"
#include "assignment1/sim/map_file.h"
#include "assignment1/sim/occupancy_grid.h"

namespace assignment1 {

namespace {

volatile std::sig_atomic_t g_stop = 0;  // set by requestStop (SIGINT): finish the step, report, shut down

// With use_sim_time, roscpp subscribes every node to /clock, this one too; handing each of
// its own ticks back to itself costs 40 % of its speed at real_time_factor 0. So this node's
// time subscription is remapped to a topic nobody publishes (unless the user remapped clock),
// it sets its own time as it ticks, and its publisher keeps the real name.
constexpr const char* kOwnClock = "/simulator_own_clock_unused";

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, const Pose2D& p,
                                          double z, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform = ros_conversions::toTransformMsg(p);
  t.transform.translation.z = z;
  return t;
}

}  // namespace

ros::M_string simulatorRemappings(int argc, char** argv) {
  ros::M_string remappings;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const size_t pos = arg.find(":=");
    if (pos != std::string::npos) remappings[arg.substr(0, pos)] = arg.substr(pos + 2);
  }
  if (!remappings.count("clock") && !remappings.count("/clock")) remappings["/clock"] = kOwnClock;
  return remappings;
}

SimulatorNode::SimulatorNode(SimulatorConfig config, std::unique_ptr<sim::Simulation> sim)
    : cfg_(std::move(config)), sim_(std::move(sim)), pnh_("~"), twist_mux_(sim::tiagoTwistMux()) {
  // The real /clock, past the global remapping that keeps this node off its own ticks.
  clock_pub_ = ros::NodeHandle("", {{ros::names::resolve(kOwnClock, false), "/clock"}})
                   .advertise<rosgraph_msgs::Clock>(kOwnClock, 10);
  // In lockstep this node runs ahead of a participant between its turns, in bursts (a whole
  // corridor stage ahead of an idle move_base on a loaded machine), and a turn waits for every
  // message counted: the queues are deep (sim::kLockstepPublisherQueue; tf2_ros's broadcaster
  // would hold 100).
  const uint32_t queue = sim::publisherQueue(cfg_.lockstep, 10);
  // TIAGo's base laser: Gazebo publishes scan_raw; the course's navigation copies it to scan
  // (its filter chain is empty in the public simulation).
  scan_raw_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan_raw", queue);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", queue);
  robot_pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("robot_pose", queue);
  amcl_pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("amcl_pose", queue, /*latch=*/true);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", queue);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("base_pose_ground_truth", queue);
  tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", sim::publisherQueue(cfg_.lockstep, 100));
  static_tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf_static", 100, /*latch=*/true);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
  collisions_pub_ =
      pnh_.advertise<std_msgs::UInt32>("collisions", sim::publisherQueue(cfg_.lockstep, 1), /*latch=*/true);
  std::set<std::string> cmd_topics;
  for (size_t i = 0; i < twist_mux_.inputs().size(); ++i) {
    const boost::function<void(const ros::MessageEvent<geometry_msgs::Twist const>&)> cb =
        [this, i](const ros::MessageEvent<geometry_msgs::Twist const>& e) { onCmdVel(i, e); };
    cmd_subs_.push_back(nh_.subscribe<geometry_msgs::Twist>(twist_mux_.inputs()[i].topic, 100, cb, ros::VoidConstPtr(),
                                                            ros::TransportHints().tcpNoDelay()));
    cmd_topics.insert(cmd_subs_.back().getTopic());
  }
  if (cfg_.lockstep) {
    lockstep_ = std::make_unique<sim::LockstepScheduler>(ros::this_node::getName(), cmd_topics);
    report_sub_ =
        nh_.subscribe("lockstep/report", 0, &SimulatorNode::onLockstepReport, this, ros::TransportHints().tcpNoDelay());
  }
  reset_srv_ = pnh_.advertiseService("reset", &SimulatorNode::onReset, this);
  set_pose_srv_ = pnh_.advertiseService("set_pose", &SimulatorNode::onSetPose, this);
  odom_every_ = std::max<int64_t>(1, std::llround(1.0 / (cfg_.odom_rate * sim_->config().step)));
}

void SimulatorNode::requestStop() { g_stop = 1; }
bool SimulatorNode::stopRequested() { return g_stop != 0; }

int SimulatorNode::run() {
  // Before the first /clock: participants whose ~lockstep is auto read it once time is valid.
  // Deleted on the way out (a simulator killed outright leaves it: the next one sets it again).
  nh_.setParam(sim::kLockstepEnabledParam, cfg_.lockstep);
  publishClock();
  publishStatic();
  try {
    publishMap();  // ~map_resolution and ~start_* can still ask for a map too large to allocate
  } catch (const sim::WorldError& e) {
    ROS_FATAL("%s", e.what());
    nh_.deleteParam(sim::kLockstepEnabledParam);
    ros::shutdown();
    return 1;
  }
  publishCollisions();
  publishOdometry();
  const ros::WallTime wall0 = ros::WallTime::now();
  double sim0 = sim_->time();
  ros::WallTime anchor = wall0;
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  int64_t step = 0;
  bool idle_paced = false;  // lockstep, nobody asking for time: paced at ~lockstep_idle_rtf
  double paced_at = cfg_.real_time_factor;
  while (ros::ok() && !g_stop) {
    queue->callAvailable();
    if (lockstep_) {
      if (!settleInstant()) break;
      // Time 0 means "no time yet" to ROS (actionlib clients wait for more): stand still after
      // the first step, which no participant can have asked anything of. Nobody asking for
      // time, it still runs until the base is at rest and the odometry out says so: a stop
      // command (a cancelled goal's) or anyone's cmd_vel takes effect.
      // With ~lockstep_idle_rtf, time that no participant asks for runs paced instead, for the
      // nodes that take no part (a server of the user's waits for scans, sleeps in sim time).
      const bool nobody = !lockstep_->timeNeeded();
      idle_paced = nobody && cfg_.lockstep_idle_rtf > 0.0;
      const bool idle = nobody && !idle_paced && sim_->atRest() && rest_sent_;
      if ((idle || !waitingFor().empty()) && sim_->time() > 0.0) {
        if (!standStill()) break;
        anchor = ros::WallTime::now();  // no racing to catch up after standing still
        sim0 = sim_->time();
        continue;
      }
      said_standing_ = false;
      standing_since_ = ros::WallTime();
      published_now_.clear();
    }
    const sim::StepEvents ev = sim_->step();
    ++step;
    // In lockstep every node would receive 100 ticks per sim second that nothing waits for:
    // there /clock goes out at each turn's instant, and 0.1 s of sim time after the last.
    if (!lockstep_ || idle_paced || (now() - clock_sent_).toSec() > 0.1 - 1e-6)
      publishClock();
    else
      setOwnTime();
    if (lockstep_) {
      // The first turn due at this instant hears of it before the instant's data, which it
      // waits for: its wake-up overlaps their transfer.
      std::set<std::string> coming;
      if (!ev.collision.empty()) coming.insert(collisions_pub_.getTopic());
      if (step % odom_every_ == 0) {
        coming.insert({odom_pub_.getTopic(), truth_pub_.getTopic(), "/tf", robot_pose_pub_.getTopic()});
        if (amclDue()) coming.insert(amcl_pose_pub_.getTopic());
      }
      if (ev.scan_ready) coming.insert({scan_pub_.getTopic(), scan_raw_pub_.getTopic()});
      if (const std::string turn = lockstep_->nextTurn(sim_->time(), coming); !turn.empty()) publishTick(turn, coming);
    }
    if (!ev.collision.empty()) {
      ROS_WARN("collision with %s at (%.3f, %.3f): the robot stopped at contact (%u so far)", ev.collision.c_str(),
               sim_->pose().x, sim_->pose().y, sim_->collisions());
      publishCollisions();
    }
    if (step % odom_every_ == 0) publishOdometry();
    if (ev.scan_ready) publishScan();
    const double rtf = idle_paced ? cfg_.lockstep_idle_rtf : cfg_.real_time_factor;
    if (rtf != paced_at) {  // a new pace counts from here
      paced_at = rtf;
      anchor = ros::WallTime::now();
      sim0 = sim_->time();
    }
    if (rtf > 0.0) {
      // Pace against the wall clock; after a stall, re-anchor instead of racing to catch up.
      const ros::WallTime due = anchor + ros::WallDuration((sim_->time() - sim0) / rtf);
      const ros::WallTime now = ros::WallTime::now();
      if (due > now)
        (due - now).sleep();
      else if ((now - due).toSec() > 1.0) {
        anchor = now;
        sim0 = sim_->time();
      }
    }
  }
  const double wall = (ros::WallTime::now() - wall0).toSec();
  ROS_INFO("simulated %.1f s in %.1f s of wall time (%.1fx real time), %u collisions", sim_->time(), wall,
           wall > 0 ? sim_->time() / wall : 0.0, sim_->collisions());
  nh_.deleteParam(sim::kLockstepEnabledParam);
  if (on_stopped_) on_stopped_();
  ros::shutdown();
  return 0;
}

void SimulatorNode::onCmdVel(size_t input, const ros::MessageEvent<geometry_msgs::Twist const>& event) {
  if (lockstep_) lockstep_->onReceived(cmd_subs_[input].getTopic(), event.getPublisherName());
  const geometry_msgs::Twist::ConstPtr& msg = event.getConstMessage();
  if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z)) {
    ROS_WARN_THROTTLE(5.0, "ignoring a cmd_vel that is not finite (linear.x %f, angular.z %f)", msg->linear.x,
                      msg->angular.z);
    return;
  }
  // TIAGo's twist_mux: a command that a higher-priority input overrides never reaches the base.
  if (twist_mux_.accept(input, sim_->time())) sim_->command(ros_conversions::toTwist(*msg));
}

bool SimulatorNode::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  sim_->reset();
  ROS_INFO("reset to the start pose (%.3f, %.3f, %.3f)", sim_->pose().x, sim_->pose().y, sim_->pose().yaw);
  publishOdometry();
  return true;
}

bool SimulatorNode::onSetPose(SetPose::Request& req, SetPose::Response& res) {
  res.message = sim_->teleport({req.x, req.y, req.yaw});
  res.success = res.message.empty();
  if (res.success) {
    res.message = "moved";
    publishOdometry();
  } else {
    ROS_WARN("set_pose refused: %s", res.message.c_str());
  }
  return true;
}

void SimulatorNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = now();
  clock_pub_.publish(c);
  clock_sent_ = c.clock;
  setOwnTime();
}

void SimulatorNode::setOwnTime() {
  if (ros::Time::isSimTime()) ros::Time::setNow(now());  // this node's own time, without a round trip
}

void SimulatorNode::publishStatic() {
  const sim::LaserConfig& l = sim_->config().laser;
  tf2_msgs::TFMessage m;
  m.transforms = {transform(cfg_.frames.base_footprint, cfg_.frames.base_link, {}, cfg_.base_link_height, now()),
                  transform(cfg_.frames.base_link, cfg_.frames.laser, {l.mount_x, l.mount_y, 0.0},
                            l.height - cfg_.base_link_height, now())};
  static_tf_pub_.publish(m);
  published("/tf_static");
}

void SimulatorNode::publishMap() {
  // The world's in_map entries, or a map of the user's (made with SLAM, say): the world file
  // still gives the physics and the laser.
  nav_msgs::OccupancyGrid m = ros_conversions::toOccupancyGridMsg(
      cfg_.map_file.empty() ? sim::rasterise(sim_->world(), cfg_.map_resolution, cfg_.map_margin)
                            : sim::loadMapFile(cfg_.map_file));
  m.header.stamp = now();
  m.header.frame_id = cfg_.frames.map;
  m.info.map_load_time = now();
  map_pub_.publish(m);
  published(map_pub_);
}

void SimulatorNode::publishCollisions() {
  std_msgs::UInt32 c;
  c.data = sim_->collisions();
  collisions_pub_.publish(c);
  published(collisions_pub_);
}

nav_msgs::Odometry SimulatorNode::odometry(const std::string& frame, const Pose2D& pose, const Twist& twist) const {
  nav_msgs::Odometry o;
  o.header.stamp = now();
  o.header.frame_id = frame;
  o.child_frame_id = cfg_.frames.base_footprint;
  o.pose.pose = ros_conversions::toPoseMsg(pose);
  o.twist.twist = ros_conversions::toTwistMsg(twist);
  // Planar motion: z, roll and pitch are not measured, which a huge variance says.
  for (auto* cov : {&o.pose.covariance, &o.twist.covariance}) {
    const double diag[6] = {cfg_.variance_xy, cfg_.variance_xy, 1e6, 1e6, 1e6, cfg_.variance_yaw};
    for (int i = 0; i < 6; ++i) (*cov)[size_t(i * 7)] = diag[i];
  }
  return o;
}

void SimulatorNode::publishOdometry() {
  // A teleport between two steps comes at a time whose odometry and tf are out already: tf
  // listeners refuse a second transform with the same stamp (TF_REPEATED_DATA), so the new
  // pose goes out with the next odometry, odometry and tf together.
  if (odom_sent_ && now() == last_odom_stamp_) {
    rest_sent_ = false;  // in lockstep, time runs on until the next odometry has it out
    return;
  }
  odom_sent_ = true;
  last_odom_stamp_ = now();
  const Pose2D odom = sim_->odomPose();
  // (Shared pointers: a subscriber in this process gets the message itself, unserialized.)
  odom_pub_.publish(boost::make_shared<nav_msgs::Odometry>(odometry(cfg_.frames.odom, odom, sim_->odomTwist())));
  published(odom_pub_);
  truth_pub_.publish(boost::make_shared<nav_msgs::Odometry>(odometry(cfg_.frames.map, sim_->pose(), sim_->twist())));
  published(truth_pub_);
  rest_sent_ = sim_->atRest();
  // map -> odom from ground truth, as fake_localization does: map->base = map->odom * odom->base.
  const Pose2D map_to_odom = sim_->pose().compose(odom.inverse());
  auto tf = boost::make_shared<tf2_msgs::TFMessage>();
  tf->transforms = {transform(cfg_.frames.map, cfg_.frames.odom, map_to_odom, 0.0, now()),
                    transform(cfg_.frames.odom, cfg_.frames.base_footprint, odom, 0.0, now())};
  tf_pub_.publish(tf);
  published("/tf");
  publishLocalisation();
}

bool SimulatorNode::amclDue() const {
  const Pose2D pose = sim_->pose();
  return !amcl_sent_once_ || std::hypot(pose.x - amcl_sent_.x, pose.y - amcl_sent_.y) >= 0.2 ||
         std::abs(normalizeAngle(pose.yaw - amcl_sent_.yaw)) >= 10.0 * kPi / 180.0;
}

void SimulatorNode::publishLocalisation() {
  const Pose2D pose = sim_->pose();
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = now();
  m.header.frame_id = cfg_.frames.map;
  m.pose.pose = ros_conversions::toPoseMsg(pose);
  // robot_pose_publisher (PAL's robot_pose) fills no covariance; TIAGo publishes it at 50 Hz.
  robot_pose_pub_.publish(boost::make_shared<geometry_msgs::PoseWithCovarianceStamped>(m));
  published(robot_pose_pub_);
  // amcl updates its estimate once the robot moved update_min_d (0.2 m) or turned
  // update_min_a (10 deg) since the last one (TIAGo's amcl.yaml); the truth has no error, so
  // only a small covariance.
  if (!amclDue()) return;
  amcl_sent_ = pose;
  amcl_sent_once_ = true;
  m.pose.covariance[0] = m.pose.covariance[7] = cfg_.variance_xy;
  m.pose.covariance[35] = cfg_.variance_yaw;
  amcl_pose_pub_.publish(boost::make_shared<geometry_msgs::PoseWithCovarianceStamped>(m));
  published(amcl_pose_pub_);
}

void SimulatorNode::publishScan() {
  const sim::LaserConfig& l = sim_->config().laser;
  const Scan& s = sim_->lastScan();
  // The geometry and ranges are the scan's own (the laser fills them from its config).
  auto m = boost::make_shared<sensor_msgs::LaserScan>(ros_conversions::toLaserScanMsg(s));
  m->header.stamp = ros::Time(s.stamp);
  m->header.frame_id = cfg_.frames.laser;
  m->time_increment = float(l.timeIncrement());
  m->scan_time = l.sweep ? float(1.0 / l.rate) : 0.0f;  // as gazebo_ros_laser fills it: 0
  scan_raw_pub_.publish(m);
  published(scan_raw_pub_);
  scan_pub_.publish(m);
  published(scan_pub_);
}

}  // namespace assignment1
