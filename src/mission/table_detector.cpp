// The table detector: the mode a configuration names, and what the modes share. Each mode is a
// file of its own: table_detector_circle_fit.cpp (the default), table_detector_report.cpp and
// table_detector_seed_code.cpp.
#include "assignment1/mission/table_detector.h"

#include <limits>

#include "table_detector_modes.h"

namespace assignment1::mission {

namespace detail {

void summarise(Cluster* c) {
  Vec2 sum;
  for (const Vec2& p : c->points) sum = sum + p;
  c->centroid = (1.0 / double(c->points.size())) * sum;
  double v = 0.0;
  for (const Vec2& p : c->points) v += dot(p - c->centroid, p - c->centroid);
  c->variance = v / double(c->points.size());
}

}  // namespace detail

const char* modeName(DetectorConfig::Mode mode) {
  switch (mode) {
    case DetectorConfig::Mode::kReport:
      return "report";
    case DetectorConfig::Mode::kSeedCode:
      return "seed_code";
    case DetectorConfig::Mode::kCircleFit:
      break;
  }
  return "circle_fit";
}

bool parseMode(const std::string& name, DetectorConfig::Mode* mode) {
  for (const auto m :
       {DetectorConfig::Mode::kCircleFit, DetectorConfig::Mode::kReport, DetectorConfig::Mode::kSeedCode})
    if (name == modeName(m)) return *mode = m, true;
  return false;
}

Detection detectTables(const Scan& scan, const DetectorConfig& config) {
  switch (config.mode) {
    case DetectorConfig::Mode::kReport:
      return detail::reportMode(scan, config);
    case DetectorConfig::Mode::kSeedCode:
      return detail::seedCodeMode(scan, config);
    case DetectorConfig::Mode::kCircleFit:
      break;
  }
  return detail::circleFitMode(scan, config);
}

Scan averageScans(const std::vector<Scan>& scans) {
  if (scans.empty()) return {};
  Scan out = scans.front();
  for (size_t i = 0; i < out.ranges.size(); ++i) {
    double sum = 0.0;
    bool all = true;
    for (const Scan& s : scans) {
      if (i >= s.ranges.size() || !s.valid(i)) {
        all = false;
        break;
      }
      sum += s.ranges[i];
    }
    out.ranges[i] = all ? float(sum / double(scans.size())) : std::numeric_limits<float>::infinity();
  }
  return out;
}

}  // namespace assignment1::mission
