// evaluate_worlds: the whole mission, in-process, over generated worlds x starts in the start box.
// Each run is closed_loop::runMission (mission::Mission as the server runs it, nav::Navigator as
// move_base_lite runs it, on the simulator core), scored against the world file. Writes
// runs.csv (one row per run) and tables.csv (one row per table of a run) into --out; the
// summary and the plot are tools/evaluate's. All cores: one thread per core, each run alone.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/eval/scoring.h"
#include "assignment1/worldgen/world_generator.h"

using namespace assignment1;

namespace {

constexpr double kMatchDistance = 0.10;  // m: a reported table this close to a cylinder's centre is that table

const char* kUsage =
    "usage: evaluate_worlds --out DIR [--first-seed S] [--worlds N] [--starts M] [--law centering|report]\n"
    "                       [--detector circle_fit|report] [--no-control-law] [--jobs J]\n"
    "  The mission on N generated worlds (seeds S..S+N-1) from M starts each: start 0 is the world's,\n"
    "  the others drawn from the seed in the start box (x, y within 0.3 m, yaw within 20 deg).\n"
    "  Writes DIR/runs.csv and DIR/tables.csv. Defaults: S 20000, N 200, M 1, centering, circle_fit,\n"
    "  J = the number of cores.\n";

struct Options {
  std::string out;
  std::uint64_t first_seed = 20000;
  int worlds = 200, starts = 1, jobs = 0;
  mission::CorridorLawConfig::Mode law = mission::CorridorLawConfig::Mode::kCentering;
  mission::DetectorConfig::Mode detector = mission::DetectorConfig::Mode::kCircleFit;
  bool control_law = true;
};

[[noreturn]] void usageError(const std::string& why) {
  std::fprintf(stderr, "evaluate_worlds: %s (see --help)\n", why.c_str());
  std::exit(2);
}

long long number(const std::string& flag, const char* text, long long min, long long max) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < min || v > max)
    usageError(flag + " wants a whole number from " + std::to_string(min) + " to " + std::to_string(max) + ", not '" +
               text + "'");
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (a == "--no-control-law") {
      o.control_law = false;
      continue;
    }
    if (i + 1 >= argc) usageError(a.rfind("--", 0) == 0 ? a + " wants a value" : "unknown argument '" + a + "'");
    const char* v = argv[++i];
    if (a == "--out")
      o.out = v;
    else if (a == "--first-seed")
      o.first_seed = std::uint64_t(number(a, v, 0, 1LL << 53));
    else if (a == "--worlds")
      o.worlds = int(number(a, v, 1, 100000));
    else if (a == "--starts")
      o.starts = int(number(a, v, 1, 1000));
    else if (a == "--jobs")
      o.jobs = int(number(a, v, 1, 256));
    else if (a == "--law") {
      if (!mission::parseMode(v, &o.law)) usageError("--law is centering or report, not '" + std::string(v) + "'");
    } else if (a == "--detector") {
      if (!mission::parseMode(v, &o.detector))
        usageError("--detector is circle_fit, report or seed_code, not '" + std::string(v) + "'");
    } else {
      usageError("unknown argument '" + a + "'");
    }
  }
  if (o.out.empty()) usageError("--out DIR is required");
  if (o.jobs == 0) o.jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  return o;
}

