#include "assignment1/mission/cluster_plot.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace assignment1::mission {

namespace {

// Strong colours told apart from each other and from the other marks (BGR).
const cv::Scalar kTablePalette[] = {{30, 30, 210}, {40, 150, 20}, {20, 90, 160},  {140, 130, 0},
                                    {0, 130, 130}, {120, 40, 0},  {110, 70, 230}, {60, 60, 60}};
constexpr size_t kTableColours = sizeof kTablePalette / sizeof kTablePalette[0];
const cv::Scalar kPathColour(200, 110, 0);     // blue
const cv::Scalar kPoseBColour(200, 0, 220);    // magenta
const cv::Scalar kReturnsColour(0, 150, 255);  // orange
const cv::Scalar kRobotFill(200, 235, 200);    // pale green
const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255);
const cv::Scalar kOccupied(70, 70, 70), kUnknown(205, 205, 205), kGridLine(232, 222, 212);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point round(cv::Point2d p) { return {int(std::lround(p.x)), int(std::lround(p.y))}; }

std::string format(const char* fmt, double a) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, a);
  return b;
}

cv::Size textSize(const std::string& text, double scale, int* baseline = nullptr) {
  int base = 0;
  const cv::Size s = cv::getTextSize(text, kFont, scale, 1, &base);
  if (baseline) *baseline = base;
  return s;
}

/// The occupancy of a cell as a grey: free white, occupied dark, unknown light grey.
cv::Scalar cellColour(int8_t v) {
  if (v < 0 || v > 100) return kUnknown;
  const double g = 255.0 - (255.0 - kOccupied[0]) * v / 100.0;
  return {g, g, g};
}

int area(const cv::Rect& a, const cv::Rect& b) { return (a & b).area(); }

}  // namespace

// ---- the robot view ----

cv::Mat plotClusters(const Detection& d, const PlotConfig& cfg) {
  cv::Mat img(cfg.size, cfg.size, CV_8UC3, kWhite);
  // The laser low in the frame: ahead, where it sees, gets `range` metres; the back, where it
  // sees nothing, the rest.
  const double px_per_m = kRobotViewLaserRow * cfg.size / cfg.range;
  const cv::Point2d laser_px(0.5 * cfg.size, kRobotViewLaserRow * cfg.size);
  auto pixel = [&](Vec2 p) {  // x forward = up, y left = left
    return round({laser_px.x - p.y * px_per_m, laser_px.y - p.x * px_per_m});
  };
  static const cv::Scalar kPalette[] = {{0, 200, 255}, {255, 0, 255}, {0, 0, 139},   {0, 160, 0},   {255, 128, 0},
                                        {128, 0, 128}, {0, 128, 255}, {128, 128, 0}, {60, 20, 220}, {200, 160, 0}};
  const size_t colours = sizeof kPalette / sizeof kPalette[0];
  int table_index = 0;
  for (size_t i = 0; i < d.clusters.size(); ++i) {
    const Cluster& c = d.clusters[i];
    // Tables in full colour, every other cluster in a pale tint of its own.
    const cv::Scalar colour =
        c.is_table ? kPalette[size_t(table_index) % colours] : kPalette[i % colours] * 0.4 + cv::Scalar(140, 140, 140);
    for (const Vec2& p : c.points) cv::circle(img, pixel(p), 1, colour, cv::FILLED);
    if (!c.is_table) continue;
    const double r = c.radius > 0 ? c.radius : cfg.table_radius;
    cv::circle(img, pixel(c.center), std::max(2, int(std::lround(r * px_per_m))), colour, 2, cv::LINE_AA);
    cv::drawMarker(img, pixel(c.center), colour, cv::MARKER_CROSS, 8, 1);
    // Its index, its centre in the base's frame (the result's, with result_frame base_link) and
    // its fitted radius where the detector fits one.
    char label[80];
    ++table_index;
    const Vec2 in_base = cfg.laser_in_base.transform(c.center);
    std::snprintf(label, sizeof label, "%d (%.2f, %.2f)", table_index, in_base.x, in_base.y);
    if (c.radius > 0) std::snprintf(label + std::strlen(label), sizeof label - std::strlen(label), " r=%.2f", c.radius);
    // Above right of the table, or below it, moved in, where the right edge would cut it off.
    const int label_w = textSize(label, 0.4).width;
    cv::Point at = pixel(c.center) + cv::Point(8, -8);
    if (at.x + label_w > cfg.size - 2) {
      at.x = cfg.size - 2 - label_w;
      at.y = pixel(c.center).y + int(std::lround(r * px_per_m)) + 14;
    }
    at.y = std::max(at.y, 12);
    cv::putText(img, label, at, kFont, 0.4, colour, 1, cv::LINE_AA);
  }
  // The robot: its base's disc around base_link (behind the laser), an arrow along its heading,
  // the laser a small square.
  const Pose2D base = cfg.laser_in_base.inverse();  // base_link in the laser's frame
  const cv::Point base_px = pixel(base.position());
  cv::circle(img, base_px, int(std::lround(cfg.robot_radius * px_per_m)), kBlack, 1, cv::LINE_AA);
  cv::arrowedLine(img, base_px, pixel(base.transform({cfg.robot_radius + 0.2, 0.0})), kBlack, 2, cv::LINE_AA, 0, 0.3);
  cv::rectangle(img, pixel({0, 0}) - cv::Point(2, 2), pixel({0, 0}) + cv::Point(2, 2), kBlack, cv::FILLED);
  // 1 m scale bar, and the frame the picture is drawn in.
  const cv::Point bar(15, cfg.size - 20);
  cv::line(img, bar, bar + cv::Point(int(std::lround(px_per_m)), 0), kBlack, 2);
  cv::putText(img, "1 m", bar + cv::Point(0, -6), kFont, 0.45, kBlack, 1, cv::LINE_AA);
  cv::putText(img, cfg.frame + ": x up, y left; labels: index (x, y) in " + cfg.base_frame + ", radius [m]",
              cv::Point(8, 18), kFont, 0.4, kBlack, 1, cv::LINE_AA);
  return img;
}

