// Pictures of a detection. Two views:
// - the map view (the default): the map frame over the occupancy map, with the robot's path,
//   its pose at Pose_B, Pose_B itself, the laser's returns and each table with its index,
//   coordinates and fitted radius; axes in metres, a legend and a title. Its layout is computed
//   first, as plain data (layoutMapPlot), which the drawing follows (drawMapPlot), so that what
//   the picture says can be checked without reading pixels;
// - the robot view: the report's picture (Figure 2), 500 x 500 in the laser's frame.
#pragma once

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "assignment1/common/geometry.h"
#include "assignment1/common/grid.h"
#include "assignment1/mission/table_detector.h"

namespace assignment1::mission {

// ---- the robot view (the report's) ----

struct PlotConfig {
  int size = 500;                         // pixels, square (report: 500 x 500)
  double range = 6.0;                     // metres from the laser to the image's top edge (ahead)
  double robot_radius = 0.27;             // m, the base's disc
  double table_radius = 0.1831;           // m, drawn for a table the detector gives no radius (report
                                          //   mode): the report's tables
  Pose2D laser_in_base{0.202, 0.0, 0.0};  // the laser in the base's frame: the disc is the base's
  std::string frame = "base_laser_link";  // the laser's frame, named in the picture
  std::string base_frame = "base_link";   // the frame of the labels' coordinates
};

/// Where the robot view puts the laser: horizontally centred, 70 % of the way down, so that the
/// range ahead (where the laser sees) gets most of the picture and the back (where it sees
/// nothing) little.
inline constexpr double kRobotViewLaserRow = 0.7;

/// BGR image; the laser's x axis pointing up, the base's disc around base_link; each table
/// labelled with its index, its centre in the base's frame and its radius.
cv::Mat plotClusters(const Detection& detection, const PlotConfig& config = {});

// ---- the map view ----

struct MapPlotTable {
  Vec2 center;          // in the map frame
  double radius = 0.0;  // fitted radius; 0: none fitted (report mode), drawn at table_radius
};

/// What the map view shows, every pose and point in the map frame but the clusters'.
struct MapPlotInput {
  std::optional<Grid> map;      // the occupancy map; none: drawn without, and the picture says so
  std::vector<Pose2D> path;     // the base's poses during the goal, oldest first
  std::optional<Pose2D> robot;  // the base at detection
  Pose2D laser;                 // the laser at detection: the clusters' frame
  Pose2D pose_b;
  Detection detection;  // clusters in the laser's frame
  std::vector<MapPlotTable> tables;
  std::string frame = "map";
  std::string base_frame = "base_link";
  std::string detector_mode = "circle_fit";
  double sim_time = 0.0;  // s, when the detection ended
};

struct MapPlotConfig {
  int width = 1000;              // px, the whole picture; the height follows from the view
  double margin = 1.0;           // m around the path, Pose_B, the robot and the tables
  double map_context = 3.0;      // m: the map's known area this far beyond them is shown too
  double max_aspect = 1.0;       // the plot area's height / width at most (a tall view gets narrower)
  double min_aspect = 0.35;      // and at least (a flat view gets taller: room for the labels)
  double robot_radius = 0.27;    // m, the base's disc
  double table_radius = 0.1831;  // m, for a table with no fitted radius
};

/// A marker in the legend, drawn as the picture draws that thing.
enum class LegendMark { kPath, kRobot, kPoseB, kReturns, kTable, kLaser, kOccupied, kFree, kUnknown, kNoMap };

struct LegendEntry {
  LegendMark mark;
  std::string text;
  cv::Rect box;  // px: marker and text
};

struct TableLabel {
  int index = 0;        // 1-based, as in the result
  Vec2 center;          // m, map frame
  double radius = 0.0;  // m, as drawn
  bool fitted = false;  // the detector fitted the radius
  std::string text;     // "1 (9.53, -1.20) r=0.18"
  cv::Scalar colour;
  cv::Rect box;  // px, where the text goes
};

/// The world -> pixel map of the plot area: x to the right, y up, metres-true.
struct WorldToPixel {
  double x_min = 0.0, y_max = 0.0;  // m, the view's top-left corner
  double px_per_m = 1.0;
  cv::Point2d origin;  // px, the plot area's top-left corner
  cv::Point2d operator()(Vec2 p) const {
    return {origin.x + (p.x - x_min) * px_per_m, origin.y + (y_max - p.y) * px_per_m};
  }
  Vec2 world(cv::Point2d px) const {
    return {x_min + (px.x - origin.x) / px_per_m, y_max - (px.y - origin.y) / px_per_m};
  }
};

struct Extent {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  bool contains(Vec2 p) const { return p.x >= x_min && p.x <= x_max && p.y >= y_min && p.y <= y_max; }
};

/// Everything the map view draws, decided: the drawing only follows it.
struct MapPlotLayout {
  cv::Size size;       // px, the image
  cv::Rect plot_area;  // px, inside the axes
  Extent view;         // m, what the plot area shows
  WorldToPixel to_pixel;
  std::vector<std::string> title;        // lines, top first
  double tick_step = 1.0;                // m
  std::vector<double> x_ticks, y_ticks;  // m, within the view
  std::vector<std::string> x_tick_labels, y_tick_labels;
  std::string x_label, y_label;  // "x [m] (map)"
  std::vector<LegendEntry> legend;
  std::vector<TableLabel> tables;
  double font_scale = 0.5;
  bool with_map = false;  // a map was given, and its cells fit its size
};

/// The robot's path for the picture, in bounded memory: a pose is kept when it lies `spacing`
/// or more from the last one kept; once `max_points` are kept, every other one goes and the
/// spacing doubles (a long goal's path keeps its shape, coarser).
class PathRecorder {
 public:
  explicit PathRecorder(double spacing = 0.05, size_t max_points = 5000)
      : spacing_(spacing), initial_spacing_(spacing), max_points_(std::max<size_t>(2, max_points)) {}
  void clear() {
    poses_.clear();
    spacing_ = initial_spacing_;
  }
  void add(const Pose2D& pose);
  const std::vector<Pose2D>& poses() const { return poses_; }
  double spacing() const { return spacing_; }

 private:
  double spacing_, initial_spacing_;
  size_t max_points_;
  std::vector<Pose2D> poses_;
};

MapPlotLayout layoutMapPlot(const MapPlotInput& input, const MapPlotConfig& config = {});
/// BGR image of layout.size.
cv::Mat drawMapPlot(const MapPlotInput& input, const MapPlotLayout& layout, const MapPlotConfig& config = {});
inline cv::Mat plotClustersInMap(const MapPlotInput& input, const MapPlotConfig& config = {}) {
  return drawMapPlot(input, layoutMapPlot(input, config), config);
}

}  // namespace assignment1::mission
