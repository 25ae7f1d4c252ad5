// simulator: the stage-like simulator's ROS shell. It owns time (/clock), steps the core
// Simulation at a fixed rate and translates its state into the standard topics and tf.
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/UInt32.h>
#include <std_srvs/Empty.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cmath>
#include <csignal>
#include <memory>

#include "assignment1/SetPose.h"
#include "assignment1/sim/occupancy_grid.h"
#include "assignment1/sim/simulation.h"
#include "conversions.h"
#include "param_reader.h"

namespace assignment1 {
namespace {

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT: finish the step, report, shut down

// With use_sim_time, roscpp subscribes every node to /clock, this one too; handing each of
// its own ticks back to itself costs 40 % of its speed at real_time_factor 0. So this node's
// time subscription is remapped to a topic nobody publishes (unless the user remapped clock),
// it sets its own time as it ticks, and its publisher keeps the real name.
constexpr const char* kOwnClock = "/simulator_own_clock_unused";

ros::M_string remappingsFrom(int argc, char** argv) {
  ros::M_string remappings;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const size_t pos = arg.find(":=");
    if (pos != std::string::npos) remappings[arg.substr(0, pos)] = arg.substr(pos + 2);
  }
  if (!remappings.count("clock") && !remappings.count("/clock")) remappings["/clock"] = kOwnClock;
  return remappings;
}

struct Frames {
  std::string map, odom, base_footprint, base_link, laser;
};

struct NodeConfig {
  std::string world_path;
  double real_time_factor = 1.0;
  double odom_rate = 50.0;
  double base_link_height = 0.0985;
  double map_resolution = 0.05, map_margin = 0.5;
  double variance_xy = 1e-4, variance_yaw = 1e-3;
  Frames frames;
  // ~start_x, ~start_y, ~start_yaw: each one given replaces that part of the world's start (NaN: not given)
  double start_x = NAN, start_y = NAN, start_yaw = NAN;
};

// A name in worlds/ ("robotics_library") or a path to a world file.
std::string resolveWorld(const std::string& world) {
  if (world.find('/') != std::string::npos || (world.size() > 5 && world.substr(world.size() - 5) == ".yaml"))
    return world;
  return ros::package::getPath("assignment1") + "/worlds/" + world + ".yaml";
}

void readConfig(ParamReader& p, NodeConfig* node, sim::SimulationConfig* sim) {
  node->world_path = resolveWorld(p.text("world", "robotics_library"));
  node->real_time_factor = p.number("real_time_factor", 1.0, 0.0, 1e6);
  node->odom_rate = p.number("odom_rate", 50.0, 1e-3, 1e4);
  node->base_link_height = p.number("base_link_height", 0.0985, 0.0, 10.0);
  node->map_resolution = p.number("map_resolution", 0.05, 1e-3, 10.0);
  node->map_margin = p.number("map_margin", 0.5, 0.0, 100.0);
  node->variance_xy = p.number("odom_variance_xy", 1e-4, 0.0, 1e6);
  node->variance_yaw = p.number("odom_variance_yaw", 1e-3, 0.0, 1e6);
  node->frames = {p.text("map_frame", "map"), p.text("odom_frame", "odom"),
                  p.text("base_frame", "base_footprint"), p.text("base_link_frame", "base_link"),
                  p.text("laser_frame", "base_laser_link")};
  node->start_x = p.number("start_x", NAN, -1e6, 1e6);
  node->start_y = p.number("start_y", NAN, -1e6, 1e6);
  node->start_yaw = p.number("start_yaw", NAN, -1e3, 1e3);

  sim->step = 1.0 / p.number("physics_rate", 100.0, 1.0, 1e5);
  sim->robot_radius = p.number("robot_radius", 0.27, 1e-3, 10.0);
  sim->cmd_timeout = p.number("cmd_vel_timeout", 0.5, 1e-3, 1e6);
  sim->contact_skin = p.number("contact_skin", sim->contact_skin, 0.0, 0.1);
  sim->contact_clearance = p.number("contact_clearance", sim->contact_clearance, 0.0, 1.0);
  sim->odom_scale_error_linear = p.number("odom_drift_linear", 0.0, -0.5, 0.5);
  sim->odom_scale_error_angular = p.number("odom_drift_angular", 0.0, -0.5, 0.5);
  sim->seed = unsigned(p.integer("seed", 1, 0, 1 << 30));
  sim::UnicycleLimits& l = sim->limits;
  l.max_vel_x = p.number("max_vel_x", l.max_vel_x, 0.0, 100.0);
  l.min_vel_x = p.number("min_vel_x", l.min_vel_x, -100.0, 0.0);
  l.max_vel_theta = p.number("max_vel_theta", l.max_vel_theta, 0.0, 100.0);
  l.acc_lim_x = p.number("acc_lim_x", l.acc_lim_x, 1e-3, 1e3);
  l.acc_lim_theta = p.number("acc_lim_theta", l.acc_lim_theta, 1e-3, 1e3);
  sim::LaserConfig& s = sim->laser;
  s.beams = p.integer("laser_beams", s.beams, 2, 100000);
  s.angle_min = p.number("laser_angle_min", s.angle_min, -kPi, kPi);
  s.angle_max = p.number("laser_angle_max", s.angle_max, -kPi, kPi);
  s.range_min = p.number("laser_range_min", s.range_min, 0.0, 1e3);
  s.range_max = p.number("laser_range_max", s.range_max, 0.0, 1e3);
  s.rate = p.number("laser_rate", s.rate, 1e-3, 1e3);
  s.mount_x = p.number("laser_x", s.mount_x, -10.0, 10.0);
  s.mount_y = p.number("laser_y", s.mount_y, -10.0, 10.0);
  s.height = p.number("laser_height", s.height, 0.0, 10.0);
  s.noise_stddev = p.number("laser_noise_stddev", s.noise_stddev, 0.0, 10.0);
  s.chassis_occlusion = p.flag("chassis_occlusion", s.chassis_occlusion);
  s.chassis_beams = p.integer("chassis_occluded_beams", s.chassis_beams, 0, 100000);
  s.chassis_radius = sim->robot_radius;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child,
                                          const Pose2D& p, double z, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  t.transform.translation.z = z;
  t.transform.rotation = toQuaternion(p.yaw);
  return t;
}

class SimulatorNode {
 public:
  SimulatorNode(NodeConfig config, std::unique_ptr<sim::Simulation> sim)
      : cfg_(std::move(config)), sim_(std::move(sim)), pnh_("~") {
    // The real /clock, past the global remapping that keeps this node off its own ticks (main).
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

  int run() {
    publishClock();
    publishStatic();
    publishMap();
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

 private:
  ros::Time now() const { return ros::Time(sim_->time()); }

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
    if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z)) {
      ROS_WARN_THROTTLE(5.0, "ignoring a cmd_vel that is not finite (linear.x %f, angular.z %f)", msg->linear.x,
                        msg->angular.z);
      return;
    }
    sim_->command({msg->linear.x, msg->angular.z});
  }

  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    sim_->reset();
    ROS_INFO("reset to the start pose (%.3f, %.3f, %.3f)", sim_->pose().x, sim_->pose().y, sim_->pose().yaw);
    publishOdometry();
    return true;
  }

  bool onSetPose(SetPose::Request& req, SetPose::Response& res) {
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

  void publishClock() {
    rosgraph_msgs::Clock c;
    c.clock = now();
    clock_pub_.publish(c);
    if (ros::Time::isSimTime()) ros::Time::setNow(c.clock);  // this node's own time, without a round trip
  }

  void publishStatic() {
    const sim::LaserConfig& l = sim_->config().laser;
    static_tf_.sendTransform(
        {transform(cfg_.frames.base_footprint, cfg_.frames.base_link, {}, cfg_.base_link_height, now()),
         transform(cfg_.frames.base_link, cfg_.frames.laser, {l.mount_x, l.mount_y, 0.0},
                   l.height - cfg_.base_link_height, now())});
  }

  void publishMap() {
    const Grid g = sim::rasterise(sim_->world(), cfg_.map_resolution, cfg_.map_margin);
    nav_msgs::OccupancyGrid m;
    m.header.stamp = now();
    m.header.frame_id = cfg_.frames.map;
    m.info.map_load_time = now();
    m.info.resolution = float(g.resolution);
    m.info.width = uint32_t(g.width);
    m.info.height = uint32_t(g.height);
    m.info.origin.position.x = g.origin.x;
    m.info.origin.position.y = g.origin.y;
    m.info.origin.orientation.w = 1.0;
    m.data = g.cells;
    map_pub_.publish(m);
  }

  void publishCollisions() {
    std_msgs::UInt32 c;
    c.data = sim_->collisions();
    collisions_pub_.publish(c);
  }

  nav_msgs::Odometry odometry(const std::string& frame, const Pose2D& pose, const Twist& twist) const {
    nav_msgs::Odometry o;
    o.header.stamp = now();
    o.header.frame_id = frame;
    o.child_frame_id = cfg_.frames.base_footprint;
    o.pose.pose.position.x = pose.x;
    o.pose.pose.position.y = pose.y;
    o.pose.pose.orientation = toQuaternion(pose.yaw);
    o.twist.twist.linear.x = twist.v;
    o.twist.twist.angular.z = twist.w;
    // Planar motion: z, roll and pitch are not measured, which a huge variance says.
    for (auto* cov : {&o.pose.covariance, &o.twist.covariance}) {
      const double diag[6] = {cfg_.variance_xy, cfg_.variance_xy, 1e6, 1e6, 1e6, cfg_.variance_yaw};
      for (int i = 0; i < 6; ++i) (*cov)[size_t(i * 7)] = diag[i];
    }
    return o;
  }

  void publishOdometry() {
    const Pose2D odom = sim_->odomPose();
    odom_pub_.publish(odometry(cfg_.frames.odom, odom, sim_->odomTwist()));
    truth_pub_.publish(odometry(cfg_.frames.map, sim_->pose(), sim_->twist()));
    // map -> odom from ground truth, as fake_localization does: map->base = map->odom * odom->base.
    const Pose2D map_to_odom = sim_->pose().compose(odom.inverse());
    tf_.sendTransform({transform(cfg_.frames.map, cfg_.frames.odom, map_to_odom, 0.0, now()),
                       transform(cfg_.frames.odom, cfg_.frames.base_footprint, odom, 0.0, now())});
  }

  void publishScan() {
    const sim::LaserConfig& l = sim_->config().laser;
    const Scan& s = sim_->lastScan();
    sensor_msgs::LaserScan m;
    m.header.stamp = ros::Time(s.stamp);
    m.header.frame_id = cfg_.frames.laser;
    m.angle_min = float(l.angle_min);
    m.angle_max = float(l.angle_max);
    m.angle_increment = float(l.angleIncrement());
    m.time_increment = float(l.timeIncrement());
    m.scan_time = float(1.0 / l.rate);
    m.range_min = float(l.range_min);
    m.range_max = float(l.range_max);
    m.ranges = s.ranges;
    scan_pub_.publish(m);
  }

  NodeConfig cfg_;
  std::unique_ptr<sim::Simulation> sim_;
  ros::NodeHandle nh_, pnh_;
  ros::Publisher clock_pub_, scan_pub_, odom_pub_, truth_pub_, map_pub_, collisions_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer reset_srv_, set_pose_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  int64_t odom_every_ = 1;
};

}  // namespace
}  // namespace assignment1