/// Start `index` of a world: 0 its own, the others uniform in the box, from (seed, index) alone.
Pose2D startOf(const sim::World& world, std::uint64_t seed, int index) {
  if (index == 0) return world.start;
  std::mt19937_64 rng(seed * 1000003ULL + std::uint64_t(index));
  auto uniform = [&](double half) { return (double(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0) * half; };
  const double dx = uniform(0.3), dy = uniform(0.3), dyaw = uniform(20.0 * kPi / 180.0);
  return {world.start.x + dx, world.start.y + dy, normalizeAngle(world.start.yaw + dyaw)};
}

const char* stateName(mission::Mission::Outcome o) {
  switch (o) {
    case mission::Mission::Outcome::kSucceeded:
      return "SUCCEEDED";
    case mission::Mission::Outcome::kAborted:
      return "ABORTED";
    case mission::Mission::Outcome::kPreempted:
      return "PREEMPTED";
    default:
      return "ACTIVE";
  }
}

std::string csvText(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct RunRows {
  std::string run, tables;
};

RunRows evaluate(const Options& o, std::uint64_t seed, int start_index) {
  std::ostringstream run, tables;
  run.setf(std::ios::fixed);
  tables.setf(std::ios::fixed);
  const worldgen::GeneratedWorld g = worldgen::generateWorld(seed);
  sim::World world = g.world;
  world.start = startOf(g.world, seed, start_index);
  sim::Simulation sim(world, sim::SimulationConfig{});
  mission::MissionConfig cfg;
  cfg.law.mode = o.law;
  cfg.detector.mode = o.detector;
  const closed_loop::MissionRun r =
      closed_loop::runMission(sim, {g.pose_b.x, g.pose_b.y, g.pose_b.yaw, o.control_law}, cfg);

  std::vector<Vec2> reported;
  for (const mission::Table& t : r.tables) reported.push_back(t.position);
  std::vector<eval::TrueTable> truth;
  for (const worldgen::Table& t : g.tables) truth.push_back({t.center, t.in_view});
  const eval::TableScore score = eval::scoreTables(reported, truth, kMatchDistance);
  for (size_t j = 0; j < g.tables.size(); ++j) {
    const worldgen::Table& t = g.tables[j];
    const int m = score.match[j];
    tables << seed << ',' << start_index << ',' << j << ',' << std::setprecision(4) << t.radius << ','
           << (t.in_view ? 1 : 0) << ',' << norm(t.center - g.pose_b.position()) << ',' << t.wall_gap << ','
           << t.table_gap << ',' << (m >= 0 ? 1 : 0) << ',';
    if (m >= 0)
      tables << std::setprecision(5) << norm(reported[size_t(m)] - t.center) << ',' << r.tables[size_t(m)].radius;
    else
      tables << ',';
    tables << '\n';
  }
  for (size_t i = 0; i < r.tables.size(); ++i) {
    if (!score.is_false[i]) continue;  // a false table: no cylinder; its row says how far out it was
    tables << seed << ',' << start_index << ",-1,,0," << std::setprecision(4)
           << norm(r.tables[i].position - g.pose_b.position()) << ",,,0,," << r.tables[i].radius << '\n';
  }
  std::string bends;
  for (double b : g.bends) bends += (bends.empty() ? "" : " ") + worldgen::formatFixed(b * 180.0 / kPi, 1);
  run << seed << ',' << start_index << ',' << std::setprecision(3) << world.start.x << ',' << world.start.y << ','
      << std::setprecision(1) << world.start.yaw * 180.0 / kPi << ',' << std::setprecision(3) << g.corridor_width << ','
      << g.corridor_length << ",\"" << bends << "\"," << g.tables.size() << ',' << g.tables_in_view << ','
      << stateName(r.outcome) << ',' << r.collisions << ',' << (r.corridor_done ? 1 : 0) << ',' << std::setprecision(1)
      << r.corridor_seconds << ',' << r.seconds << ',' << score.found << ',' << score.missed << ','
      << score.false_tables << ',' << score.found_uncounted << ',' << std::setprecision(4) << score.max_error << ','
      << csvText(r.text) << '\n';
  return {run.str(), tables.str()};
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::ofstream runs_csv(o.out + "/runs.csv"), tables_csv(o.out + "/tables.csv");
  if (!runs_csv || !tables_csv) {
    std::fprintf(stderr, "evaluate_worlds: cannot write into '%s' (does the folder exist?)\n", o.out.c_str());
    return 1;
  }
  runs_csv << "seed,start,start_x,start_y,start_yaw_deg,corridor_width,corridor_length,bends_deg,tables,"
              "tables_in_view,state,collisions,corridor_done,corridor_s,sim_s,found,missed,false,"
              "found_out_of_view,max_error,text\n";
  tables_csv << "seed,start,table,radius,in_view,range_from_pose_b,wall_gap,table_gap,found,error,fitted_radius\n";

  const int total = o.worlds * o.starts;
  std::vector<RunRows> rows(static_cast<size_t>(total));
  std::atomic<int> next{0}, done{0};
  std::mutex print;
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min(o.jobs, total); ++j) {
    pool.emplace_back([&] {
      for (int k; (k = next++) < total;) {
        const std::uint64_t seed = o.first_seed + std::uint64_t(k / o.starts);
        try {
          rows[size_t(k)] = evaluate(o, seed, k % o.starts);
        } catch (const std::exception& e) {  // a seed the generator cannot make: say so, keep going
          std::lock_guard<std::mutex> lock(print);
          std::fprintf(stderr, "evaluate_worlds: seed %llu: %s\n", (unsigned long long)seed, e.what());
        }
        if (const int d = ++done; d % 20 == 0 || d == total) {
          std::lock_guard<std::mutex> lock(print);
          std::fprintf(stderr, "evaluate_worlds: %d of %d runs\n", d, total);
        }
      }
    });
  }
  for (std::thread& t : pool) t.join();
  for (const RunRows& r : rows) {  // in (seed, start) order, whatever order the threads took
    runs_csv << r.run;
    tables_csv << r.tables;
  }
  return 0;
}
