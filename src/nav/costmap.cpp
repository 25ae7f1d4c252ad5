#include "assignment1/nav/costmap.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace assignment1::nav {

namespace {
constexpr float kFar = 1e9f;

// 1D squared distance transform of f (Felzenszwalb & Huttenlocher 2012).
void transform1d(const float* f, int n, float* d, int* v, float* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kFar;
  z[1] = kFar;
  for (int q = 1; q < n; ++q) {
    float s = ((f[q] + float(q) * q) - (f[v[k]] + float(v[k]) * v[k])) / (2.0f * (q - v[k]));
    while (s <= z[k]) {
      --k;
      s = ((f[q] + float(q) * q) - (f[v[k]] + float(v[k]) * v[k])) / (2.0f * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kFar;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = float(q - v[k]) * float(q - v[k]) + f[v[k]];
  }
}
}  // namespace

std::vector<float> distanceTransform(const std::vector<uint8_t>& occupied, int width, int height) {
  const int n = std::max(width, height);
  std::vector<float> grid(occupied.size());
  std::vector<float> f(static_cast<size_t>(n)), d(static_cast<size_t>(n)), z(static_cast<size_t>(n) + 1);
  std::vector<int> v(static_cast<size_t>(n));
  for (size_t i = 0; i < occupied.size(); ++i) grid[i] = occupied[i] ? 0.0f : kFar;
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) f[size_t(y)] = grid[size_t(y) * size_t(width) + size_t(x)];
    transform1d(f.data(), height, d.data(), v.data(), z.data());
    for (int y = 0; y < height; ++y) grid[size_t(y) * size_t(width) + size_t(x)] = d[size_t(y)];
  }
  for (int y = 0; y < height; ++y) {
    float* row = &grid[size_t(y) * size_t(width)];
    std::copy(row, row + width, f.begin());
    transform1d(f.data(), width, d.data(), v.data(), z.data());
    for (int x = 0; x < width; ++x) row[x] = std::sqrt(d[size_t(x)]);
  }
  return grid;
}

void ScanBeams::set(const Pose2D& laser, const Scan& scan, double clear_range) {
  if (bearings_.size() != scan.ranges.size() || angle_min_ != scan.angle_min ||
      angle_increment_ != scan.angle_increment) {
    angle_min_ = scan.angle_min, angle_increment_ = scan.angle_increment;
    bearings_.resize(scan.ranges.size());
    for (size_t i = 0; i < bearings_.size(); ++i) bearings_[i] = polarToCartesian(1.0, scan.bearing(i));
  }
  ends_.clear();
  is_hit_.clear();
  // laser.transform(polarToCartesian(range, bearing)), its sine and cosine computed once.
  const double c = std::cos(laser.yaw), s = std::sin(laser.yaw);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    const bool hit = scan.valid(i);
    if (!hit && !(std::isinf(r) && r > 0)) continue;
    const double range = hit ? r : clear_range;
    const Vec2 p{range * bearings_[i].x, range * bearings_[i].y};
    ends_.push_back({laser.x + c * p.x - s * p.y, laser.y + s * p.x + c * p.y});
    is_hit_.push_back(hit);
  }
}

