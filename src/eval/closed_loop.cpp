#include "assignment1/eval/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <utility>

#include "assignment1/sim/occupancy_grid.h"

namespace assignment1::closed_loop {

Grid staticMapOf(const sim::World& world, double resolution) { return sim::rasterise(world, resolution, 0.5); }

namespace {

/// Where the robot was when each recent scan was taken, as tf would tell the nodes, so that
/// the costmap and the mission place scans where the laser was.
class ScanPlacer {
 public:
  explicit ScanPlacer(const sim::Simulation& sim) : sim_(sim) {}
  /// Call before each step.
  void record() {
    history_.emplace_back(sim_.time(), sim_.pose());
    if (history_.size() > 64) history_.pop_front();
  }
  /// The laser's pose in the map frame at `stamp` (a scan's first beam).
  Pose2D laserAt(double stamp) const {
    Pose2D base = sim_.pose();
    for (const auto& [t, p] : history_)
      if (std::abs(t - stamp) < 1e-9) base = p;
    const sim::LaserConfig& laser = sim_.config().laser;
    return base.compose({laser.mount_x, laser.mount_y, 0.0});
  }
  /// The costmap's obstacle layer from the scan just taken, as move_base_lite updates it.
  void updateCostmap(const Scan& scan, nav::Costmap* costmap) {
    const Pose2D at_laser = laserAt(scan.stamp);
    beams_.set(at_laser, scan, costmap->config().raytrace_range);
    costmap->updateFromScan(at_laser.position(), sim_.pose().position(), beams_.ends(), beams_.isHit());
  }

 private:
  const sim::Simulation& sim_;
  std::deque<std::pair<double, Pose2D>> history_;
  nav::ScanBeams beams_;
};

}  // namespace

DriveResult driveTo(sim::Simulation& sim, const Pose2D& goal, const nav::NavigatorConfig& nav_config,
                    const nav::CostmapConfig& costmap_config, double timeout, double controller_frequency) {
  nav::Costmap costmap(staticMapOf(sim.world()), costmap_config);
  nav::Navigator navigator(nav_config);
  const double t0 = sim.time(), dt = 1.0 / controller_frequency;
  const uint32_t collisions0 = sim.collisions();
  const int steps_per_cycle = std::max(1, int(std::lround(dt / sim.config().step)));
  ScanPlacer placer(sim);
  navigator.setGoal(goal, t0);
  DriveResult r;
  while (sim.time() - t0 < timeout) {
    const nav::Navigator::Step step = navigator.step(costmap, sim.pose(), sim.odomTwist(), sim.time(), dt);
    if (step.outcome != nav::Navigator::Outcome::kActive) {
      r.outcome = step.outcome;
      r.text = step.text;
      break;
    }
    sim.command(step.cmd);
    for (int i = 0; i < steps_per_cycle; ++i) {
      placer.record();
      if (sim.step().scan_ready) placer.updateCostmap(sim.lastScan(), &costmap);
    }
  }
  sim.command({});
  r.seconds = sim.time() - t0;
  r.collisions = sim.collisions() - collisions0;
  return r;
}

std::vector<Scan> laserScans(const sim::World& world, const Pose2D& pose, int count, unsigned seed) {
  const sim::Simulation s(world, sim::SimulationConfig{});
  std::mt19937 rng(seed);
  std::vector<Scan> out;
  for (int i = 0; i < count; ++i) out.push_back(s.laser().scanAt(s.scene(), pose, &rng));
  return out;
}

MissionRun runMission(sim::Simulation& sim, const mission::MissionGoal& goal, mission::MissionConfig config,
                      bool corridor_only, const nav::NavigatorConfig& nav_config,
                      const nav::CostmapConfig& costmap_config, double controller_frequency) {
  using mission::Mission;
  config.result_frame = "map";
  const double t0 = sim.time(), dt = 1.0 / controller_frequency;
  const uint32_t collisions0 = sim.collisions();
  const int steps_per_cycle = std::max(1, int(std::lround(dt / sim.config().step)));
  ScanPlacer placer(sim);
  nav::Costmap costmap(staticMapOf(sim.world()), costmap_config);
  nav::Navigator navigator(nav_config);
  bool navigating = false;
  Mission mission(config, [&](const std::string&, double stamp, Pose2D* laser, std::string*) {
    *laser = placer.laserAt(stamp);
    return true;
  });
  MissionRun r;
  auto apply = [&](const Mission::Step& s) {
    if (s.cmd) sim.command(*s.cmd);
    if (s.cancel_move_base) navigating = false;
    r.feedback.insert(r.feedback.end(), s.feedback.begin(), s.feedback.end());
    if (s.move_base_goal) {
      navigator.setGoal(*s.move_base_goal, sim.time());
      navigating = true;
    }
    if (s.outcome == Mission::Outcome::kActive) return;
    r.outcome = s.outcome;
    r.text = s.text;
    r.tables = s.tables;
  };
  apply(mission.start(goal, t0));
  for (int64_t i = 0; mission.active(); ++i) {
    if (navigating && i % steps_per_cycle == 0) {
      const nav::Navigator::Step n = navigator.step(costmap, sim.pose(), sim.odomTwist(), sim.time(), dt);
      sim.command(n.cmd);
      if (n.new_plan) mission.onPlan(navigator.path());  // move_base_lite publishes it then
      apply(mission.onMoveBaseFeedback(sim.pose().position(), sim.time()));
      if (n.outcome != nav::Navigator::Outcome::kActive) {
        navigating = false;
        const bool ok = n.outcome == nav::Navigator::Outcome::kSucceeded;
        apply(mission.onMoveBaseDone(ok, ok ? "SUCCEEDED" : "ABORTED", n.text, sim.time()));
      }
    }
    apply(mission.tick(sim.time(), true));
    placer.record();
    if (sim.step().scan_ready) {
      const Scan& scan = sim.lastScan();
      placer.updateCostmap(scan, &costmap);
      apply(mission.onScan(scan, "base_laser_link", sim.time()));
    }
    if (!r.corridor_done && goal.motion_control_law && mission.stage() != Mission::Stage::kCorridor &&
        r.outcome == Mission::Outcome::kActive) {
      r.corridor_done = true;
      r.corridor_seconds = sim.time() - t0;
      r.corridor_end_pose = sim.pose();
      if (corridor_only) break;
    }
  }
  sim.command({});
  r.seconds = sim.time() - t0;
  r.collisions = sim.collisions() - collisions0;
  return r;
}

MissionRun driveCorridor(sim::Simulation& sim, const mission::CorridorLawConfig& law) {
  mission::MissionConfig config;
  config.law = law;
  return runMission(sim, {11.0, 0.0, -kPi / 4, true}, config, /*corridor_only=*/true);
}

}  // namespace assignment1::closed_loop
