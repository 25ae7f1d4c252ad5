// Figures for the table detector on generated worlds (doc/server.md, "Detector figures"): for
// each seed, the world of generateWorld(seed), the laser at its Pose_B, `scans` noisy scans
// averaged, the detection, each reported table matched to a cylinder within 0.1 m. Prints
// recall on the in-view tables, false tables, centre and radius errors, per radius and range
// band.
//
//   detector_eval FIRST LAST [scans=20] [verbose=1] [report=1] [FIELD=VALUE ...]
//
// FIELD is a DetectorConfig field (min_table_radius=0.12, jump_ratio=4, ...). Tune on seeds
// 1000-9999 only: seeds from 20000 up are kept for the reported figures.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>

#include "assignment1/mission/mission.h"
#include "support/detector_eval.h"

using namespace assignment1;
using namespace assignment1::detector_eval;

namespace {
struct Band {
  std::string name;
  std::function<bool(const TableScore&)> in;
  int tables = 0, found = 0;
  std::vector<double> errors, radius_errors;
};

void print(const Band& b) {
  std::printf(
      "  %-22s %4d in view, %4d found (recall %.4f), centre error p50 %.2f p95 %.2f max %.2f cm, "
      "radius error p50 %.2f p95 %.2f max %.2f cm\n",
      b.name.c_str(), b.tables, b.found, b.tables ? double(b.found) / b.tables : 1.0, 100 * quantile(b.errors, 0.5),
      100 * quantile(b.errors, 0.95), 100 * quantile(b.errors, 1.0), 100 * quantile(b.radius_errors, 0.5),
      100 * quantile(b.radius_errors, 0.95), 100 * quantile(b.radius_errors, 1.0));
}
Pose2D laserOf(std::uint64_t seed) {
  const sim::SimulationConfig sc;
  return worldgen::generateWorld(seed).pose_b.compose({sc.laser.mount_x, sc.laser.mount_y, 0.0});
}

// Every segment with returns on the missed table, and what the detector's checks made of it.
void explainMiss(const TableScore& t, const mission::Detection& d, const Pose2D& laser,
                 const mission::DetectorConfig& cfg) {
  for (const mission::Cluster& c : d.clusters) {
    int on = 0;
    for (const Vec2& p : c.points) on += std::abs(norm(laser.transform(p) - t.center) - t.radius) < 0.03;
    if (on == 0) continue;
    Vec2 center;
    double r = 0;
    const double res = mission::fitCircle(c.points, 0.0, &center, &r);
    const Vec2 a = c.points.front() - center, b = c.points.back() - center;
    std::printf(
        "    segment of %zu returns (%d on it), chord %.3f, free fit r %.3f rms %.4f, convex %d, arc %.2f rad, "
        "polyline rms %.4f (ratio %.2f), centroid at %.2f m\n",
        c.points.size(), on, norm(c.points.back() - c.points.front()), r, res, norm(center) > norm(c.centroid),
        std::atan2(std::abs(a.x * b.y - a.y * b.x), dot(a, b)), mission::fitPolyline(c.points),
        res / std::max(1e-9, mission::fitPolyline(c.points)), norm(c.centroid));
  }
  (void)cfg;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s FIRST LAST [scans=20] [verbose=1] [FIELD=VALUE ...]\n", argv[0]);
    return 2;
  }
  const std::uint64_t first = std::strtoull(argv[1], nullptr, 10), last = std::strtoull(argv[2], nullptr, 10);
  mission::DetectorConfig cfg;
  int scans = mission::MissionConfig{}.detection_scans;
  bool verbose = false, dump = false;  // dump: one CSV line per reported table
  const std::map<std::string, double*> fields = {
      {"jump_distance", &cfg.jump_distance},       {"jump_ratio", &cfg.jump_ratio},
      {"min_table_radius", &cfg.min_table_radius}, {"max_table_radius", &cfg.max_table_radius},
      {"table_radius", &cfg.table_radius},         {"radius_tolerance", &cfg.radius_tolerance},
      {"max_residual", &cfg.max_residual},         {"max_range", &cfg.max_range},
      {"min_arc_angle", &cfg.min_arc_angle},       {"corner_ratio", &cfg.corner_ratio}};
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    const size_t eq = a.find('=');
    const std::string key = a.substr(0, eq), value = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (key == "scans")
      scans = std::atoi(value.c_str());
    else if (key == "verbose")
      verbose = value != "0";
    else if (key == "dump")
      dump = value != "0";
    else if (key == "report")
      cfg.mode = mission::DetectorConfig::Mode::kReport;
    else if (key == "min_segment_points")
      cfg.min_segment_points = std::atoi(value.c_str());
    else if (fields.count(key))
      *fields.at(key) = std::atof(value.c_str());
    else {
      std::fprintf(stderr, "unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  std::vector<Band> bands = {
      {"all", [](const TableScore&) { return true; }, 0, 0, {}, {}},
      {"radius 0.10-0.20", [](const TableScore& t) { return t.radius < 0.2; }, 0, 0, {}, {}},
      {"radius 0.20-0.30", [](const TableScore& t) { return t.radius >= 0.2 && t.radius < 0.3; }, 0, 0, {}, {}},
      {"radius 0.30-0.40", [](const TableScore& t) { return t.radius >= 0.3; }, 0, 0, {}, {}},
      {"range 0-2 m", [](const TableScore& t) { return t.range < 2.0; }, 0, 0, {}, {}},
      {"range 2-3 m", [](const TableScore& t) { return t.range >= 2.0 && t.range < 3.0; }, 0, 0, {}, {}},
      {"range 3-4 m", [](const TableScore& t) { return t.range >= 3.0 && t.range < 4.0; }, 0, 0, {}, {}},
      {"range 4+ m", [](const TableScore& t) { return t.range >= 4.0; }, 0, 0, {}, {}},
  };
  int false_tables = 0, out_of_view_found = 0, out_of_view = 0, seeds = 0;
  double seconds = 0.0;
  for (std::uint64_t seed = first; seed <= last; ++seed) {
    SeedScore s;
    mission::Detection detection;
    try {
      const auto t0 = std::chrono::steady_clock::now();
      s = evaluateSeed(seed, cfg, scans, &detection);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } catch (const std::exception& e) {
      std::printf("seed %llu: %s\n", (unsigned long long)seed, e.what());
      continue;
    }
    ++seeds;
    for (const TableScore& t : s.tables) {
      if (!t.in_view) {
        ++out_of_view;
        out_of_view_found += t.found;
        continue;
      }
      for (Band& b : bands)
        if (b.in(t)) {
          ++b.tables;
          if (t.found) {
            ++b.found;
            b.errors.push_back(t.error);
            b.radius_errors.push_back(std::abs(t.fitted_radius - t.radius));
          }
        }
      if (verbose && (!t.found || t.error > 0.02))
        std::printf("seed %llu: table (%.3f, %.3f) r %.3f at %.2f m %s%s\n", (unsigned long long)seed, t.center.x,
                    t.center.y, t.radius, t.range, t.found ? "found, error " : "MISSED",
                    t.found ? (std::to_string(100 * t.error) + " cm").c_str() : "");
      if (verbose && !t.found) explainMiss(t, detection, laserOf(seed), cfg);
    }
    false_tables += int(s.false_tables.size());
    if (dump) {
      const Pose2D laser = laserOf(seed);
      for (const mission::Cluster& c : detection.clusters) {
        if (!c.is_table) continue;
        bool is_false = false;
        for (const FalseTable& f : s.false_tables) is_false |= f.cluster == &c;
        double nearest = 1e9, true_r = 0;
        bool in_view = false;
        for (const TableScore& t : s.tables)
          if (norm(laser.transform(c.center) - t.center) < nearest)
            nearest = norm(laser.transform(c.center) - t.center), true_r = t.radius, in_view = t.in_view;
        std::printf("CSV,%llu,%d,%d,%zu,%.4f,%.4f,%.5f,%.3f,%.5f,%.3f,%.4f,%.4f\n", (unsigned long long)seed,
                    is_false ? 1 : 0, in_view ? 1 : 0, c.points.size(), norm(c.points.back() - c.points.front()),
                    c.radius, c.residual, c.arc_angle, c.line_residual, norm(c.centroid), nearest, true_r);
      }
    }
    if (verbose)
      for (const FalseTable& f : s.false_tables)
        std::printf(
            "seed %llu: FALSE table at (%.3f, %.3f) r %.3f, %.2f m from the nearest cylinder: %zu returns, "
            "chord %.3f, rms %.4f, arc %.2f rad, polyline rms %.4f (ratio %.2f), at %.2f m\n",
            (unsigned long long)seed, f.at.x, f.at.y, f.radius, f.nearest, f.cluster->points.size(),
            norm(f.cluster->points.back() - f.cluster->points.front()), f.cluster->residual, f.cluster->arc_angle,
            f.cluster->line_residual, f.cluster->residual / std::max(1e-9, f.cluster->line_residual),
            norm(f.cluster->centroid));
  }
  const int found = bands[0].found;
  const int matched = found + out_of_view_found;  // reports on a cylinder, in view or not
  std::printf("%d seeds (%llu-%llu), %d scans averaged: %d false tables, precision %.4f; out of view: %d of %d found\n",
              seeds, (unsigned long long)first, (unsigned long long)last, scans, false_tables,
              matched + false_tables ? double(matched) / (matched + false_tables) : 1.0, out_of_view_found,
              out_of_view);
  for (const Band& b : bands) print(b);
  std::printf("  %.1f ms per seed (world generation included)\n", 1000 * seconds / std::max(1, seeds));
  return 0;
}
