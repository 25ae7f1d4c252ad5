// Reads private parameters with a default and a range check, collecting every problem so a
// node can refuse to start with one line per bad parameter instead of misbehaving later.
// A parameter that is not set gets its default written back, so `rosparam get /node` shows
// every value the node runs with.
#pragma once

#include <ros/ros.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace assignment1 {

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& nh) : nh_(nh) {}

  /// A number in [lo, hi]. A NaN default means "optional": unset stays NaN and unpublished.
  double number(const std::string& name, double fallback, double lo = -INFINITY, double hi = INFINITY) {
    double v = fallback;
    if (!nh_.hasParam(name)) {
      if (!std::isnan(fallback)) nh_.setParam(name, fallback);
      return fallback;
    }
    if (!nh_.getParam(name, v)) {
      int i = 0;  // an integer literal in YAML is not a double to roscpp
      if (!nh_.getParam(name, i)) return problem(name, "expected a number"), fallback;
      v = i;
    }
    if (!(v >= lo && v <= hi)) {
      std::ostringstream s;
      s << "must be in [" << lo << ", " << hi << "], got " << v;
      problem(name, s.str());
    }
    return v;
  }

  int integer(const std::string& name, int fallback, int lo, int hi) {
    int v = fallback;
    if (!read(name, fallback, &v)) return problem(name, "expected an integer"), fallback;
    if (v < lo || v > hi) problem(name, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    return v;
  }

  bool flag(const std::string& name, bool fallback) {
    bool v = fallback;
    if (!read(name, fallback, &v)) problem(name, "expected true or false");
    return v;
  }

  std::string text(const std::string& name, const std::string& fallback) {
    std::string v = fallback;
    if (!read(name, fallback, &v)) problem(name, "expected a string");
    return v;
  }

  void problem(const std::string& name, const std::string& what) {
    problems_.push_back(nh_.resolveName(name) + ": " + what);
  }
  const std::vector<std::string>& problems() const { return problems_; }

  /// Logs every problem as a fatal line; true when there were any (the node should exit 1).
  bool failed() const {
    for (const std::string& p : problems_) ROS_FATAL("bad parameter %s", p.c_str());
    return !problems_.empty();
  }

 private:
  // The value if set (false when it has the wrong type); else the default, written back.
  template <typename T>
  bool read(const std::string& name, const T& fallback, T* v) {
    if (nh_.hasParam(name)) return nh_.getParam(name, *v);
    nh_.setParam(name, fallback);
    return true;
  }

  ros::NodeHandle nh_;
  std::vector<std::string> problems_;
};

}  // namespace assignment1
