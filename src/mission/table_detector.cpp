#include "assignment1/mission/table_detector.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace assignment1::mission {

namespace {

// Beams within about 78 degrees of the normal weigh by 1 / cos^2 of their incidence, the rest as
// at 78 (weights up to 25): measured on generated worlds, caps of 0.1-0.3 give the same errors.
constexpr double kMinCosIncidence = 0.2;

void summarise(Cluster* c) {
  Vec2 sum;
  for (const Vec2& p : c->points) sum = sum + p;
  c->centroid = (1.0 / double(c->points.size())) * sum;
  double v = 0.0;
  for (const Vec2& p : c->points) v += dot(p - c->centroid, p - c->centroid);
  c->variance = v / double(c->points.size());
}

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

// Splits the scan into runs of consecutive returns with no jump between neighbours.
std::vector<Cluster> segment(const Scan& scan, const DetectorConfig& cfg) {
  std::vector<Cluster> segments;
  const int n = int(scan.ranges.size());
  Cluster current;
  current.points.reserve(64);
  double last_range = 0.0;
  Vec2 last;
  auto flush = [&] {
    if (!current.points.empty()) {
      summarise(&current);
      segments.push_back(std::move(current));
    }
    current = Cluster();
    current.points.reserve(64);
  };
  // Beam directions by rotating the previous one (one sincos per scan, not per beam).
  const int first = cfg.ignored_beams;
  Vec2 dir{std::cos(scan.bearing(size_t(std::max(first, 0)))), std::sin(scan.bearing(size_t(std::max(first, 0))))};
  const Vec2 turn{std::cos(scan.angle_increment), std::sin(scan.angle_increment)};
  for (int i = first; i < n - cfg.ignored_beams;
       ++i, dir = {dir.x * turn.x - dir.y * turn.y, dir.x * turn.y + dir.y * turn.x}) {
    if (!scan.valid(size_t(i))) {
      flush();
      continue;
    }
    const Vec2 p = double(scan.ranges[size_t(i)]) * dir;
    const double r = scan.ranges[size_t(i)];
    if (!current.points.empty()) {
      const double spacing = std::min(r, last_range) * scan.angle_increment;
      if (norm(p - last) > std::max(cfg.jump_distance, cfg.jump_ratio * spacing)) flush();
    }
    current.points.push_back(p);
    last = p;
    last_range = r;
  }
  flush();
  return segments;
}

// The circle fit of a segment (or of merged segments) and the checks that need no neighbour:
// its size, a circle that bulges towards the laser, its radius, its residual.
const Vec2 kLaser{0.0, 0.0};  // the scan's origin

bool fitCandidate(Cluster* c, const DetectorConfig& cfg) {
  const bool known = cfg.table_radius > 0.0;
  const double residual = fitCircle(c->points, 0.0, &c->center, &c->radius, &kLaser);
  c->residual = residual;
  // A table's arc bulges towards the laser: its centre lies beyond its points.
  if (!(norm(c->center) > norm(c->centroid))) return false;
  const double lo = known ? cfg.table_radius : cfg.min_table_radius,
               hi = known ? cfg.table_radius : cfg.max_table_radius;
  const bool size_ok = c->radius >= lo - cfg.radius_tolerance && c->radius <= hi + cfg.radius_tolerance;
  return size_ok && residual <= cfg.max_residual;
}

Detection circleFitMode(const Scan& scan, const DetectorConfig& cfg) {
  Detection d;
  d.clusters = segment(scan, cfg);
  const bool known = cfg.table_radius > 0.0;
  const double largest = (known ? cfg.table_radius : cfg.max_table_radius) + cfg.radius_tolerance;
  std::vector<size_t> candidates;
  for (size_t i = 0; i < d.clusters.size(); ++i) {
    Cluster& c = d.clusters[i];
    if (int(c.points.size()) < cfg.min_segment_points || norm(c.centroid) > cfg.max_range) continue;
    // A table's visible arc is never wider than its diameter: longer segments are walls.
    if (norm(c.points.back() - c.points.front()) > 2.0 * largest) continue;
    if (fitCandidate(&c, cfg)) candidates.push_back(i);
  }
  // A table seen past something nearer (a desk leg, another table's edge) is cut in pieces:
  // pieces whose circles coincide (centres closer than the smaller radius: two tables' centres
  // are at least their radii apart) and whose points fit one circle are one table.
  std::vector<bool> merged(d.clusters.size(), false);
  for (size_t a = 0; a < candidates.size(); ++a) {
    Cluster& ca = d.clusters[candidates[a]];
    if (merged[candidates[a]]) continue;
    for (size_t b = a + 1; b < candidates.size(); ++b) {
      Cluster& cb = d.clusters[candidates[b]];
      if (merged[candidates[b]] || norm(ca.center - cb.center) >= std::min(ca.radius, cb.radius)) continue;
      Cluster both;
      both.points = ca.points;
      both.points.insert(both.points.end(), cb.points.begin(), cb.points.end());
      summarise(&both);
      if (!fitCandidate(&both, cfg)) continue;
      ca = std::move(both);
      cb.points.clear();
      merged[candidates[b]] = true;
    }
  }
  // Pieces too short to fit alone (a few returns between two occluders) whose every return
  // lies on a table's circle join it.
  for (size_t i : candidates) {
    Cluster& c = d.clusters[i];
    if (merged[i]) continue;
    const double on_circle = std::max(3.0 * c.residual, 0.01);
    for (size_t j = 0; j < d.clusters.size(); ++j) {
      Cluster& piece = d.clusters[j];
      if (j == i || merged[j] || piece.points.empty() || int(piece.points.size()) >= cfg.min_segment_points) continue;
      bool on = true;
      for (const Vec2& p : piece.points) on = on && std::abs(norm(p - c.center) - c.radius) < on_circle;
      if (!on) continue;
      Cluster both;
      both.points = j < i ? piece.points : c.points;
      const std::vector<Vec2>& second = j < i ? c.points : piece.points;
      both.points.insert(both.points.end(), second.begin(), second.end());
      summarise(&both);
      if (!fitCandidate(&both, cfg)) continue;
      c = std::move(both);
      piece.points.clear();
      merged[j] = true;
    }
  }
  for (size_t i : candidates) {
    Cluster& c = d.clusters[i];
    if (merged[i]) continue;
    // Nearly half the circle is in view, less where something nearer hides part of it; a short
    // run of a wall or a box side that a circle happens to fit spans a few degrees only.
    const Vec2 a = c.points.front() - c.center, b = c.points.back() - c.center;
    c.arc_angle = std::atan2(std::abs(a.x * b.y - a.y * b.x), dot(a, b));
    if (c.arc_angle < cfg.min_arc_angle) continue;
    // A corner (two sides of a box, a wall's end and side) fits two lines better than a circle.
    c.line_residual = fitPolyline(c.points);
    if (!(c.residual < cfg.corner_ratio * c.line_residual)) continue;
    // A known radius: fitting the centre alone halves the error of a free fit.
    if (known) c.residual = fitCircle(c.points, cfg.table_radius, &c.center, &c.radius, &kLaser);
    c.is_table = true;
  }
  // The merged pieces are gone; the tables in scan order.
  std::vector<Cluster> kept;
  for (size_t i = 0; i < d.clusters.size(); ++i)
    if (!merged[i]) kept.push_back(std::move(d.clusters[i]));
  d.clusters = std::move(kept);
  for (const Cluster& c : d.clusters)
    if (c.is_table) d.tables.push_back(c.center);
  return d;
}

}  // namespace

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

