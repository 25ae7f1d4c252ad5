// Figures for the mission's algorithms (doc/benchmarks.md): detection time per 666-beam
// scan in both modes, the centre error of both modes on the default world, and the corridor
// law's time per scan.
#include <benchmark/benchmark.h>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/mission/corridor_law.h"
#include "assignment1/mission/mission.h"
#include "assignment1/mission/table_detector.h"

using namespace assignment1;
using namespace assignment1::mission;

namespace {
const sim::World& defaultWorld() {
  static const sim::World w = sim::loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  return w;
}
const std::vector<Pose2D> kPoseB = {
    {11, 0, -kPi / 4}, {12, -2, 0}, {11, 1, -kPi / 2}, {10.5, 1, 0.5}, {10.8, -0.2, -0.4}};

std::vector<Scan> scansAt(const Pose2D& pose, int count, unsigned seed) {
  return closed_loop::laserScans(defaultWorld(), pose, count, seed);
}

void detect(benchmark::State& state, DetectorConfig::Mode mode) {
  const Scan scan = scansAt(kPoseB[0], 1, 3).front();
  DetectorConfig cfg;
  cfg.mode = mode;
  for (auto _ : state) benchmark::DoNotOptimize(detectTables(scan, cfg).tables.size());
}
void BM_DetectReportMode(benchmark::State& state) { detect(state, DetectorConfig::Mode::kReport); }
void BM_DetectCircleFitMode(benchmark::State& state) { detect(state, DetectorConfig::Mode::kCircleFit); }
BENCHMARK(BM_DetectReportMode)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DetectCircleFitMode)->Unit(benchmark::kMicrosecond);

// Centre error over the five Pose_B examples, as the server runs it (5 averaged scans),
// against the world file; a detection farther than 0.4 m from every table is a false one.
void accuracy(benchmark::State& state, DetectorConfig::Mode mode) {
  std::vector<Vec2> truth;
  for (const sim::Obstacle& o : defaultWorld().obstacles)
    if (o.footprint.kind == sim::Footprint::Kind::kCircle) truth.push_back(o.footprint.center);
  double sum = 0, worst = 0;
  int found = 0, false_ones = 0;
  for (auto _ : state) {
    sum = worst = 0;
    found = false_ones = 0;
    for (size_t k = 0; k < kPoseB.size(); ++k) {
      DetectorConfig cfg;
      cfg.mode = mode;
      const Detection d = detectTables(averageScans(scansAt(kPoseB[k], 5, unsigned(11 + k))), cfg);
      const Pose2D laser = kPoseB[k].compose({0.202, 0.0, 0.0});
      for (const Vec2& t : d.tables) {
        double e = 1e9;
        for (const Vec2& c : truth) e = std::min(e, norm(laser.transform(t) - c));
        if (e > 0.4) {
          ++false_ones;
          continue;
        }
        ++found;
        sum += e;
        worst = std::max(worst, e);
      }
    }
  }
  state.counters["tables_found"] = found;
  state.counters["false_detections"] = false_ones;
  state.counters["mean_error_cm"] = found ? 100.0 * sum / found : 0.0;
  state.counters["max_error_cm"] = 100.0 * worst;
}
void BM_AccuracyReportMode(benchmark::State& state) { accuracy(state, DetectorConfig::Mode::kReport); }
void BM_AccuracyCircleFitMode(benchmark::State& state) { accuracy(state, DetectorConfig::Mode::kCircleFit); }
BENCHMARK(BM_AccuracyReportMode)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_AccuracyCircleFitMode)->Unit(benchmark::kMillisecond)->Iterations(1);

// Both corridor laws from a 5 x 5 x 5 grid of starts over the start box (x, y within 0.3 m of
// the start, yaw within 20 degrees): how many reach the end with no collision, how long they
// take, and where the end is detected.
void corridorSweep(benchmark::State& state, CorridorLawConfig::Mode mode) {
  int good = 0;
  double t_min = 1e9, t_max = 0, x_min = 1e9, x_max = 0;
  for (auto _ : state) {
    for (double dx : {-0.3, -0.15, 0.0, 0.15, 0.3})
      for (double dy : {-0.3, -0.15, 0.0, 0.15, 0.3})
        for (double deg : {-20.0, -10.0, 0.0, 10.0, 20.0}) {
          sim::World w = defaultWorld();
          w.start = {dx, dy, deg * kPi / 180};
          sim::Simulation s(w, sim::SimulationConfig{});
          CorridorLawConfig c;
          c.mode = mode;
          const closed_loop::MissionRun r = closed_loop::driveCorridor(s, c);
          if (!r.corridor_done || r.collisions > 0) continue;
          ++good;
          t_min = std::min(t_min, r.corridor_seconds), t_max = std::max(t_max, r.corridor_seconds);
          x_min = std::min(x_min, r.corridor_end_pose.x), x_max = std::max(x_max, r.corridor_end_pose.x);
        }
  }
  state.counters["starts_through"] = good;
  state.counters["sim_s_min"] = t_min;
  state.counters["sim_s_max"] = t_max;
  state.counters["end_x_min"] = x_min;
  state.counters["end_x_max"] = x_max;
}
void BM_CorridorSweepReportLaw(benchmark::State& state) { corridorSweep(state, CorridorLawConfig::Mode::kReport); }
void BM_CorridorSweepCenteringLaw(benchmark::State& state) {
  corridorSweep(state, CorridorLawConfig::Mode::kCentering);
}
BENCHMARK(BM_CorridorSweepReportLaw)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_CorridorSweepCenteringLaw)->Unit(benchmark::kMillisecond)->Iterations(1);

// The whole default mission in-process (start, corridor with the law, Pose_B (11, 0, -45 deg),
// detection): the server's Mission and move_base_lite's Navigator on the simulator core.
void BM_WholeMissionInProcess(benchmark::State& state) {
  double sim_s = 0.0, succeeded = 0.0, tables = 0.0;
  for (auto _ : state) {
    sim::Simulation s(defaultWorld(), sim::SimulationConfig{});
    const closed_loop::MissionRun r = closed_loop::runMission(s, {11.0, 0.0, -kPi / 4, true}, MissionConfig{});
    sim_s = r.seconds;
    succeeded = r.outcome == Mission::Outcome::kSucceeded;
    tables = double(r.tables.size());
  }
  state.counters["sim_seconds"] = sim_s;
  state.counters["succeeded"] = succeeded;
  state.counters["tables"] = tables;
}
BENCHMARK(BM_WholeMissionInProcess)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_CorridorLawPerScan(benchmark::State& state) {
  const Scan scan = scansAt({3.0, 0.1, 0.05}, 1, 5).front();
  CorridorLaw law{CorridorLawConfig{}};
  for (auto _ : state) benchmark::DoNotOptimize(law.update(scan).angular);
}
BENCHMARK(BM_CorridorLawPerScan)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
