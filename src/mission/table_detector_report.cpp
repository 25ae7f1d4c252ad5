// The report's detector (report, 1.3): DBSCAN of the scan's points, then every cluster of
// small enough variance is a table, at its centroid.
#include <algorithm>
#include <vector>

#include "table_detector_modes.h"

namespace assignment1::mission {

using detail::summarise;

namespace {

// DBSCAN with min_points = 1 is single linkage at eps: clusters are the connected components
// of "closer than eps". In a scan most links join neighbouring returns, so runs of linked
// neighbours are built first in one pass; then only runs whose eps-grown bounds overlap are
// compared, pair by pair, stopping at the first link. Same clusters, far fewer distances.
std::vector<Cluster> singleLinkage(const std::vector<Vec2>& pts, double eps) {
  const double eps2 = eps * eps;
  auto close = [&](const Vec2& a, const Vec2& b) { return dot(a - b, a - b) <= eps2; };
  struct Run {
    size_t begin, end;
    Vec2 lo, hi;
  };
  std::vector<Run> runs;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (runs.empty() || !close(pts[i - 1], pts[i])) runs.push_back({i, i, pts[i], pts[i]});
    Run& r = runs.back();
    r.end = i + 1;
    r.lo = {std::min(r.lo.x, pts[i].x), std::min(r.lo.y, pts[i].y)};
    r.hi = {std::max(r.hi.x, pts[i].x), std::max(r.hi.y, pts[i].y)};
  }
  std::vector<size_t> parent(runs.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t a = 0; a < runs.size(); ++a)
    for (size_t b = a + 1; b < runs.size(); ++b) {
      const Run &ra = runs[a], &rb = runs[b];
      if (ra.lo.x - eps > rb.hi.x || rb.lo.x - eps > ra.hi.x || ra.lo.y - eps > rb.hi.y || rb.lo.y - eps > ra.hi.y)
        continue;
      if (root(a) == root(b)) continue;
      bool linked = false;
      for (size_t i = ra.begin; i < ra.end && !linked; ++i)
        for (size_t j = rb.begin; j < rb.end && !linked; ++j) linked = close(pts[i], pts[j]);
      if (linked) parent[root(a)] = root(b);
    }
  std::vector<int> cluster_of_root(runs.size(), -1);
  std::vector<Cluster> clusters;
  for (size_t r = 0; r < runs.size(); ++r) {
    int& id = cluster_of_root[root(r)];
    if (id < 0) id = int(clusters.size()), clusters.emplace_back();
    Cluster& c = clusters[size_t(id)];
    c.points.insert(c.points.end(), pts.begin() + long(runs[r].begin), pts.begin() + long(runs[r].end));
  }
  for (Cluster& c : clusters) summarise(&c);
  return clusters;
}

// DBSCAN for min_points > 1. Neighbours come from a grid of eps-sized cells (the 3 x 3 cells
// around a point), not from all n^2 pairs.
std::vector<Cluster> gridDbscan(const std::vector<Vec2>& pts, double eps, int min_points) {
  const size_t n = pts.size();
  std::vector<Cluster> clusters;
  if (n == 0) return clusters;
  Vec2 lo = pts[0], hi = pts[0];
  for (const Vec2& p : pts)
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  const int w = int((hi.x - lo.x) / eps) + 1, h = int((hi.y - lo.y) / eps) + 1;
  std::vector<int> cell_of(n), start(size_t(w) * size_t(h) + 1, 0), order(n);
  for (size_t i = 0; i < n; ++i) {
    cell_of[i] = int((pts[i].y - lo.y) / eps) * w + int((pts[i].x - lo.x) / eps);
    ++start[size_t(cell_of[i]) + 1];
  }
  for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < n; ++i) order[size_t(fill[size_t(cell_of[i])]++)] = int(i);
  }
  const double eps2 = eps * eps;
  std::vector<int> found;
  auto neighbours = [&](size_t i) {
    found.clear();
    const int cx = cell_of[i] % w, cy = cell_of[i] / w;
    for (int y = std::max(0, cy - 1); y <= std::min(h - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(w - 1, cx + 1); ++x) {
        const int c = y * w + x;
        for (int k = start[size_t(c)]; k < start[size_t(c) + 1]; ++k) {
          const Vec2 d = pts[size_t(order[size_t(k)])] - pts[i];
          if (d.x * d.x + d.y * d.y <= eps2) found.push_back(order[size_t(k)]);
        }
      }
  };
  std::vector<int> label(n, -1);  // -1 unvisited, -2 noise, else the cluster
  std::vector<int> queue;
  for (size_t i = 0; i < n; ++i) {
    if (label[i] != -1) continue;
    neighbours(i);
    if (int(found.size()) < min_points) {
      label[i] = -2;
      continue;
    }
    const int id = int(clusters.size());
    clusters.emplace_back();
    label[i] = id;
    queue.assign(found.begin(), found.end());
    while (!queue.empty()) {
      const size_t j = size_t(queue.back());
      queue.pop_back();
      if (label[j] == -2) label[j] = id;  // a border point
      if (label[j] != -1) continue;
      label[j] = id;
      neighbours(j);
      if (int(found.size()) >= min_points) queue.insert(queue.end(), found.begin(), found.end());
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (label[i] >= 0) clusters[size_t(label[i])].points.push_back(pts[i]);
  for (Cluster& c : clusters) summarise(&c);
  return clusters;
}

}  // namespace

std::vector<Cluster> dbscan(const std::vector<Vec2>& points, double eps, int min_points) {
  return min_points <= 1 ? singleLinkage(points, eps) : gridDbscan(points, eps, min_points);
}

namespace detail {

Detection reportMode(const Scan& scan, const DetectorConfig& cfg) {
  std::vector<Vec2> pts;
  const int n = int(scan.ranges.size());
  for (int i = cfg.ignored_beams; i < n - cfg.ignored_beams; ++i)
    if (scan.valid(size_t(i))) pts.push_back(scan.point(size_t(i)));
  Detection d;
  d.clusters = dbscan(pts, cfg.eps, cfg.min_points);
  for (Cluster& c : d.clusters) {
    c.is_table = c.variance <= cfg.variance_threshold;
    c.center = c.centroid;
    if (c.is_table) d.tables.push_back(c.center);
  }
  return d;
}

}  // namespace detail

}  // namespace assignment1::mission
