// Finding the cylindrical tables in a laser scan (report, 1.3): the report's DBSCAN +
// variance + centroid method, the same method as the seed's code runs it (seed_code), and the
// default: segmentation + circle fitting.
#pragma once

#include <string>
#include <vector>

#include "assignment1/common/scan.h"

namespace assignment1::mission {

struct DetectorConfig {
  enum class Mode { kReport, kCircleFit, kSeedCode };
  Mode mode = Mode::kCircleFit;
  int ignored_beams = 20;  // at each end (the chassis); not used by seed_code mode
  // report mode (eps also in seed_code mode)
  double eps = 0.5;                   // m, DBSCAN neighbourhood (report: 0.5); seed_code mode links
                                      //   two points only when strictly closer than this
  int min_points = 1;                 // DBSCAN core size: 1 links any two points closer than eps
  double variance_threshold = 0.012;  // m^2, clusters with variance up to this are tables
  // seed_code mode: the seed's scanCallback as its code runs it, not as its report tells it.
  // The seed counts its beams as size = int((angle_max - angle_min) / angle_increment) in
  // float (one less than the ranges of a consistent scan) and keeps only the beams i with
  // size * seed_window_begin / seed_window_parts < i < size * seed_window_end / seed_window_parts
  // in integer arithmetic: the middle third, beams 222 to 442 (-36.6 to +36.2 degrees) of
  // Tiago's 666.
  int seed_window_parts = 3;  // the seed's window: beams strictly between the first
  int seed_window_begin = 1;  //   begin/parts and end/parts of size (seed: 1/3 and 2/3)
  int seed_window_end = 2;
  double seed_variance_margin = 0.012;  // m^2: tables are the clusters of variance > 0 and at
                                        //   most this above the smallest variance of any cluster
                                        //   in the scan (0 when it has a lone point: then the
                                        //   margin is an absolute bound)
  // circle-fit mode
  double jump_distance = 0.1;      // m: consecutive returns further apart than this, and
  double jump_ratio = 4.0;         //   than this many times the beam spacing at their range, split
                                   //   (at most 0.139 m up to 6 m: a table 0.15 m from a wall is cut off it)
  int min_segment_points = 6;      // fewer returns: too little to fit
  double min_table_radius = 0.10;  // m: the tables' radii lie in [min_table_radius,
  double max_table_radius = 0.40;  //   max_table_radius]
  double table_radius = 0.0;       // m, a known radius instead (0: none), then the centre is
                                   //   refitted at that radius
  double radius_tolerance = 0.02;  // m: a free fit this far outside the range (or off the known
                                   //   radius) still counts
  double max_residual = 0.003;     // m, RMS distance of the points from the fitted circle (about
                                   //   2.5 x the range noise / sqrt(scans averaged))
  double min_arc_angle = 0.3;      // rad: the arc from its first to its last point, seen from the
                                   //   centre (a table shows nearly half its circle unless hidden)
  double corner_ratio = 0.9;       // the circle's RMS must be below this times the RMS of the best
                                   //   one- or two-line fit (box and wall corners are two lines)
  double max_range = 6.0;          // m: farther segments are too sparse to fit well
};

/// The mode's name in parameters and pictures: "circle_fit", "report" or "seed_code".
const char* modeName(DetectorConfig::Mode mode);
/// The mode called `name`; false (and `mode` untouched) when no mode is called so.
bool parseMode(const std::string& name, DetectorConfig::Mode* mode);

struct Cluster {
  std::vector<Vec2> points;  // in the scan's frame
  Vec2 centroid;
  double variance = 0.0;  // mean squared distance to the centroid, m^2
  bool is_table = false;
  Vec2 center;                 // the table's centre (centroid in report and seed_code modes,
                               //   circle centre in circle-fit mode)
  double radius = 0.0;         // fitted radius (circle-fit mode)
  double residual = 0.0;       // RMS fit residual (circle-fit mode)
  double line_residual = 0.0;  // RMS of the best one- or two-line fit (circle-fit mode)
  double arc_angle = 0.0;      // rad, first to last point seen from the fitted centre (circle-fit mode)
};

struct Detection {
  std::vector<Cluster> clusters;  // every cluster or segment, tables flagged
  std::vector<Vec2> tables;       // the centres of the tables, in the scan's frame
};

/// DBSCAN of points into clusters (noise dropped); min_points = 1 is single linkage at eps.
std::vector<Cluster> dbscan(const std::vector<Vec2>& points, double eps, int min_points);

/// Detects tables in one scan (or in the per-beam mean of several, see averageScans).
/// seed_code mode: `clusters` are the single-linkage clusters (at eps, strictly) of the points
/// of the seed's beam window, numbered as the seed numbers them (by their first beam), every
/// one with its centroid as `center`; `tables` are the centroids of the tables among them, in
/// that order, in the scan's frame. Its points are the seed's: angles and coordinates in float
/// (a LaserScan's float32 fields, see the .cpp), a beam of +inf or -inf is left out as the
/// seed leaves it out, and so is NaN (the seed keeps it, and then reads past the end of its
/// cluster list); finite ranges outside [range_min, range_max] are kept, as the seed keeps them.
Detection detectTables(const Scan& scan, const DetectorConfig& config);

/// The per-beam mean of scans taken at standstill (a beam valid in every scan), to cut noise.
Scan averageScans(const std::vector<Scan>& scans);

/// RMS residual of the best fit of the points, in order, by one line or by two lines that
/// share a breakpoint (each through at least 3 points): a corner's model.
double fitPolyline(const std::vector<Vec2>& points);

/// Geometric least-squares circle through points: algebraic (Kasa) start, Gauss-Newton
/// refinement. With `fixed_radius` > 0 only the centre is fitted. With `laser` (where the
/// beams came from), points weigh by how squarely their beam met the circle (range noise moves a
/// grazing beam's point along the circle, not off it). Returns the (unweighted) RMS residual.
double fitCircle(const std::vector<Vec2>& points, double fixed_radius, Vec2* center, double* radius,
                 const Vec2* laser = nullptr);

}  // namespace assignment1::mission
