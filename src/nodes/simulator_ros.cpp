#include "simulator_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/callback_queue.h>
#include <ros/package.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/UInt32.h>

#include <algorithm>
#include <csignal>

#include "assignment1/ros/conversions.h"
#include "assignment1/sim/occupancy_grid.h"

namespace assignment1 {

namespace {

volatile std::sig_atomic_t g_stop = 0;  // set by requestStop (SIGINT): finish the step, report, shut down

// With use_sim_time, roscpp subscribes every node to /clock, this one too; handing each of
// its own ticks back to itself costs 40 % of its speed at real_time_factor 0. So this node's
// time subscription is remapped to a topic nobody publishes (unless the user remapped clock),
// it sets its own time as it ticks, and its publisher keeps the real name.
constexpr const char* kOwnClock = "/simulator_own_clock_unused";

// A name in worlds/ ("robotics_library") or a path to a world file.
std::string resolveWorld(const std::string& world) {
  if (world.find('/') != std::string::npos || (world.size() > 5 && world.substr(world.size() - 5) == ".yaml"))
    return world;
  return ros::package::getPath("assignment1") + "/worlds/" + world + ".yaml";
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child,
                                          const Pose2D& p, double z, const ros::Time& stamp) {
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

SimulatorConfig readSimulatorConfig(ParamReader& p) {
  SimulatorConfig c;
  c.world = p.text("world", c.world);
  c.world_path = resolveWorld(c.world);
  c.real_time_factor = p.number("real_time_factor", c.real_time_factor, 0.0, 1e6);
  c.odom_rate = p.number("odom_rate", c.odom_rate, 1e-3, 1e4);
  c.base_link_height = p.number("base_link_height", c.base_link_height, 0.0, 10.0);
  c.map_resolution = p.number("map_resolution", c.map_resolution, 1e-3, 10.0);
  c.map_margin = p.number("map_margin", c.map_margin, 0.0, 100.0);
  c.variance_xy = p.number("odom_variance_xy", c.variance_xy, 0.0, 1e6);
  c.variance_yaw = p.number("odom_variance_yaw", c.variance_yaw, 0.0, 1e6);
  SimulatorFrames& f = c.frames;
  f.map = p.text("map_frame", f.map);
  f.odom = p.text("odom_frame", f.odom);
  f.base_footprint = p.text("base_frame", f.base_footprint);
  f.base_link = p.text("base_link_frame", f.base_link);
  f.laser = p.text("laser_frame", f.laser);
  c.start_x = p.number("start_x", c.start_x, -1e6, 1e6);
  c.start_y = p.number("start_y", c.start_y, -1e6, 1e6);
  c.start_yaw = p.number("start_yaw", c.start_yaw, -1e3, 1e3);

  sim::SimulationConfig& s = c.sim;
  s.step = 1.0 / p.number("physics_rate", 1.0 / s.step, 1.0, 1e5);
  s.robot_radius = p.number("robot_radius", s.robot_radius, 1e-3, 10.0);
  s.cmd_timeout = p.number("cmd_vel_timeout", s.cmd_timeout, 1e-3, 1e6);
  s.contact_skin = p.number("contact_skin", s.contact_skin, 0.0, 0.1);
  s.contact_clearance = p.number("contact_clearance", s.contact_clearance, 0.0, 1.0);
  s.odom_scale_error_linear = p.number("odom_drift_linear", s.odom_scale_error_linear, -0.5, 0.5);
  s.odom_scale_error_angular = p.number("odom_drift_angular", s.odom_scale_error_angular, -0.5, 0.5);
  s.seed = unsigned(p.integer("seed", int(s.seed), 0, 1 << 30));
  sim::UnicycleLimits& l = s.limits;
  l.max_vel_x = p.number("max_vel_x", l.max_vel_x, 0.0, 100.0);
  l.min_vel_x = p.number("min_vel_x", l.min_vel_x, -100.0, 0.0);
  l.max_vel_theta = p.number("max_vel_theta", l.max_vel_theta, 0.0, 100.0);
  l.acc_lim_x = p.number("acc_lim_x", l.acc_lim_x, 1e-3, 1e3);
  l.acc_lim_theta = p.number("acc_lim_theta", l.acc_lim_theta, 1e-3, 1e3);
  sim::LaserConfig& z = s.laser;
  z.beams = p.integer("laser_beams", z.beams, 2, 100000);
  z.angle_min = p.number("laser_angle_min", z.angle_min, -kPi, kPi);
  z.angle_max = p.number("laser_angle_max", z.angle_max, -kPi, kPi);
  z.range_min = p.number("laser_range_min", z.range_min, 0.0, 1e3);
  z.range_max = p.number("laser_range_max", z.range_max, 0.0, 1e3);
  z.rate = p.number("laser_rate", z.rate, 1e-3, 1e3);
  z.mount_x = p.number("laser_x", z.mount_x, -10.0, 10.0);
  z.mount_y = p.number("laser_y", z.mount_y, -10.0, 10.0);
  z.height = p.number("laser_height", z.height, 0.0, 10.0);
  z.noise_stddev = p.number("laser_noise_stddev", z.noise_stddev, 0.0, 10.0);
  z.chassis_occlusion = p.flag("chassis_occlusion", z.chassis_occlusion);
  z.chassis_beams = p.integer("chassis_occluded_beams", z.chassis_beams, 0, 100000);
  z.chassis_radius = s.robot_radius;
  return c;
}

std::unique_ptr<sim::Simulation> loadSimulation(const SimulatorConfig& c) {
  std::unique_ptr<sim::Simulation> sim;
  try {
    sim::World world = sim::loadWorldFile(c.world_path);
    if (!std::isnan(c.start_x) || !std::isnan(c.start_y) || !std::isnan(c.start_yaw)) {
      if (!std::isnan(c.start_x)) world.start.x = c.start_x;
      if (!std::isnan(c.start_y)) world.start.y = c.start_y;
      if (!std::isnan(c.start_yaw)) world.start.yaw = normalizeAngle(c.start_yaw);
      world.source += " (start overridden by ~start_x/~start_y/~start_yaw)";
    }
    sim = std::make_unique<sim::Simulation>(std::move(world), c.sim);
  } catch (const sim::WorldError& e) {
    ROS_FATAL("%s", e.what());
    return nullptr;
  }
  const sim::World& w = sim->world();
  ROS_INFO("world '%s' from %s: %zu obstacles, start (%.3f, %.3f, %.3f rad), real-time factor %g%s",
           w.name.c_str(), c.world_path.c_str(), w.obstacles.size(), w.start.x, w.start.y, w.start.yaw,
           c.real_time_factor, c.real_time_factor == 0.0 ? " (as fast as possible)" : "");
  return sim;
}

SimulatorNode::SimulatorNode(SimulatorConfig config, std::unique_ptr<sim::Simulation> sim)
    : cfg_(std::move(config)), sim_(std::move(sim)), pnh_("~") {
  // The real /clock, past the global remapping that keeps this node off its own ticks.
  clock_pub_ = ros::NodeHandle("", {{ros::names::resolve(kOwnClock, false), "/clock"}})
                   .advertise<rosgraph_msgs::Clock>(kOwnClock, 10);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 10);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("base_pose_ground_truth", 10);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
  collisions_pub_ = pnh_.advertise<std_msgs::UInt32>("collisions", 1, /*latch=*/true);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &SimulatorNode::onCmdVel, this, ros::TransportHints().tcpNoDelay());
  reset_srv_ = pnh_.advertiseService("reset", &SimulatorNode::onReset, this);
  set_pose_srv_ = pnh_.advertiseService("set_pose", &SimulatorNode::onSetPose, this);
  odom_every_ = std::max<int64_t>(1, std::llround(1.0 / (cfg_.odom_rate * sim_->config().step)));
}

void SimulatorNode::requestStop() { g_stop = 1; }

int SimulatorNode::run() {
  publishClock();
  publishStatic();
  try {
    publishMap();  // ~map_resolution and ~start_* can still ask for a map too large to allocate
  } catch (const sim::WorldError& e) {
    ROS_FATAL("%s", e.what());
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
  while (ros::ok() && !g_stop) {
    queue->callAvailable();
    const sim::StepEvents ev = sim_->step();
    ++step;
    publishClock();
    if (!ev.collision.empty()) {
      ROS_WARN("collision with %s at (%.3f, %.3f): the robot stopped at contact (%u so far)",
               ev.collision.c_str(), sim_->pose().x, sim_->pose().y, sim_->collisions());
      publishCollisions();
    }
    if (step % odom_every_ == 0) publishOdometry();
    if (ev.scan_ready) publishScan();
    if (cfg_.real_time_factor > 0.0) {
      // Pace against the wall clock; after a stall, re-anchor instead of racing to catch up.
      const ros::WallTime due = anchor + ros::WallDuration((sim_->time() - sim0) / cfg_.real_time_factor);
      const ros::WallTime now = ros::WallTime::now();
      if (due > now) (due - now).sleep();
      else if ((now - due).toSec() > 1.0) {
        anchor = now;
        sim0 = sim_->time();
      }
    }
  }
  const double wall = (ros::WallTime::now() - wall0).toSec();
  ROS_INFO("simulated %.1f s in %.1f s of wall time (%.1fx real time), %u collisions", sim_->time(), wall,
           wall > 0 ? sim_->time() / wall : 0.0, sim_->collisions());
  ros::shutdown();
  return 0;
}

void SimulatorNode::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
  if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z)) {
    ROS_WARN_THROTTLE(5.0, "ignoring a cmd_vel that is not finite (linear.x %f, angular.z %f)", msg->linear.x,
                      msg->angular.z);
    return;
  }
  sim_->command(ros_conversions::toTwist(*msg));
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
  if (ros::Time::isSimTime()) ros::Time::setNow(c.clock);  // this node's own time, without a round trip
}

