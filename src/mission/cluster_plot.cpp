#include "assignment1/mission/cluster_plot.h"

#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <string>

namespace assignment1::mission {

cv::Mat plotClusters(const Detection& d, const PlotConfig& cfg) {
  cv::Mat img(cfg.size, cfg.size, CV_8UC3, cv::Scalar(255, 255, 255));
  const double px_per_m = 0.5 * cfg.size / cfg.range;
  const cv::Point centre(cfg.size / 2, cfg.size / 2);
  auto pixel = [&](Vec2 p) {  // x forward = up, y left = left
    return cv::Point(centre.x - int(std::lround(p.y * px_per_m)), centre.y - int(std::lround(p.x * px_per_m)));
  };
  static const cv::Scalar kPalette[] = {{0, 200, 255}, {255, 0, 255}, {0, 0, 139}, {0, 160, 0},  {255, 128, 0},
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
    // Its index, and its fitted radius where the detector fits one.
    char label[48];
    ++table_index;
    if (c.radius > 0) std::snprintf(label, sizeof label, "%d r=%.2f", table_index, c.radius);
    else std::snprintf(label, sizeof label, "%d", table_index);
    cv::putText(img, label, pixel(c.center) + cv::Point(10, -10), cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1, cv::LINE_AA);
  }
  // The robot: the laser at the centre, an arrow along its x axis.
  cv::circle(img, centre, int(std::lround(cfg.robot_radius * px_per_m)), cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::arrowedLine(img, centre, pixel({0.4, 0.0}), cv::Scalar(0, 0, 0), 2, cv::LINE_AA, 0, 0.3);
  // 1 m scale bar.
  const cv::Point bar(15, cfg.size - 20);
  cv::line(img, bar, bar + cv::Point(int(std::lround(px_per_m)), 0), cv::Scalar(0, 0, 0), 2);
  cv::putText(img, "1 m", bar + cv::Point(0, -6), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return img;
}

}  // namespace assignment1::mission