// ---- the map view ----

void PathRecorder::add(const Pose2D& pose) {
  if (!isFinite(pose)) return;
  if (!poses_.empty() && norm(pose.position() - poses_.back().position()) < spacing_) return;
  poses_.push_back(pose);
  if (poses_.size() < max_points_) return;
  size_t kept = 0;
  for (size_t i = 0; i < poses_.size(); i += 2) poses_[kept++] = poses_[i];
  poses_.resize(kept);
  spacing_ *= 2.0;
}

MapPlotLayout layoutMapPlot(const MapPlotInput& in, const MapPlotConfig& cfg) {
  MapPlotLayout L;
  L.font_scale = std::max(0.35, 0.5 * cfg.width / 1000.0);
  const double f = L.font_scale;
  int base = 0;
  const int th = textSize("Ag", f, &base).height + base;  // a line of text

  // What matters: the path, Pose_B, the robot and the tables, with a margin.
  Extent b{in.pose_b.x, in.pose_b.x, in.pose_b.y, in.pose_b.y};
  auto add = [&b](Vec2 p, double r) {
    b.x_min = std::min(b.x_min, p.x - r);
    b.x_max = std::max(b.x_max, p.x + r);
    b.y_min = std::min(b.y_min, p.y - r);
    b.y_max = std::max(b.y_max, p.y + r);
  };
  add(in.pose_b.position(), 0.5);
  for (const Pose2D& p : in.path) add(p.position(), cfg.robot_radius);
  if (in.robot) add(in.robot->position(), cfg.robot_radius);
  for (const MapPlotTable& t : in.tables) add(t.center, t.radius > 0 ? t.radius : cfg.table_radius);
  Extent e{b.x_min - cfg.margin, b.x_max + cfg.margin, b.y_min - cfg.margin, b.y_max + cfg.margin};
  // And the map's known cells near them (the walls around the path), not the whole of a large map.
  L.with_map = in.map && in.map->width > 0 && in.map->height > 0 && in.map->resolution > 0 &&
               in.map->cells.size() == size_t(in.map->width) * size_t(in.map->height);
  if (L.with_map) {
    const Grid& g = *in.map;
    int c0 = g.width, c1 = -1, r0 = g.height, r1 = -1;
    for (int r = 0; r < g.height; ++r)
      for (int c = 0; c < g.width; ++c)
        if (g.at(c, r) >= 0) {
          c0 = std::min(c0, c), c1 = std::max(c1, c);
          r0 = std::min(r0, r), r1 = std::max(r1, r);
        }
    if (c1 >= 0) {
      const double kx0 = std::max(g.origin.x + c0 * g.resolution, b.x_min - cfg.map_context);
      const double kx1 = std::min(g.origin.x + (c1 + 1) * g.resolution, b.x_max + cfg.map_context);
      const double ky0 = std::max(g.origin.y + r0 * g.resolution, b.y_min - cfg.map_context);
      const double ky1 = std::min(g.origin.y + (r1 + 1) * g.resolution, b.y_max + cfg.map_context);
      if (kx0 < kx1 && ky0 < ky1) {
        e.x_min = std::min(e.x_min, kx0), e.x_max = std::max(e.x_max, kx1);
        e.y_min = std::min(e.y_min, ky0), e.y_max = std::max(e.y_max, ky1);
      }
    }
  }

  // Title.
  char line[256];
  std::snprintf(line, sizeof line, "Tables at Pose_B (x %.2f m, y %.2f m, yaw %.3f rad = %.1f deg)", in.pose_b.x,
                in.pose_b.y, in.pose_b.yaw, in.pose_b.yaw * 180.0 / kPi);
  L.title.push_back(line);
  std::snprintf(line, sizeof line, "detector %s, %zu table%s, sim time %.1f s; frame %s (x right, y up)%s",
                in.detector_mode.c_str(), in.tables.size(), in.tables.size() == 1 ? "" : "s", in.sim_time,
                in.frame.c_str(), L.with_map ? "" : "; drawn without a map");
  L.title.push_back(line);
  L.x_label = "x [m] (" + in.frame + ")";
  L.y_label = "y [m] (" + in.frame + ")";

  // Pixel margins: the title and the y axis's name above, tick labels left and below.
  const double title_scale = 1.3 * f;
  const int title_h = textSize("Ag", title_scale).height + base + 8;
  const int top = 8 + int(L.title.size()) * title_h + th + 10;
  const int left = textSize("-000.0", f).width + 14;
  const int right = 15;
  const int axis_below = 2 * th + 18;
  const int pw = std::max(50, cfg.width - left - right);

  // Metres-true: one scale both ways, the view widened (never cut) to the aspect limits.
  double s = pw / (e.x_max - e.x_min);
  double ph = (e.y_max - e.y_min) * s;
  if (ph > cfg.max_aspect * pw) {
    ph = cfg.max_aspect * pw;
    s = ph / (e.y_max - e.y_min);
    const double grow = 0.5 * (pw / s - (e.x_max - e.x_min));
    e.x_min -= grow, e.x_max += grow;
  } else if (ph < cfg.min_aspect * pw) {
    ph = cfg.min_aspect * pw;
    const double grow = 0.5 * (ph / s - (e.y_max - e.y_min));
    e.y_min -= grow, e.y_max += grow;
  }
  L.view = e;
  L.plot_area = cv::Rect(left, top, pw, int(std::lround(ph)));
  L.to_pixel.x_min = e.x_min;
  L.to_pixel.y_max = e.y_max;
  L.to_pixel.px_per_m = s;
  L.to_pixel.origin = cv::Point2d(left, top);

  // Ticks: the smallest round step whose labels do not crowd each other.
  const double min_gap_px = textSize("-00.0", f).width + 24;
  for (double step : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
    L.tick_step = step;
    if (step * s >= min_gap_px) break;
  }
  const char* tick_fmt = L.tick_step < 1.0 ? "%.1f" : "%.0f";
  auto ticks = [&](double lo, double hi, std::vector<double>* v, std::vector<std::string>* labels) {
    for (long k = long(std::ceil(lo / L.tick_step - 1e-9)); k * L.tick_step <= hi + 1e-9; ++k) {
      const double t = k * L.tick_step;
      v->push_back(t);
      labels->push_back(format(tick_fmt, std::abs(t) < 1e-9 ? 0.0 : t));
    }
  };
  ticks(e.x_min, e.x_max, &L.x_ticks, &L.x_tick_labels);
  ticks(e.y_min, e.y_max, &L.y_ticks, &L.y_tick_labels);

  // Legend, below the axes: entries left to right, wrapping.
  const double rr = cfg.robot_radius;
  std::vector<std::pair<LegendMark, std::string>> entries = {
      {LegendMark::kPath, "path of " + in.base_frame},
      {LegendMark::kRobot, "robot at Pose_B (" + in.base_frame + ", disc r=" + format("%.2f", rr) + " m, heading)"},
      {LegendMark::kLaser, "laser"},
      {LegendMark::kPoseB, "Pose_B (goal)"},
      {LegendMark::kReturns, "laser returns (clusters)"},
      {LegendMark::kTable, "table: index (x, y) r=radius [m]"},
  };
  if (L.with_map) {
    entries.push_back({LegendMark::kOccupied, "occupied"});
    entries.push_back({LegendMark::kFree, "free"});
    entries.push_back({LegendMark::kUnknown, "unknown"});
  } else {
    entries.push_back({LegendMark::kNoMap, "no map (none received, or not in " + in.frame + ")"});
  }
  const int mark_w = 26, gap = 18, row_h = th + 10;
  int x = left, y = L.plot_area.br().y + axis_below;
  for (const auto& [mark, text] : entries) {
    const int w = mark_w + 6 + textSize(text, f).width;
    if (x + w > cfg.width - right && x > left) x = left, y += row_h;
    L.legend.push_back({mark, text, cv::Rect(x, y, w, row_h - 4)});
    x += w + gap;
  }
  L.size = cv::Size(cfg.width, y + row_h + 6);

  // Table labels, each where it covers the least: nothing of the other labels, the tables, the
  // robot or Pose_B if it can, then as little of the path, the returns and the walls as it can,
  // inside the plot; next to its table if it can, one step farther out (with a leader) else.
  std::vector<cv::Rect> taken;
  auto disc = [&](Vec2 c, double r) {
    const cv::Point2d p = L.to_pixel(c);
    const int rp = int(std::ceil(r * s)) + 2;
    return cv::Rect(int(p.x) - rp, int(p.y) - rp, 2 * rp, 2 * rp);
  };
  if (in.robot) taken.push_back(disc(in.robot->position(), rr));
  taken.push_back(disc(in.pose_b.position(), 0.15));
  for (const MapPlotTable& t : in.tables) taken.push_back(disc(t.center, t.radius > 0 ? t.radius : cfg.table_radius));
  std::vector<cv::Point> dots;  // the path's and the returns' pixels
  for (const Pose2D& p : in.path) dots.push_back(round(L.to_pixel(p.position())));
  for (const Cluster& c : in.detection.clusters)
    for (const Vec2& p : c.points) dots.push_back(round(L.to_pixel(in.laser.transform(p))));
  dots.push_back(round(L.to_pixel(in.laser.position())));
  auto cost = [&](const cv::Rect& r) {
    if ((r & L.plot_area) != r) return 1e12;
    double c = 0.0;
    for (const cv::Rect& o : taken) c += 20.0 * area(r, o);
    for (const cv::Point& d : dots) c += r.contains(d) ? 4.0 : 0.0;
    if (L.with_map)
      for (int y = r.y; y < r.br().y; y += 4)
        for (int x = r.x; x < r.br().x; x += 4)
          if (in.map->atPoint(L.to_pixel.world({x + 0.5, y + 0.5})) > 50) c += 1.0;
    return c;
  };
  for (size_t i = 0; i < in.tables.size(); ++i) {
    const MapPlotTable& t = in.tables[i];
    TableLabel l;
    l.index = int(i) + 1;
    l.center = t.center;
    l.fitted = t.radius > 0;
    l.radius = l.fitted ? t.radius : cfg.table_radius;
    std::snprintf(line, sizeof line, "%d (%.2f, %.2f) r=%.2f%s", l.index, t.center.x, t.center.y, l.radius,
                  l.fitted ? "" : " (not fitted)");
    l.text = line;
    l.colour = kTablePalette[i % kTableColours];
    const cv::Size ts = textSize(l.text, f);
    const int w = ts.width + 6, h = ts.height + base + 6;
    const cv::Point2d c = L.to_pixel(t.center);
    cv::Rect best;
    double best_cost = -1.0;
    for (int ring = 0; ring < 2 && best_cost != 0.0; ++ring) {
      const double off = l.radius * s + 6 + ring * 3 * h;
      const double cx[] = {off, -off - w, off, off, -0.5 * w, -0.5 * w, -off - w, -off - w};
      const double cy[] = {-0.5 * h, -0.5 * h, -off - h, off, -off - h, off, -off - h, off};
      for (int k = 0; k < 8; ++k) {
        const cv::Rect r(int(std::lround(c.x + cx[k])), int(std::lround(c.y + cy[k])), w, h);
        const double cr = cost(r) + ring * 600.0;  // a leader costs as much as 150 dots covered
        if (best_cost < 0 || cr < best_cost) best = r, best_cost = cr;
        if (cr == 0.0) break;
      }
    }
    l.box = best;
    taken.push_back(best);
    L.tables.push_back(l);
  }
  return L;
}