void SimulatorNode::publishStatic() {
  const sim::LaserConfig& l = sim_->config().laser;
  static_tf_.sendTransform(
      {transform(cfg_.frames.base_footprint, cfg_.frames.base_link, {}, cfg_.base_link_height, now()),
       transform(cfg_.frames.base_link, cfg_.frames.laser, {l.mount_x, l.mount_y, 0.0},
                 l.height - cfg_.base_link_height, now())});
}

void SimulatorNode::publishMap() {
  nav_msgs::OccupancyGrid m =
      ros_conversions::toOccupancyGridMsg(sim::rasterise(sim_->world(), cfg_.map_resolution, cfg_.map_margin));
  m.header.stamp = now();
  m.header.frame_id = cfg_.frames.map;
  m.info.map_load_time = now();
  map_pub_.publish(m);
}

void SimulatorNode::publishCollisions() {
  std_msgs::UInt32 c;
  c.data = sim_->collisions();
  collisions_pub_.publish(c);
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
  if (odom_sent_ && now() == last_odom_stamp_) return;
  odom_sent_ = true;
  last_odom_stamp_ = now();
  const Pose2D odom = sim_->odomPose();
  odom_pub_.publish(odometry(cfg_.frames.odom, odom, sim_->odomTwist()));
  truth_pub_.publish(odometry(cfg_.frames.map, sim_->pose(), sim_->twist()));
  // map -> odom from ground truth, as fake_localization does: map->base = map->odom * odom->base.
  const Pose2D map_to_odom = sim_->pose().compose(odom.inverse());
  tf_.sendTransform({transform(cfg_.frames.map, cfg_.frames.odom, map_to_odom, 0.0, now()),
                     transform(cfg_.frames.odom, cfg_.frames.base_footprint, odom, 0.0, now())});
}

void SimulatorNode::publishScan() {
  const sim::LaserConfig& l = sim_->config().laser;
  const Scan& s = sim_->lastScan();
  // The geometry and ranges are the scan's own (the laser fills them from its config).
  sensor_msgs::LaserScan m = ros_conversions::toLaserScanMsg(s);
  m.header.stamp = ros::Time(s.stamp);
  m.header.frame_id = cfg_.frames.laser;
  m.time_increment = float(l.timeIncrement());
  m.scan_time = float(1.0 / l.rate);
  scan_pub_.publish(m);
}

}  // namespace assignment1
