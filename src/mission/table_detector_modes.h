// The table detector's modes, each in a file of its own (src/mission only): table_detector.cpp
// picks one and holds what they share.
#pragma once

#include "assignment1/mission/table_detector.h"

namespace assignment1::mission::detail {

// A cluster's centroid and variance from its points.
void summarise(Cluster* c);

// The report's DBSCAN, variance and centroid (table_detector_report.cpp).
Detection reportMode(const Scan& scan, const DetectorConfig& cfg);
// The seed's detector as its code runs it (table_detector_seed_code.cpp).
Detection seedCodeMode(const Scan& scan, const DetectorConfig& cfg);
// The default: segmentation and circle fitting (table_detector_circle_fit.cpp).
Detection circleFitMode(const Scan& scan, const DetectorConfig& cfg);

}  // namespace assignment1::mission::detail
