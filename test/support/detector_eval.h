// The table detector scored on generated worlds, in-process, as the server runs it: the
// laser at the world's Pose_B, `scans` noisy scans averaged beam by beam, the detection, and
// every reported table matched to the world's nearest cylinder. For the regression test and
// bench/detector_eval. No ROS.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/mission/table_detector.h"
#include "assignment1/worldgen/world_generator.h"

namespace assignment1::detector_eval {

struct TableScore {
  Vec2 center;  // the world's cylinder
  double radius = 0.0;
  double range = 0.0;    // laser to its centre
  bool in_view = false;  // the generator's flag (8 beams on it, all within 4 m)
  bool found = false;    // a reported table within match_distance
  double error = 0.0;    // centre error of that table, m
  double fitted_radius = 0.0;
};

struct FalseTable {
  Vec2 at;  // in the map frame
  double radius = 0.0;
  double nearest = 0.0;                       // distance to the nearest cylinder's centre
  const mission::Cluster* cluster = nullptr;  // in the detection scored (while it lives)
};

struct SeedScore {
  std::uint64_t seed = 0;
  std::vector<TableScore> tables;
  std::vector<FalseTable> false_tables;  // unmatched reports, and second reports of one cylinder
  int inViewFound() const {
    return int(std::count_if(tables.begin(), tables.end(), [](const TableScore& t) { return t.in_view && t.found; }));
  }
  int inViewMissed() const {
    return int(std::count_if(tables.begin(), tables.end(), [](const TableScore& t) { return t.in_view && !t.found; }));
  }
};

/// Scores the detection from `laser` (the laser's pose in the map) against the cylinders.
inline SeedScore score(const std::vector<worldgen::Table>& truth, const Pose2D& laser, const mission::Detection& d,
                       double match_distance = 0.1) {
  SeedScore s;
  for (const worldgen::Table& t : truth)
    s.tables.push_back({t.center, t.radius, norm(t.center - laser.position()), t.in_view});
  for (const mission::Cluster& c : d.clusters) {
    if (!c.is_table) continue;
    const Vec2 m = laser.transform(c.center);
    size_t best = 0;
    for (size_t k = 1; k < s.tables.size(); ++k)
      if (norm(m - s.tables[k].center) < norm(m - s.tables[best].center)) best = k;
    const double e = s.tables.empty() ? 1e9 : norm(m - s.tables[best].center);
    if (e < match_distance && !s.tables[best].found) {
      s.tables[best].found = true;
      s.tables[best].error = e;
      s.tables[best].fitted_radius = c.radius;
    } else {
      s.false_tables.push_back({m, c.radius, e, &c});
    }
  }
  return s;
}

/// The world of `seed` (generateWorld's defaults), detected from its Pose_B. With `detection`,
/// the detection is kept there (false_tables point into it).
inline SeedScore evaluateSeed(std::uint64_t seed, const mission::DetectorConfig& config, int scans,
                              mission::Detection* detection = nullptr) {
  const worldgen::GeneratedWorld g = worldgen::generateWorld(seed);
  const sim::SimulationConfig sim_config;
  const Pose2D laser = g.pose_b.compose({sim_config.laser.mount_x, sim_config.laser.mount_y, 0.0});
  mission::Detection local;
  mission::Detection& d = detection ? *detection : local;
  d = mission::detectTables(mission::averageScans(closed_loop::laserScans(g.world, g.pose_b, scans, unsigned(seed))),
                            config);
  SeedScore s = score(g.tables, laser, d);
  s.seed = seed;
  return s;
}

/// The p-th quantile (0..1) of `v`, nearest rank; 0 for none.
inline double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t k = size_t(std::ceil(p * double(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

}  // namespace assignment1::detector_eval
