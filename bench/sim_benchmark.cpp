// Figures for the simulator core (doc/benchmarks.md): the time of one 666-beam scan of the
// default world, and how many simulated seconds the core steps per wall second.
#include <benchmark/benchmark.h>

#include <vector>

#include "assignment1/sim/simulation.h"

using namespace assignment1;
using namespace assignment1::sim;

namespace {
const World& defaultWorld() {
  static const World w = loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  return w;
}

// Where the mission's robot stands: the start, in the corridor, and at the Pose_B examples.
const std::vector<Pose2D> kPoses = {{0, 0, 0},       {3, 0, 0},      {11, 0, -0.785},   {12, -2, 0},
                                    {11, 1, -1.571}, {10.5, 1, 0.5}, {10.8, -0.2, -0.4}};

void BM_Scan666(benchmark::State& state) {
  const Scene scene(defaultWorld());
  LaserConfig cfg;  // Tiago's TiM571, noise on
  const Laser laser(cfg);
  std::mt19937 rng(1);
  Scan scan;
  size_t i = 0;
  for (auto _ : state) {
    const Pose2D& p = kPoses[i++ % kPoses.size()];
    laser.scan(scene, p, p, &rng, &scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.counters["beams/s"] = benchmark::Counter(double(state.iterations()) * cfg.beams, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Scan666)->Unit(benchmark::kMicrosecond);

void BM_CastRay(benchmark::State& state) {
  const Scene scene(defaultWorld());
  double bearing = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(scene.castRay({11, 0}, bearing, 25.0, 0.095));
    bearing += 0.0057;
  }
}
BENCHMARK(BM_CastRay)->Unit(benchmark::kNanosecond);

// The core alone at real_time_factor 0: physics at 100 Hz, scans at 10 Hz, the robot driving
// a circle through the start room so contacts and sweeps are exercised.
void BM_SimulationRealTimeFactor(benchmark::State& state) {
  Simulation sim(defaultWorld(), SimulationConfig{});
  for (auto _ : state) {
    sim.command({0.3, 0.5});
    benchmark::DoNotOptimize(sim.step());
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(double(state.iterations()) * sim.config().step, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulationRealTimeFactor)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