Costmap::Costmap(const Grid& map, const CostmapConfig& config) : map_(map), config_(config) {
  std::vector<uint8_t> occupied(map_.cells.size());
  for (size_t i = 0; i < occupied.size(); ++i) occupied[i] = map_.cells[i] > 50;  // -1 unknown counts as free
  static_clearance_ = distanceTransform(occupied, map_.width, map_.height);
  for (float& c : static_clearance_) c *= float(map_.resolution);
  clearance_ = static_clearance_;
  marked_.assign(map_.cells.size(), 0);
  mark_point_.assign(map_.cells.size(), Vec2{});
  listed_.assign(map_.cells.size(), 0);
  mark_d2_.assign(map_.cells.size(), std::numeric_limits<double>::infinity());
  is_pending_.assign(map_.cells.size(), 0);
  blocks_x_ = (map_.width + kBlock - 1) / kBlock, blocks_y_ = (map_.height + kBlock - 1) / kBlock;
  block_dirty_.assign(size_t(blocks_x_) * size_t(blocks_y_), 0);
  // The cells within two of a small obstacle of the map (a post, a desk's leg: at most
  // small_obstacle_cells cells, 8-connected) and of no other: where returns refine the map.
  std::vector<int> component(occupied.size(), -1);
  std::vector<size_t> sizes, stack;
  for (size_t i = 0; i < occupied.size(); ++i) {
    if (!occupied[i] || component[i] >= 0) continue;
    const int label = int(sizes.size());
    size_t size = 0;
    component[i] = label;
    stack.assign(1, i);
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      ++size;
      const int x = int(k % size_t(map_.width)), y = int(k / size_t(map_.width));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{x + dx, y + dy};
          if (!contains(n) || !occupied[index(n)] || component[index(n)] >= 0) continue;
          component[index(n)] = label;
          stack.push_back(index(n));
        }
    }
    sizes.push_back(size);
  }
  near_small_.assign(occupied.size(), 0);
  std::vector<uint8_t> near_large(occupied.size(), 0);
  for (size_t i = 0; i < occupied.size(); ++i) {
    if (component[i] < 0) continue;
    const bool small = int(sizes[size_t(component[i])]) <= config_.small_obstacle_cells;
    const int x = int(i % size_t(map_.width)), y = int(i / size_t(map_.width));
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (const Cell n{x + dx, y + dy}; contains(n)) (small ? near_small_ : near_large)[index(n)] = 1;
  }
  for (size_t i = 0; i < occupied.size(); ++i) near_small_[i] &= uint8_t(!near_large[i]);
}

bool Costmap::toCell(Vec2 p, Cell* c) const {
  *c = {int(std::floor((p.x - map_.origin.x) / map_.resolution)),
        int(std::floor((p.y - map_.origin.y) / map_.resolution))};
  return contains(*c);
}

Vec2 Costmap::toWorld(Cell c) const {
  return {map_.origin.x + (c.x + 0.5) * map_.resolution, map_.origin.y + (c.y + 0.5) * map_.resolution};
}

uint8_t Costmap::cost(Cell c) const {
  // The robot's centre can be anywhere in the cell: up to half a cell nearer (along the axes).
  const double d = clearance(c) - 0.5 * map_.resolution;
  if (d <= config_.robot_radius) return kLethal;
  if (d >= config_.inflation_radius) return 0;
  return uint8_t(std::lround(kMaxInflated * std::exp(-config_.cost_scaling * (d - config_.robot_radius))));
}

bool Costmap::freeAt(Vec2 p) const {
  Cell c;
  return toCell(p, &c) && !lethal(c);
}

void Costmap::mark(size_t k, uint8_t kind, Vec2 point) {
  if (marked_[k] == kind && mark_point_[k].x == point.x && mark_point_[k].y == point.y) return;
  marked_[k] = kind;
  mark_point_[k] = point;
  if (!listed_[k]) listed_[k] = 1, marks_.push_back(k);
  if (!is_pending_[k]) is_pending_[k] = 1, pending_.push_back(k);
}

void Costmap::unmark(size_t k) {
  marked_[k] = 0;
  if (!is_pending_[k]) is_pending_[k] = 1, pending_.push_back(k);
}

namespace {
// A direction's angle as a monotone function of it, in [0, 4), without trigonometry (its
// "diamond angle"): 0 along +x, 1 along +y, 2 along -x, 3 along -y. NaN for a zero vector.
double pseudoAngle(Vec2 v) {
  const double p = v.x / (std::abs(v.x) + std::abs(v.y));
  return v.y < 0 ? 3.0 + p : 1.0 - p;
}
constexpr int kClearingBins = 2048;
int clearingBin(double pseudo_angle) { return int(std::floor(pseudo_angle * (kClearingBins / 4.0))); }
}  // namespace

