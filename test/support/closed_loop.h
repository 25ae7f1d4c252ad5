// The navigation core driving the simulation core, with no ROS in between: what the
// move_base_lite node does, at its controller rate, for tests and benchmarks.
#pragma once

#include <deque>
#include <string>
#include <utility>

#include "assignment1/nav/costmap.h"
#include "assignment1/nav/navigator.h"
#include "assignment1/sim/occupancy_grid.h"
#include "assignment1/sim/simulation.h"

namespace assignment1::closed_loop {

/// The map the simulator node publishes (its default 0.5 m margin).
inline Grid staticMapOf(const sim::World& world, double resolution = 0.05) {
  return sim::rasterise(world, resolution, 0.5);
}

struct DriveResult {
  nav::Navigator::Outcome outcome = nav::Navigator::Outcome::kActive;
  std::string text;
  double seconds = 0.0;  // sim time taken
  uint32_t collisions = 0;
};

inline DriveResult driveTo(sim::Simulation& sim, const Pose2D& goal, const nav::NavigatorConfig& nav_config = {},
                           const nav::CostmapConfig& costmap_config = {}, double timeout = 200.0,
                           double controller_frequency = 20.0) {
  nav::Costmap costmap(staticMapOf(sim.world()), costmap_config);
  nav::Navigator navigator(nav_config);
  const double t0 = sim.time(), dt = 1.0 / controller_frequency;
  const uint32_t collisions0 = sim.collisions();
  const int steps_per_cycle = std::max(1, int(std::lround(dt / sim.config().step)));
  const sim::LaserConfig& laser = sim.config().laser;
  std::deque<std::pair<double, Pose2D>> history;  // recent poses, to place each scan
  std::vector<Vec2> ends;
  std::vector<bool> hits;
  navigator.setGoal(goal, t0);
  DriveResult r;
  while (sim.time() - t0 < timeout) {
    const Pose2D pose = sim.pose();
    const nav::Navigator::Step step = navigator.step(costmap, pose, sim.odomTwist(), sim.time(), dt);
    if (step.outcome != nav::Navigator::Outcome::kActive) {
      r.outcome = step.outcome;
      r.text = step.text;
      break;
    }
    sim.command(step.cmd);
    for (int i = 0; i < steps_per_cycle; ++i) {
      history.emplace_back(sim.time(), sim.pose());
      if (history.size() > 64) history.pop_front();
      if (!sim.step().scan_ready) continue;
      const Scan& scan = sim.lastScan();
      Pose2D base = sim.pose();
      for (const auto& [t, p] : history)
        if (std::abs(t - scan.stamp) < 1e-9) base = p;
      const Pose2D at_laser = base.compose({laser.mount_x, laser.mount_y, 0.0});
      nav::scanToBeams(at_laser, scan, costmap_config.raytrace_range, &ends, &hits);
      costmap.updateFromScan(at_laser.position(), sim.pose().position(), ends, hits);
    }
  }
  sim.command({});
  r.seconds = sim.time() - t0;
  r.collisions = sim.collisions() - collisions0;
  return r;
}

}  // namespace assignment1::closed_loop

#include "assignment1/mission/corridor_law.h"

namespace assignment1::closed_loop {

/// `count` noisy scans that the simulator's laser takes from a robot standing at `pose`.
inline std::vector<Scan> laserScans(const sim::World& world, const Pose2D& pose, int count, unsigned seed) {
  const sim::Simulation s(world, sim::SimulationConfig{});
  std::mt19937 rng(seed);
  std::vector<Scan> out;
  for (int i = 0; i < count; ++i) out.push_back(s.laser().scanAt(s.scene(), pose, &rng));
  return out;
}

struct CorridorResult {
  bool reached_end = false;
  double seconds = 0.0;
  uint32_t collisions = 0;
  Pose2D end_pose;
};

/// Drives the simulated robot with the corridor law, one command per scan, until the end
/// detector fires or `timeout` sim seconds pass.
inline CorridorResult driveCorridor(sim::Simulation& sim, const mission::CorridorLawConfig& law_config,
                                    const mission::CorridorEndConfig& end_config = {}, double timeout = 150.0) {
  mission::CorridorLaw law(law_config);
  mission::CorridorEndDetector end(end_config);
  const double t0 = sim.time();
  const uint32_t c0 = sim.collisions();
  CorridorResult r;
  while (sim.time() - t0 < timeout && !r.reached_end) {
    if (!sim.step().scan_ready) continue;
    const Scan& scan = sim.lastScan();
    const mission::CorridorCommand cmd = law.update(scan);
    sim.command({cmd.linear, cmd.angular});
    r.reached_end = end.update(scan);
  }
  sim.command({});
  r.seconds = sim.time() - t0;
  r.collisions = sim.collisions() - c0;
  r.end_pose = sim.pose();
  return r;
}

}  // namespace assignment1::closed_loop