std::vector<Cluster> dbscan(const std::vector<Vec2>& points, double eps, int min_points) {
  return min_points <= 1 ? singleLinkage(points, eps) : gridDbscan(points, eps, min_points);
}

double fitPolyline(const std::vector<Vec2>& pts) {
  const size_t n = pts.size();
  if (n < 3) return 0.0;
  // Prefix sums of the coordinates about the mean: the scatter of any run in O(1).
  Vec2 mean;
  for (const Vec2& p : pts) mean = mean + p;
  mean = (1.0 / double(n)) * mean;
  std::vector<std::array<double, 5>> sum(n + 1, {0, 0, 0, 0, 0});
  for (size_t i = 0; i < n; ++i) {
    const Vec2 q = pts[i] - mean;
    sum[i + 1] = {sum[i][0] + q.x, sum[i][1] + q.y, sum[i][2] + q.x * q.x, sum[i][3] + q.x * q.y,
                  sum[i][4] + q.y * q.y};
  }
  // Sum of squared distances of points [a, b] (inclusive) from their total-least-squares line.
  auto sse = [&](size_t a, size_t b) {
    const double m = double(b + 1 - a);
    double s[5];
    for (int k = 0; k < 5; ++k) s[k] = sum[b + 1][size_t(k)] - sum[a][size_t(k)];
    const double cxx = s[2] - s[0] * s[0] / m, cxy = s[3] - s[0] * s[1] / m, cyy = s[4] - s[1] * s[1] / m;
    return std::max(0.0, 0.5 * (cxx + cyy) - std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy));
  };
  double best = sse(0, n - 1) / double(n);
  for (size_t k = 2; k + 2 < n; ++k) best = std::min(best, (sse(0, k) + sse(k, n - 1)) / double(n + 1));
  return std::sqrt(best);
}