Costmap::Clearing Costmap::clearingDirections(Vec2 sensor) {
  // A beam clears a mark only in a cell it enters, short of raytrace_range, and only when it
  // passes within clear_tolerance of the mark's return. A mark lies in its cell: so farther
  // than raytrace_range and the cell's diagonal, none; a mark nearer than three cells may lie
  // in the sensor's own cell, or behind it: every beam (that never happens while the robot's
  // footprint is kept clear). Otherwise a beam that clears it has its direction within
  // asin(clear_tolerance / distance) of the mark's; with a margin of a micrometre and a bin.
  const double res = map_.resolution, reach = config_.raytrace_range + 2.0 * res;
  const double tolerance = config_.clear_tolerance + 1e-6;
  bool any = false;
  for (size_t k : marks_) {
    if (marked_[k] != 1) continue;
    const Vec2 q = mark_point_[k] - sensor;
    const double r = norm(q);
    if (!(r <= reach)) continue;
    if (!(r > 3.0 * res) || !(tolerance < 0.5 * r)) return Clearing::kAll;
    if (!any) clearing_bins_.assign(kClearingBins, 0), any = true;
    const double sin_a = tolerance / r, cos_a = std::sqrt(1.0 - sin_a * sin_a);
    const Vec2 u = (1.0 / r) * q;
    const int lo = clearingBin(pseudoAngle({u.x * cos_a + u.y * sin_a, u.y * cos_a - u.x * sin_a})) - 1;
    int hi = clearingBin(pseudoAngle({u.x * cos_a - u.y * sin_a, u.y * cos_a + u.x * sin_a})) + 1;
    if (hi < lo) hi += kClearingBins;  // across the +x axis
    for (int b = lo; b <= hi; ++b) clearing_bins_[size_t((b + kClearingBins) % kClearingBins)] = 1;
  }
  return any ? Clearing::kSome : Clearing::kNone;
}

void Costmap::clearAlong(Cell s, Vec2 sensor, Vec2 end, bool* changed) {
  const Vec2 d = end - sensor;
  const double len = norm(d);
  if (!(len > 0.0)) return;
  // Where the sensor sits inside its cell.
  const double res = map_.resolution, inf = std::numeric_limits<double>::infinity();
  const double fx = (sensor.x - map_.origin.x) / res - s.x, fy = (sensor.y - map_.origin.y) / res - s.y;
  // Clear the cells the beam crosses (grid traversal, Amanatides & Woo), short of its end.
  const double clear_len = std::min(len, config_.raytrace_range) - 0.5 * res;
  const Vec2 dir = (1.0 / len) * d;
  const int step_x = dir.x > 0 ? 1 : -1, step_y = dir.y > 0 ? 1 : -1;
  const double delta_x = dir.x != 0 ? res / std::abs(dir.x) : inf, delta_y = dir.y != 0 ? res / std::abs(dir.y) : inf;
  double next_x = dir.x != 0 ? (step_x > 0 ? 1.0 - fx : fx) * delta_x : inf;
  double next_y = dir.y != 0 ? (step_y > 0 ? 1.0 - fy : fy) * delta_y : inf;
  // The cell as an index, and the steps left along each axis before the beam leaves the map.
  ptrdiff_t k = ptrdiff_t(index(s));
  const ptrdiff_t row_step = step_y * ptrdiff_t(map_.width);
  int left_x = step_x > 0 ? map_.width - 1 - s.x : s.x, left_y = step_y > 0 ? map_.height - 1 - s.y : s.y;
  for (double t = 0.0; t < clear_len;) {
    // A mark goes only when the beam passes where it was seen: one that crosses its cell
    // beside the return (grazing a table's edge) says nothing about it. (A mark on the
    // map's own obstacle, 2, goes only with distance: the obstacle is there anyway.)
    if (marked_[size_t(k)] == 1) {
      const Vec2 q = mark_point_[size_t(k)] - sensor;
      const double along = q.x * dir.x + q.y * dir.y, off = std::abs(q.x * dir.y - q.y * dir.x);
      if (along < clear_len && off <= config_.clear_tolerance) unmark(size_t(k)), *changed = true;
    }
    if (next_x < next_y) {
      t = next_x, next_x += delta_x;
      if (--left_x < 0) break;
      k += step_x;
    } else {
      t = next_y, next_y += delta_y;
      if (--left_y < 0) break;
      k += row_step;
    }
  }
}