namespace {

void drawLegendMark(cv::Mat& img, LegendMark mark, cv::Rect r) {
  const cv::Point mid(r.x + 13, r.y + r.height / 2);
  switch (mark) {
    case LegendMark::kPath:
      cv::line(img, mid - cv::Point(12, 0), mid + cv::Point(12, 0), kPathColour, 2, cv::LINE_AA);
      break;
    case LegendMark::kRobot:
      cv::circle(img, mid, 8, kRobotFill, cv::FILLED, cv::LINE_AA);
      cv::circle(img, mid, 8, kBlack, 1, cv::LINE_AA);
      cv::line(img, mid, mid + cv::Point(12, 0), kBlack, 2, cv::LINE_AA);
      break;
    case LegendMark::kLaser:
      cv::rectangle(img, mid - cv::Point(3, 3), mid + cv::Point(3, 3), kBlack, cv::FILLED);
      break;
    case LegendMark::kPoseB:
      cv::circle(img, mid - cv::Point(6, 0), 5, kPoseBColour, 2, cv::LINE_AA);
      cv::arrowedLine(img, mid - cv::Point(6, 0), mid + cv::Point(12, 0), kPoseBColour, 2, cv::LINE_AA, 0, 0.35);
      break;
    case LegendMark::kReturns:
      for (int k = -2; k <= 2; ++k)
        cv::circle(img, mid + cv::Point(5 * k, k % 2 ? 2 : -2), 2, kReturnsColour, cv::FILLED);
      break;
    case LegendMark::kTable:
      cv::circle(img, mid, 8, kTablePalette[0], 2, cv::LINE_AA);
      cv::drawMarker(img, mid, kTablePalette[0], cv::MARKER_CROSS, 7, 1);
      break;
    case LegendMark::kOccupied:
      cv::rectangle(img, cv::Rect(mid.x - 10, mid.y - 6, 20, 12), kOccupied, cv::FILLED);
      break;
    case LegendMark::kFree:
    case LegendMark::kUnknown:
    case LegendMark::kNoMap:
      cv::rectangle(img, cv::Rect(mid.x - 10, mid.y - 6, 20, 12), mark == LegendMark::kUnknown ? kUnknown : kWhite,
                    cv::FILLED);
      cv::rectangle(img, cv::Rect(mid.x - 10, mid.y - 6, 20, 12), kBlack, 1);
      if (mark == LegendMark::kNoMap) cv::line(img, {mid.x - 10, mid.y + 6}, {mid.x + 10, mid.y - 6}, kBlack, 1);
      break;
  }
}

}  // namespace

