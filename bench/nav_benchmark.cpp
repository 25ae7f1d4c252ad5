// Figures for the move_base stand-in's core (doc/benchmarks.md): one A* plan on the default
// map, and how long the robot takes from the start to Pose_B (11, 0, -45 deg) in sim time.
#include <benchmark/benchmark.h>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/nav/planner.h"

using namespace assignment1;

namespace {
const sim::World& defaultWorld() {
  static const sim::World w = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  return w;
}

void BM_PlanStartToPoseB(benchmark::State& state) {
  const nav::Costmap costmap(closed_loop::staticMapOf(defaultWorld()), nav::CostmapConfig{});
  size_t points = 0;
  for (auto _ : state) {
    const nav::PlanResult r = nav::plan(costmap, {0.0, 0.0}, {11.0, 0.0});
    points = r.path.size();
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["path_points"] = double(points);
}
BENCHMARK(BM_PlanStartToPoseB)->Unit(benchmark::kMillisecond);

void BM_CostmapScanUpdate(benchmark::State& state) {
  sim::Simulation sim(defaultWorld(), sim::SimulationConfig{});
  sim.teleport({11.0, 0.0, -0.785});
  nav::Costmap costmap(closed_loop::staticMapOf(defaultWorld()), nav::CostmapConfig{});
  const sim::LaserConfig& l = sim.config().laser;
  const Pose2D laser = sim.pose().compose({l.mount_x, l.mount_y, 0.0});
  const Scan scan = sim.laser().scanAt(sim.scene(), sim.pose());
  nav::ScanBeams beams;
  for (auto _ : state) {
    beams.set(laser, scan, 3.0);
    costmap.updateFromScan(laser.position(), sim.pose().position(), beams.ends(), beams.isHit());
  }
}
BENCHMARK(BM_CostmapScanUpdate)->Unit(benchmark::kMicrosecond);

void BM_ReachPoseB(benchmark::State& state) {
  double seconds = 0, collisions = 0, succeeded = 0;
  for (auto _ : state) {
    sim::Simulation sim(defaultWorld(), sim::SimulationConfig{});
    const closed_loop::DriveResult r = closed_loop::driveTo(sim, {11.0, 0.0, -kPi / 4});
    seconds = r.seconds;
    collisions = r.collisions;
    succeeded = r.outcome == nav::Navigator::Outcome::kSucceeded;
  }
  state.counters["sim_seconds"] = seconds;
  state.counters["collisions"] = collisions;
  state.counters["succeeded"] = succeeded;
}
BENCHMARK(BM_ReachPoseB)->Unit(benchmark::kMillisecond)->Iterations(1);
}  // namespace

BENCHMARK_MAIN();