bool Costmap::updateFromScan(Vec2 sensor, Vec2 robot, const std::vector<Vec2>& ends, const std::vector<bool>& is_hit) {
  const double footprint = config_.robot_radius + map_.resolution;
  bool changed = false;
  Cell s;
  // Every beam clears first, and only then does every beam mark its return (as costmap_2d's
  // obstacle layer): a beam grazing a table on its way to the wall behind would otherwise
  // clear the cell its neighbour had just marked on the table's edge. Only the beams whose
  // direction can clear a mark are traced (clearingDirections).
  if (toCell(sensor, &s)) {
    const Clearing clearing = clearingDirections(sensor);
    for (const Vec2& end : ends) {
      if (clearing == Clearing::kNone) break;
      const double a = pseudoAngle(end - sensor);
      // (a zero or NaN direction clears nothing: clearAlong returns at once)
      if (clearing == Clearing::kAll || !(a >= 0.0 && a < 4.0) || clearing_bins_[size_t(clearingBin(a))])
        clearAlong(s, sensor, end, &changed);
    }
  }
  for (size_t i = 0; i < ends.size(); ++i) {
    if (!is_hit[i] || norm(ends[i] - sensor) > config_.obstacle_range || norm(ends[i] - robot) <= footprint) continue;
    Cell c;
    if (!toCell(ends[i], &c)) continue;
    // A return on one of the map's own obstacles is in the static layer already, but only to its
    // cell: on a small one near the robot it is marked too, where it is (a desk's leg can stand
    // 4 cm nearer than its cell says), and unmarked once the robot is farther (static_marks_
    // below). A wall's cells err less, and its returns' noise would narrow a tight passage.
    const bool on_static = static_clearance_[index(c)] <= 1.5 * map_.resolution;
    if (on_static && (!near_small_[index(c)] || norm(ends[i] - robot) > config_.static_refine_range)) continue;
    if (on_static && marked_[index(c)] == 0) static_marks_.push_back(index(c));
    changed |= marked_[index(c)] == 0;
    mark(index(c), on_static ? 2 : 1, ends[i]);
  }
  // static_marks_ holds exactly the cells marked 2: they go only here.
  for (size_t k = 0; k < static_marks_.size();) {
    const size_t i = static_marks_[k];
    if (norm(mark_point_[i] - robot) <= config_.static_refine_range) {
      ++k;
      continue;
    }
    unmark(i), changed = true;
    static_marks_[k] = static_marks_.back();
    static_marks_.pop_back();
  }
  // The footprint: the robot stands there, so nothing is (a mark there is stale or noise).
  const int reach = int(std::ceil(config_.robot_radius / map_.resolution)) + 1;
  Cell rc;
  toCell(robot, &rc);
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const Cell c{rc.x + dx, rc.y + dy};
      if (contains(c) && norm(toWorld(c) - robot) <= config_.robot_radius && marked_[index(c)] == 1)
        unmark(index(c)), changed = true;
    }
  if (changed) recomputeClearance();
  return changed;
}

int Costmap::markedCells() const { return int(std::count(marked_.begin(), marked_.end(), 1)); }

std::vector<Costmap::Mark> Costmap::marks() const {
  std::vector<Mark> out;
  for (size_t k : marks_)
    if (marked_[k])
      out.push_back({{int(k % size_t(map_.width)), int(k / size_t(map_.width))}, mark_point_[k], marked_[k] == 2});
  return out;
}