double fitCircle(const std::vector<Vec2>& pts, double fixed_radius, Vec2* center, double* radius, const Vec2* laser) {
  const size_t n = pts.size();
  if (n < 3) {
    *center = n ? pts[0] : Vec2{};
    *radius = 0.0;
    return std::numeric_limits<double>::infinity();
  }
  // Algebraic start (Kasa): x^2 + y^2 + D x + E y + F = 0, least squares in coordinates about
  // the mean, through its 3 x 3 normal equations.
  Vec2 mean;
  for (const Vec2& p : pts) mean = mean + p;
  mean = (1.0 / double(n)) * mean;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const Vec2& p : pts) {
    const Vec2 q = p - mean;
    const Eigen::Vector3d row(q.x, q.y, 1.0);
    ata += row * row.transpose();
    atb -= row * (q.x * q.x + q.y * q.y);
  }
  const Eigen::Vector3d s = ata.ldlt().solve(atb);
  Eigen::Vector3d x(-0.5 * s(0), -0.5 * s(1), 0.0);  // centre (about the mean), radius
  x(2) = fixed_radius > 0.0 ? fixed_radius : std::sqrt(std::max(0.0, x(0) * x(0) + x(1) * x(1) - s(2)));
  // Geometric refinement (Gauss-Newton): minimise sum (|p - c| - r)^2; then, with the laser's
  // position known, sum w (|p - c| - r)^2 with w = 1 / cos^2 of the beam's incidence: a range
  // error e moves a point off the circle by e cos(incidence), so a grazing beam's point is the
  // surer one (the maximum-likelihood fit for range noise; w capped for beams near tangency).
  const bool free_radius = fixed_radius <= 0.0;
  for (int pass = 0; pass < (laser ? 2 : 1); ++pass)
    for (int iter = 0; iter < 20; ++iter) {
      Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
      Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
      for (const Vec2& p : pts) {
        const Vec2 q = p - mean;
        const double dx = q.x - x(0), dy = q.y - x(1), dist = std::max(std::sqrt(dx * dx + dy * dy), 1e-12);
        const Eigen::Vector3d j(-dx / dist, -dy / dist, free_radius ? -1.0 : 0.0);
        double w = 1.0;
        if (pass == 1) {
          const Vec2 beam = p - *laser;
          const double cos_incidence = std::abs(beam.x * dx + beam.y * dy) / std::max(norm(beam) * dist, 1e-12);
          w = 1.0 / std::max(cos_incidence * cos_incidence, kMinCosIncidence * kMinCosIncidence);
        }
        jtj += w * j * j.transpose();
        jtr += w * j * (dist - x(2));
      }
      if (!free_radius) jtj(2, 2) = 1.0;  // keeps the system regular; the radius step is 0
      const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
      x += step;
      if (step.squaredNorm() < 1e-14) break;  // steps under 0.1 um
    }
  *center = mean + Vec2{x(0), x(1)};
  *radius = x(2);
  double sum = 0.0;
  for (const Vec2& p : pts) sum += std::pow(norm(p - *center) - x(2), 2);
  return std::sqrt(sum / double(n));
}

Detection detectTables(const Scan& scan, const DetectorConfig& config) {
  switch (config.mode) {
    case DetectorConfig::Mode::kReport:
      return reportMode(scan, config);
    case DetectorConfig::Mode::kSeedCode:
      return seedCodeMode(scan, config);
    case DetectorConfig::Mode::kCircleFit:
      break;
  }
  return circleFitMode(scan, config);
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
