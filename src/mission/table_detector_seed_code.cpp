// seed_code mode: the middle third's points linked at eps, and the clusters near the scan's
// smallest variance are tables, each step in the seed's own arithmetic.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "table_detector_modes.h"

namespace assignment1::mission::detail {

namespace {

// The seed's detector as its code runs it. Every step keeps the seed's arithmetic, so that
// the same scan gives the same clusters, in the same order, with the same centroids:
//  - beams: a LaserScan's angles are float32. Scan keeps angle_min and angle_increment only,
//    so angle_max is rebuilt as toLaserScanMsg publishes it: the last beam's bearing,
//    angle_min + (n - 1) * angle_increment, in double, rounded to float. The seed's beam count
//    (angle_max - angle_min) / angle_increment is then taken in float and truncated: n - 1,
//    or n - 2 when float rounding leaves it just short. A scan that came from a driver's
//    message may carry an angle_max an ulp off ours, which can move the window by one beam.
//  - points: bearing angle_min + angle_increment * i and r cos, r sin, all in float;
//  - clusters: connected components of "strictly closer than eps" (the seed grows each one
//    from its first unvisited point to every point reachable in steps shorter than eps),
//    numbered by their first point in beam order, the points of each in beam order;
//  - statistics: centroid = sum / count, variance = mean squared distance to it, in double.
std::vector<Vec2> seedWindowPoints(const Scan& scan, const DetectorConfig& cfg) {
  std::vector<Vec2> pts;
  const size_t n = scan.ranges.size();
  if (n == 0 || cfg.seed_window_parts <= 0) return pts;
  const float angle_min = float(scan.angle_min), increment = float(scan.angle_increment);
  const float angle_max = float(scan.angle_min + double(n - 1) * scan.angle_increment);
  const float span = angle_max - angle_min;
  const float beams = span / increment;
  // The seed's cast of a NaN or infinite count is undefined; here it means no beams. Its
  // loop never reads past `size`, nor does this one read past the ranges.
  if (!(beams >= 1.0f) || !std::isfinite(beams)) return pts;
  const long size = beams >= float(n) ? long(n) : long(beams);
  const long first = size * cfg.seed_window_begin / cfg.seed_window_parts;               // exclusive
  const long last = std::min(size * cfg.seed_window_end / cfg.seed_window_parts, size);  // exclusive
  for (long i = std::max(first + 1, 0L); i < last; ++i) {
    const float r = scan.ranges[size_t(i)];
    if (std::isinf(r) || std::isnan(r)) continue;
    const float a = angle_min + increment * float(i);
    const float x = r * std::cos(a), y = r * std::sin(a);  // float overloads, as the seed's
    pts.push_back({double(x), double(y)});
  }
  return pts;
}

}  // namespace

Detection seedCodeMode(const Scan& scan, const DetectorConfig& cfg) {
  const std::vector<Vec2> pts = seedWindowPoints(scan, cfg);
  const size_t m = pts.size();
  // Components by breadth-first search; a component's label is taken when its first point
  // (in beam order) is reached by the outer loop.
  std::vector<int> label(m, -1);
  std::vector<size_t> queue;
  int labels = 0;
  for (size_t s = 0; s < m; ++s) {
    if (label[s] >= 0) continue;
    label[s] = labels;
    queue.assign(1, s);
    for (size_t q = 0; q < queue.size(); ++q) {
      const Vec2 at = pts[queue[q]];
      for (size_t j = 0; j < m; ++j)
        if (label[j] < 0 && norm(pts[j] - at) < cfg.eps) label[j] = labels, queue.push_back(j);
    }
    ++labels;
  }
  Detection d;
  d.clusters.resize(size_t(labels));
  for (size_t i = 0; i < m; ++i) d.clusters[size_t(label[i])].points.push_back(pts[i]);
  double smallest = std::numeric_limits<double>::infinity();
  for (Cluster& c : d.clusters) {
    const double count = double(c.points.size());
    double sx = 0.0, sy = 0.0;
    for (const Vec2& p : c.points) sx += p.x, sy += p.y;
    c.centroid = {sx / count, sy / count};
    double v = 0.0;
    for (const Vec2& p : c.points) {
      const double dx = p.x - c.centroid.x, dy = p.y - c.centroid.y;
      v += dx * dx + dy * dy;
    }
    c.variance = v / count;
    c.center = c.centroid;
    smallest = std::min(smallest, c.variance);
  }
  // The seed's "global thresholding": near the scan's smallest variance, and not a lone
  // point (variance 0). The equality the seed also tests is implied by the margin unless the
  // margin is negative; it is kept for that case.
  for (Cluster& c : d.clusters) {
    const bool near_smallest = c.variance == smallest || std::abs(c.variance - smallest) <= cfg.seed_variance_margin;
    c.is_table = near_smallest && c.variance > 0.0;
    if (c.is_table) d.tables.push_back(c.center);
  }
  return d;
}

}  // namespace assignment1::mission::detail
