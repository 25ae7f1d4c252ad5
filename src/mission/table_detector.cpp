#include "assignment1/mission/table_detector.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace assignment1::mission {

namespace {

void summarise(Cluster* c) {
  Vec2 sum;
  for (const Vec2& p : c->points) sum = sum + p;
  c->centroid = (1.0 / double(c->points.size())) * sum;
  double v = 0.0;
  for (const Vec2& p : c->points) v += dot(p - c->centroid, p - c->centroid);
  c->variance = v / double(c->points.size());
}

// DBSCAN over the points in scan order; min_points = 1 makes it single-linkage at eps.
std::vector<Cluster> dbscan(const std::vector<Vec2>& pts, double eps, int min_points) {
  const size_t n = pts.size();
  std::vector<int> label(n, -1);  // -1 unvisited, -2 noise
  std::vector<Cluster> clusters;
  const double eps2 = eps * eps;
  auto neighbours = [&](size_t i) {
    std::vector<size_t> out;
    for (size_t j = 0; j < n; ++j)
      if (dot(pts[i] - pts[j], pts[i] - pts[j]) <= eps2) out.push_back(j);
    return out;
  };
  for (size_t i = 0; i < n; ++i) {
    if (label[i] != -1) continue;
    std::vector<size_t> seeds = neighbours(i);
    if (int(seeds.size()) < min_points) {
      label[i] = -2;
      continue;
    }
    const int id = int(clusters.size());
    clusters.emplace_back();
    label[i] = id;
    for (size_t k = 0; k < seeds.size(); ++k) {
      const size_t j = seeds[k];
      if (label[j] == -2) label[j] = id;  // border point
      if (label[j] != -1) continue;
      label[j] = id;
      const std::vector<size_t> more = neighbours(j);
      if (int(more.size()) >= min_points) seeds.insert(seeds.end(), more.begin(), more.end());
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

// Splits the scan into runs of consecutive returns with no jump between neighbours.
std::vector<Cluster> segment(const Scan& scan, const DetectorConfig& cfg) {
  std::vector<Cluster> segments;
  const int n = int(scan.ranges.size());
  Cluster current;
  double last_range = 0.0;
  Vec2 last;
  auto flush = [&] {
    if (!current.points.empty()) {
      summarise(&current);
      segments.push_back(std::move(current));
    }
    current = Cluster();
  };
  for (int i = cfg.ignored_beams; i < n - cfg.ignored_beams; ++i) {
    if (!scan.valid(size_t(i))) {
      flush();
      continue;
    }
    const Vec2 p = scan.point(size_t(i));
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

Detection circleFitMode(const Scan& scan, const DetectorConfig& cfg) {
  Detection d;
  d.clusters = segment(scan, cfg);
  for (Cluster& c : d.clusters) {
    if (int(c.points.size()) < cfg.min_segment_points || norm(c.centroid) > cfg.max_range) continue;
    Vec2 center;
    double radius = 0.0;
    const double residual = fitCircle(c.points, 0.0, &center, &radius);
    c.radius = radius;
    c.residual = residual;
    // A table's arc bulges towards the laser: its centre lies beyond its points.
    const bool convex = norm(center) > norm(c.centroid);
    if (!convex || std::abs(radius - cfg.table_radius) > cfg.radius_tolerance || residual > cfg.max_residual) continue;
    // The radius is known: fitting the centre alone halves the error of a free fit.
    c.residual = fitCircle(c.points, cfg.table_radius, &c.center, &c.radius);
    c.is_table = true;
    d.tables.push_back(c.center);
  }
  return d;
}

}  // namespace

double fitCircle(const std::vector<Vec2>& pts, double fixed_radius, Vec2* center, double* radius) {
  const size_t n = pts.size();
  if (n < 3) {
    *center = n ? pts[0] : Vec2{};
    *radius = 0.0;
    return std::numeric_limits<double>::infinity();
  }
  // Algebraic start (Kasa): x^2 + y^2 + D x + E y + F = 0, in coordinates about the mean.
  Vec2 mean;
  for (const Vec2& p : pts) mean = mean + p;
  mean = (1.0 / double(n)) * mean;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2 q = pts[i] - mean;
    a(Eigen::Index(i), 0) = q.x;
    a(Eigen::Index(i), 1) = q.y;
    a(Eigen::Index(i), 2) = 1.0;
    b(Eigen::Index(i)) = -(q.x * q.x + q.y * q.y);
  }
  const Eigen::Vector3d s = a.colPivHouseholderQr().solve(b);
  Eigen::Vector3d x(-0.5 * s(0), -0.5 * s(1), 0.0);  // centre (about the mean), radius
  x(2) = std::sqrt(std::max(0.0, x(0) * x(0) + x(1) * x(1) - s(2)));
  if (fixed_radius > 0.0) x(2) = fixed_radius;
  // Geometric refinement: minimise sum (|p - c| - r)^2.
  const int unknowns = fixed_radius > 0.0 ? 2 : 3;
  for (int iter = 0; iter < 20; ++iter) {
    Eigen::MatrixXd j(n, unknowns);
    Eigen::VectorXd res(n);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 q = pts[i] - mean;
      const double dx = q.x - x(0), dy = q.y - x(1), dist = std::max(std::hypot(dx, dy), 1e-12);
      res(Eigen::Index(i)) = dist - x(2);
      j(Eigen::Index(i), 0) = -dx / dist;
      j(Eigen::Index(i), 1) = -dy / dist;
      if (unknowns == 3) j(Eigen::Index(i), 2) = -1.0;
    }
    const Eigen::VectorXd step = (j.transpose() * j).ldlt().solve(-j.transpose() * res);
    x.head(unknowns) += step;
    if (step.norm() < 1e-9) break;
  }
  *center = mean + Vec2{x(0), x(1)};
  *radius = x(2);
  double sum = 0.0;
  for (const Vec2& p : pts) sum += std::pow(norm(p - *center) - x(2), 2);
  return std::sqrt(sum / double(n));
}

Detection detectTables(const Scan& scan, const DetectorConfig& config) {
  return config.mode == DetectorConfig::Mode::kReport ? reportMode(scan, config) : circleFitMode(scan, config);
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
