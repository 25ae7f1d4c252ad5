#include "assignment1/ros/simulator_config.h"

#include <ros/package.h>
#include <ros/ros.h>

#include <sstream>

#include "assignment1/sim/map_file.h"

namespace assignment1 {

namespace {

// A name in worlds/ ("robotics_library") or a path to a world file.
std::string resolveWorld(const std::string& world) {
  if (world.find('/') != std::string::npos || (world.size() > 5 && world.substr(world.size() - 5) == ".yaml"))
    return world;
  return ros::package::getPath("assignment1") + "/worlds/" + world + ".yaml";
}

}  // namespace

SimulatorConfig readSimulatorConfig(ParamReader& p) {
  SimulatorConfig c;
  c.world = p.text("world", c.world);
  c.world_path = resolveWorld(c.world);
  c.real_time_factor = p.number("real_time_factor", c.real_time_factor, 0.0, 1e6);
  c.lockstep = p.flag("lockstep", c.lockstep);
  c.lockstep_timeout = p.number("lockstep_timeout", c.lockstep_timeout, 0.01, 1e6);
  c.lockstep_idle_rtf = p.number("lockstep_idle_rtf", c.lockstep_idle_rtf, 0.0, 1e6);
  std::istringstream wait_for(p.text("lockstep_wait_for", ""));
  for (std::string name; wait_for >> name;) c.lockstep_wait_for.push_back(ros::names::resolve(name));
  c.odom_rate = p.number("odom_rate", c.odom_rate, 1e-3, 1e4);
  c.base_link_height = p.number("base_link_height", c.base_link_height, 0.0, 10.0);
  c.map_resolution = p.number("map_resolution", c.map_resolution, 1e-3, 10.0);
  c.map_margin = p.number("map_margin", c.map_margin, 0.0, 100.0);
  c.map_file = p.text("map_file", c.map_file);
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
  // gazebo: the laser as the course's Gazebo publishes TIAGo's (no noise, every beam cast at once);
  // realistic: the real TiM571's range noise and rotating mirror (doc/simulator.md, "Laser").
  const std::string model = p.text("laser_model", "gazebo");
  if (model == "gazebo")
    z.noise_stddev = 0.0, z.sweep = false, z.chassis_segments = sim::tiagoChassis();
  else if (model != "realistic")
    p.problem("laser_model", "must be 'gazebo' or 'realistic', got '" + model + "'");
  // Unset: the model's (NaN: not written back, since it depends on laser_model).
  const double noise = p.number("laser_noise_stddev", NAN, 0.0, 10.0);
  if (!std::isnan(noise)) z.noise_stddev = noise;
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
    if (!c.map_file.empty()) sim::loadMapFile(c.map_file);  // refused here, before anything is published
  } catch (const sim::WorldError& e) {
    ROS_FATAL("%s", e.what());
    return nullptr;
  }
  const sim::World& w = sim->world();
  ROS_INFO("world '%s' from %s: %zu obstacles, start (%.3f, %.3f, %.3f rad), real-time factor %g%s%s", w.name.c_str(),
           c.world_path.c_str(), w.obstacles.size(), w.start.x, w.start.y, w.start.yaw, c.real_time_factor,
           c.real_time_factor == 0.0 ? " (as fast as possible)" : "", c.lockstep ? ", lockstep" : "");
  return sim;
}

}  // namespace assignment1