void Costmap::recomputeClearance() {
  const size_t w = size_t(map_.width);
  const double inf = std::numeric_limits<double>::infinity();
  const int full_reach = int(std::ceil((config_.inflation_radius + map_.resolution) / map_.resolution));
  // A mark on a static cell only corrects the static layer where it could make a cell lethal:
  // the inflation beyond is the static layer's already.
  const int static_reach = std::min(int(std::ceil(config_.robot_radius / map_.resolution)) + 2, full_reach);
  // Only the cells a changed mark reaches (before or after the change) can change: the blocks
  // that hold them go back to the static layer, and every mark that reaches into them is
  // applied there again; elsewhere each cell keeps what the same marks gave it.
  for (size_t k : pending_) {
    is_pending_[k] = 0;
    const int x = int(k % w), y = int(k / w);
    const int bx0 = std::max(x - full_reach, 0) / kBlock, bx1 = std::min(x + full_reach, map_.width - 1) / kBlock;
    const int by0 = std::max(y - full_reach, 0) / kBlock, by1 = std::min(y + full_reach, map_.height - 1) / kBlock;
    for (int by = by0; by <= by1; ++by)
      for (int bx = bx0; bx <= bx1; ++bx) {
        const size_t b = size_t(by) * size_t(blocks_x_) + size_t(bx);
        if (!block_dirty_[b]) block_dirty_[b] = 1, dirty_blocks_.push_back(b);
      }
  }
  pending_.clear();
  const auto cells_of = [&](size_t b, int* x0, int* x1, int* y0, int* y1) {
    *x0 = int(b % size_t(blocks_x_)) * kBlock, *x1 = std::min(*x0 + kBlock, map_.width) - 1;
    *y0 = int(b / size_t(blocks_x_)) * kBlock, *y1 = std::min(*y0 + kBlock, map_.height) - 1;
  };
  for (size_t b : dirty_blocks_) {
    int x0, x1, y0, y1;
    cells_of(b, &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y) {
      const ptrdiff_t a = ptrdiff_t(size_t(y) * w) + x0, e = ptrdiff_t(size_t(y) * w) + x1 + 1;
      std::fill(mark_d2_.begin() + a, mark_d2_.begin() + e, inf);
    }
  }
  size_t kept = 0;
  for (size_t k : marks_)
    if (marked_[k])
      marks_[kept++] = k;
    else
      listed_[k] = 0;
  marks_.resize(kept);

  // A mark's distances run to the return that made it, not to its cell's centre: the return
  // can lie anywhere in the cell, and the robot passing beside it must know where. Each cell
  // keeps the least squared distance (a sum of the mark's squared distances along x and along y),
  // and its clearance is the square root of that, which is the least of the marks' distances:
  // the square root and the rounding to float never reverse an order.
  const double res = map_.resolution;
  column_d2_.resize(size_t(2 * full_reach + 1));
  for (size_t i : marks_) {
    const int reach = marked_[i] == 2 ? static_reach : full_reach;
    const int x = int(i % w), y = int(i / w);
    const int x0 = std::max(x - reach, 0), x1 = std::min(x + reach, map_.width - 1);
    const int y0 = std::max(y - reach, 0), y1 = std::min(y + reach, map_.height - 1);
    bool columns = false;
    for (int by = y0 / kBlock; by <= y1 / kBlock; ++by)
      for (int bx = x0 / kBlock; bx <= x1 / kBlock; ++bx) {
        if (!block_dirty_[size_t(by) * size_t(blocks_x_) + size_t(bx)]) continue;
        const double px = (mark_point_[i].x - map_.origin.x) / res - 0.5;
        if (!columns) {
          for (int nx = x0; nx <= x1; ++nx) {
            const double ex = (nx - px) * res;
            column_d2_[size_t(nx - x0)] = ex * ex;
          }
          columns = true;
        }
        const double py = (mark_point_[i].y - map_.origin.y) / res - 0.5;
        const int cx0 = std::max(x0, bx * kBlock), cx1 = std::min(x1, bx * kBlock + kBlock - 1);
        const int cy0 = std::max(y0, by * kBlock), cy1 = std::min(y1, by * kBlock + kBlock - 1);
        const double* column = &column_d2_[size_t(cx0 - x0)];
        for (int ny = cy0; ny <= cy1; ++ny) {
          const double ey = (ny - py) * res, ey2 = ey * ey;
          double* row = &mark_d2_[size_t(ny) * w + size_t(cx0)];
          for (int j = 0; j <= cx1 - cx0; ++j) row[j] = std::min(row[j], column[j] + ey2);
        }
      }
  }
  for (size_t b : dirty_blocks_) {
    block_dirty_[b] = 0;
    int x0, x1, y0, y1;
    cells_of(b, &x0, &x1, &y0, &y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t k = size_t(y) * w + size_t(x);
        clearance_[k] = std::min(static_clearance_[k], float(std::sqrt(mark_d2_[k])));
      }
  }
  dirty_blocks_.clear();
}

}  // namespace assignment1::nav