int main(int argc, char** argv) {
  using namespace assignment1;
  setvbuf(stdout, nullptr, _IOLBF, 0);  // log lines appear as they happen, also under roslaunch
  ros::init(remappingsFrom(argc, argv), "simulator", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, [](int) { g_stop = 1; });
  ros::NodeHandle pnh("~");
  ParamReader params(pnh);
  NodeConfig cfg;
  sim::SimulationConfig sim_cfg;
  readConfig(params, &cfg, &sim_cfg);
  if (params.failed()) return 1;
  std::unique_ptr<sim::Simulation> sim;
  try {
    sim::World world = sim::loadWorldFile(cfg.world_path);
    if (!std::isnan(cfg.start_x) || !std::isnan(cfg.start_y) || !std::isnan(cfg.start_yaw)) {
      if (!std::isnan(cfg.start_x)) world.start.x = cfg.start_x;
      if (!std::isnan(cfg.start_y)) world.start.y = cfg.start_y;
      if (!std::isnan(cfg.start_yaw)) world.start.yaw = normalizeAngle(cfg.start_yaw);
      world.source += " (start overridden by ~start_x/~start_y/~start_yaw)";
    }
    sim = std::make_unique<sim::Simulation>(std::move(world), sim_cfg);
  } catch (const sim::WorldError& e) {
    ROS_FATAL("%s", e.what());
    return 1;
  }
  const sim::World& w = sim->world();
  ROS_INFO("world '%s' from %s: %zu obstacles, start (%.3f, %.3f, %.3f rad), real-time factor %g%s",
           w.name.c_str(), cfg.world_path.c_str(), w.obstacles.size(), w.start.x, w.start.y, w.start.yaw,
           cfg.real_time_factor, cfg.real_time_factor == 0.0 ? " (as fast as possible)" : "");
  SimulatorNode node(std::move(cfg), std::move(sim));
  return node.run();
}
