// The report's picture of a detection (Figure 2): every cluster in its own colour, the tables
// with their circle and index, the robot, and a 1 m scale bar.
#pragma once

#include <opencv2/core.hpp>

#include "assignment1/mission/table_detector.h"

namespace assignment1::mission {

struct PlotConfig {
  int size = 500;         // pixels, square (report: 500 x 500)
  double range = 6.0;     // metres from the robot to the image's edge
  double robot_radius = 0.27;  // m, the base's disc
  double table_radius = 0.1831;  // m, drawn for a table the detector gives no radius (report
                                 //   mode): the report's tables
};

/// BGR image; the laser at the centre, its x axis pointing up.
cv::Mat plotClusters(const Detection& detection, const PlotConfig& config = {});

}  // namespace assignment1::mission
