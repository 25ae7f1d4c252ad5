// The default detector (circle_fit mode): the scan split into segments at jumps, a circle
// fitted to each, pieces of one table merged, and the checks that tell a table from a wall, a
// corner or a leg; and the fits it uses (fitCircle, fitPolyline).
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "table_detector_modes.h"

namespace assignment1::mission {

using detail::summarise;

namespace {

// Beams within about 78 degrees of the normal weigh by 1 / cos^2 of their incidence, the rest as
// at 78 (weights up to 25): measured on generated worlds, caps of 0.1-0.3 give the same errors.
constexpr double kMinCosIncidence = 0.2;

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

}  // namespace

namespace detail {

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

}  // namespace detail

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

}  // namespace assignment1::mission