cv::Mat drawMapPlot(const MapPlotInput& in, const MapPlotLayout& L, const MapPlotConfig& cfg) {
  cv::Mat img(L.size, CV_8UC3, kWhite);
  const double f = L.font_scale;
  const cv::Rect& area = L.plot_area;
  const double s = L.to_pixel.px_per_m;
  cv::Mat plot = img(area);
  // A light grid at the ticks, to read coordinates off anywhere; then the map, pixel by pixel,
  // over it, free cells left as they are (outside the grid: unknown); without a map, white.
  for (double t : L.x_ticks) {
    const int px = int(std::lround(L.to_pixel({t, 0}).x));
    cv::line(img, {px, area.y}, {px, area.br().y - 1}, kGridLine, 1);
  }
  for (double t : L.y_ticks) {
    const int py = int(std::lround(L.to_pixel({0, t}).y));
    cv::line(img, {area.x, py}, {area.br().x - 1, py}, kGridLine, 1);
  }
  if (L.with_map) {
    for (int r = 0; r < plot.rows; ++r)
      for (int c = 0; c < plot.cols; ++c) {
        const Vec2 w = L.to_pixel.world({area.x + c + 0.5, area.y + r + 0.5});
        const int8_t v = in.map->atPoint(w);
        if (v == 0) continue;
        const cv::Scalar col = cellColour(v);
        plot.at<cv::Vec3b>(r, c) = cv::Vec3b(uchar(col[0]), uchar(col[1]), uchar(col[2]));
      }
  }
  cv::Mat clip = img(area);  // drawing on `clip` keeps every mark inside the axes
  const cv::Point2d shift(-area.x, -area.y);
  auto px = [&](Vec2 p) { return round(L.to_pixel(p) + shift); };
  // The laser's returns; a table's own in its colour.
  int table = 0;
  for (const Cluster& c : in.detection.clusters) {
    const cv::Scalar colour = c.is_table ? kTablePalette[size_t(table++) % kTableColours] : kReturnsColour;
    for (const Vec2& p : c.points) cv::circle(clip, px(in.laser.transform(p)), 2, colour, cv::FILLED, cv::LINE_AA);
  }
  // The path.
  if (in.path.size() >= 2) {
    std::vector<cv::Point> pts;
    for (const Pose2D& p : in.path) pts.push_back(px(p.position()));
    cv::polylines(clip, pts, false, kPathColour, 2, cv::LINE_AA);
  }
  if (!in.path.empty()) cv::circle(clip, px(in.path.front().position()), 4, kPathColour, cv::FILLED, cv::LINE_AA);
  // The robot: its base's disc around base_link, its heading, and the laser.
  if (in.robot) {
    const int r = std::max(3, int(std::lround(cfg.robot_radius * s)));
    cv::circle(clip, px(in.robot->position()), r, kRobotFill, cv::FILLED, cv::LINE_AA);
    cv::circle(clip, px(in.robot->position()), r, kBlack, 2, cv::LINE_AA);
    cv::line(clip, px(in.robot->position()), px(in.robot->transform({cfg.robot_radius + 0.1, 0.0})), kBlack, 2,
             cv::LINE_AA);
  }
  // Pose_B: a ring and an arrow along its yaw, over the robot
  // that stands on it.
  const Vec2 pb = in.pose_b.position();
  cv::circle(clip, px(pb), std::max(4, int(std::lround(0.12 * s))), kPoseBColour, 2, cv::LINE_AA);
  cv::arrowedLine(clip, px(pb), px(in.pose_b.transform({0.5, 0.0})), kPoseBColour, 2, cv::LINE_AA, 0, 0.25);
  cv::rectangle(clip, px(in.laser.position()) - cv::Point(3, 3), px(in.laser.position()) + cv::Point(3, 3), kBlack,
                cv::FILLED);
  // The tables and their labels, on a white ground to read over the map.
  int base = 0;
  textSize("Ag", f, &base);
  for (const TableLabel& l : L.tables) {
    const int r = std::max(3, int(std::lround(l.radius * s)));
    cv::circle(clip, px(l.center), r, l.colour, 2, cv::LINE_AA);
    cv::drawMarker(clip, px(l.center), l.colour, cv::MARKER_CROSS, std::clamp(r, 3, 9), 1);  // inside the ring
  }
  for (const TableLabel& l : L.tables) {
    const cv::Rect box = l.box - cv::Point(area.x, area.y);
    // A label set apart from its table gets a leader from the circle to the box's nearest point.
    const cv::Point2d c = L.to_pixel(l.center) + shift;
    const cv::Point2d near(std::clamp(c.x, double(box.x), double(box.br().x)),
                           std::clamp(c.y, double(box.y), double(box.br().y)));
    const double gap = std::hypot(near.x - c.x, near.y - c.y), r = l.radius * s;
    if (gap > r + 12) cv::line(clip, round(c + (near - c) * (r / gap)), round(near), l.colour, 1, cv::LINE_AA);
    cv::rectangle(clip, box, kWhite, cv::FILLED);
    cv::rectangle(clip, box, l.colour, 1);
    cv::putText(clip, l.text, cv::Point(box.x + 3, box.y + box.height - base - 3), kFont, f, l.colour, 1, cv::LINE_AA);
  }
  // Axes: the frame, ticks and their labels, the axes' names.
  cv::rectangle(img, area, kBlack, 1);
  for (size_t i = 0; i < L.x_ticks.size(); ++i) {
    const int x = int(std::lround(L.to_pixel({L.x_ticks[i], 0}).x));
    cv::line(img, {x, area.br().y}, {x, area.br().y + 5}, kBlack, 1);
    const cv::Size ts = textSize(L.x_tick_labels[i], f);
    cv::putText(img, L.x_tick_labels[i], {x - ts.width / 2, area.br().y + 8 + ts.height}, kFont, f, kBlack, 1,
                cv::LINE_AA);
  }
  for (size_t i = 0; i < L.y_ticks.size(); ++i) {
    const int y = int(std::lround(L.to_pixel({0, L.y_ticks[i]}).y));
    cv::line(img, {area.x - 5, y}, {area.x, y}, kBlack, 1);
    const cv::Size ts = textSize(L.y_tick_labels[i], f);
    cv::putText(img, L.y_tick_labels[i], {area.x - 8 - ts.width, y + ts.height / 2}, kFont, f, kBlack, 1, cv::LINE_AA);
  }
  const cv::Size xs = textSize(L.x_label, f);
  cv::putText(img, L.x_label, {area.x + (area.width - xs.width) / 2, area.br().y + 2 * xs.height + 20}, kFont, f,
              kBlack, 1, cv::LINE_AA);
  cv::putText(img, L.y_label, {4, area.y - 8}, kFont, f, kBlack, 1, cv::LINE_AA);
  // Title.
  const double title_scale = 1.3 * f;
  int y = 8;
  for (size_t i = 0; i < L.title.size(); ++i) {
    const double scale = i == 0 ? title_scale : f * 1.1;
    int b = 0;
    const cv::Size ts = textSize(L.title[i], scale, &b);
    y += ts.height + 6;
    cv::putText(img, L.title[i], {area.x, y}, kFont, scale, kBlack, i == 0 ? 2 : 1, cv::LINE_AA);
    y += b;
  }
  // Legend.
  for (const LegendEntry& e : L.legend) {
    drawLegendMark(img, e.mark, e.box);
    const cv::Size ts = textSize(e.text, f);
    cv::putText(img, e.text, {e.box.x + 32, e.box.y + (e.box.height + ts.height) / 2}, kFont, f, kBlack, 1,
                cv::LINE_AA);
  }
  return img;
}

}  // namespace assignment1::mission
