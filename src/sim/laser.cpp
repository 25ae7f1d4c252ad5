#include "assignment1/sim/laser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace assignment1::sim {

std::string validate(const LaserConfig& c) {
  if (c.beams < 2) return "laser beams must be at least 2";
  if (!(c.angle_max > c.angle_min)) return "laser angle_max must be greater than angle_min";
  if (!(c.range_min > 0.0 && c.range_max > c.range_min)) return "laser needs 0 < range_min < range_max";
  if (!(c.rate > 0.0)) return "laser rate must be > 0";
  if (!(c.noise_stddev >= 0.0)) return "laser noise_stddev must be >= 0";
  if (c.chassis_beams < 0 || 2 * c.chassis_beams > c.beams) return "laser chassis_beams out of range";
  if (c.chassis_segments.size() % 2 != 0) return "laser chassis_segments must come in pairs of points";
  return "";
}

namespace {
// Distance from a point inside a circle of radius r around the origin to its rim along d.
double distanceToRim(Vec2 p, Vec2 d, double r) {
  const double b = dot(p, d);
  const double c = dot(p, p) - r * r;
  const double disc = b * b - c;
  return disc < 0.0 ? 0.0 : -b + std::sqrt(disc);
}

// Distance from p along the unit direction d to the segment ab; infinity when it misses.
double distanceToSegment(Vec2 p, Vec2 d, Vec2 a, Vec2 b) {
  const Vec2 e{b.x - a.x, b.y - a.y}, w{a.x - p.x, a.y - p.y};
  const double den = d.x * e.y - d.y * e.x;
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = (w.x * e.y - w.y * e.x) / den;  // along the beam
  const double u = (w.x * d.y - w.y * d.x) / den;  // along the segment
  return t > 0.0 && u >= 0.0 && u <= 1.0 ? t : std::numeric_limits<double>::infinity();
}
}  // namespace

std::vector<Vec2> tiagoChassis() {
  // Each flank's groove: its outer wall (beams -110..-105 deg) and its floor (-104.7..-104 deg).
  std::vector<Vec2> s;
  for (const double side : {-1.0, 1.0}) {
    s.insert(s.end(), {{0.150, side * 0.1035}, {0.1745, side * 0.1035}});
    s.insert(s.end(), {{0.150, side * 0.121}, {0.1722, side * 0.121}});
  }
  return s;
}

Laser::Laser(const LaserConfig& config) : config_(config) {
  const LaserConfig& c = config_;
  const Vec2 mount{c.mount_x, c.mount_y};
  for (int i = 0; i < c.beams; ++i) {
    const double bearing = c.angle_min + i * c.angleIncrement();
    const Vec2 dir{std::cos(bearing), std::sin(bearing)};
    local_directions_.push_back(dir);
    double max_range = c.range_max;
    if (c.chassis_occlusion && !c.chassis_segments.empty()) {
      for (size_t k = 0; k + 1 < c.chassis_segments.size(); k += 2)
        max_range =
            std::min(max_range, distanceToSegment(mount, dir, c.chassis_segments[k], c.chassis_segments[k + 1]));
    } else if (c.chassis_occlusion && (i < c.chassis_beams || i >= c.beams - c.chassis_beams)) {
      max_range = std::min(c.range_max, distanceToRim(mount, dir, c.chassis_radius));
    }
    max_ranges_.push_back(max_range);
  }
}

void Laser::scan(const Scene& scene, const Pose2D& start, const Pose2D& end, std::mt19937* rng, Scan* out) const {
  const LaserConfig& c = config_;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  out->angle_min = c.angle_min;
  out->angle_increment = c.angleIncrement();
  out->range_min = c.range_min;
  out->range_max = c.range_max;
  std::vector<float>& ranges = out->ranges;
  ranges.assign(size_t(c.beams), kInf);
  std::normal_distribution<double> noise(0.0, c.noise_stddev);
  const bool noisy = rng != nullptr && c.noise_stddev > 0.0;
  const double dyaw = normalizeAngle(end.yaw - start.yaw);
  const Vec2 mount{c.mount_x, c.mount_y};

  std::vector<Beam> beams(size_t(c.beams));
  double cs = std::cos(start.yaw), sn = std::sin(start.yaw);
  for (size_t i = 0; i < beams.size(); ++i) {
    const double t = double(i) / double(c.beams - 1);
    if (dyaw != 0.0) cs = std::cos(start.yaw + t * dyaw), sn = std::sin(start.yaw + t * dyaw);
    const Vec2 base{start.x + t * (end.x - start.x), start.y + t * (end.y - start.y)};
    const Vec2 l = local_directions_[i];
    beams[i] = {{base.x + cs * mount.x - sn * mount.y, base.y + sn * mount.x + cs * mount.y},
                {cs * l.x - sn * l.y, sn * l.x + cs * l.y},
                max_ranges_[i]};
  }
  std::vector<double> hits(beams.size());
  scene.castFan(beams.data(), beams.size(), c.height, hits.data());
  for (size_t i = 0; i < beams.size(); ++i) {
    double r = hits[i];
    if (std::isinf(r) && beams[i].max_range < c.range_max) r = beams[i].max_range;  // the chassis
    if (!std::isfinite(r)) continue;
    if (noisy) r += noise(*rng);
    if (r > c.range_max) continue;
    ranges[i] = r < c.range_min ? -kInf : float(r);
  }
}

}  // namespace assignment1::sim
