// Reads private parameters with a default and a range check, collecting every problem so a
// node can refuse to start with one line per bad parameter instead of misbehaving later.
// A parameter that is not set gets its default written back, so `rosparam get /node` shows
// every value the node runs with. It remembers every name it was asked for, so failed() can
// also warn about private parameters that are set but that the node never reads: a misspelt
// `kpp: 2` in config/server.yaml would otherwise be silently ignored.
#pragma once

#include <ros/package.h>
#include <ros/ros.h>

#include <cerrno>  // program_invocation_short_name (glibc)
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace assignment1 {

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& nh) : nh_(nh) {}

  /// The namespace it reads, for parameters read by other means (see known()).
  const ros::NodeHandle& node() const { return nh_; }

  /// A number in [lo, hi]. A NaN default means "optional": unset stays NaN and unpublished.
  double number(const std::string& name, double fallback, double lo = -INFINITY, double hi = INFINITY) {
    remember(name);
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
    if (v < lo || v > hi)
      problem(name, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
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

  /// A name the node reads by other means than this class, e.g. a whole sub-namespace through
  /// NodeHandle::getParam: it and everything below it are not unknown.
  void known(const std::string& name) { remember(name); }

  /// `name`'s value came from another parameter (`from`): its problems say so.
  void setFrom(const std::string& name, const std::string& from) { from_[nh_.resolveName(name)] = from; }

  void problem(const std::string& name, const std::string& what) {
    const std::string resolved = nh_.resolveName(name);
    const auto from = from_.find(resolved);
    problems_.push_back(resolved + (from == from_.end() ? "" : " (set from " + from->second + ")") + ": " + what);
  }
  const std::vector<std::string>& problems() const { return problems_; }

  /// Every parameter set under the node's private namespace that is neither a name this reader
  /// was asked for nor below one (a sub-namespace read as a whole), fully qualified, sorted.
  std::vector<std::string> unknown() const {
    std::vector<std::string> all, out;
    if (!nh_.getParamNames(all)) return out;  // no master: nothing to say
    const std::string ns = nh_.getNamespace();
    const std::string prefix = ns == "/" ? ns : ns + "/";
    for (const std::string& key : std::set<std::string>(all.begin(), all.end()))
      if (key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 && !isKnown(key)) out.push_back(key);
    return out;
  }

  /// Call once every parameter has been read. Warns once about each unknown private parameter,
  /// logs every problem as a fatal line; true when there were problems (the node should exit 1).
  bool failed() const {
    const std::vector<std::string> names = unknown();
    std::string hint;
    if (!names.empty()) hint = configHint();
    for (const std::string& name : names)
      if (warned_.insert(name).second)
        ROS_WARN("unknown parameter %s (misspelt? it is not one of this node's parameters%s)", name.c_str(),
                 hint.c_str());
    for (const std::string& p : problems_) ROS_FATAL("bad parameter %s", p.c_str());
    return !problems_.empty();
  }

 private:
  // The value if set (false when it has the wrong type); else the default, written back.
  template <typename T>
  bool read(const std::string& name, const T& fallback, T* v) {
    remember(name);
    if (nh_.hasParam(name)) return nh_.getParam(name, *v);
    nh_.setParam(name, fallback);
    return true;
  }

  void remember(const std::string& name) { read_.insert(nh_.resolveName(name)); }

  // Read, or inside a namespace that was read as a whole.
  bool isKnown(const std::string& key) const {
    for (const std::string& r : read_)
      if (key == r || (key.size() > r.size() && key.compare(0, r.size(), r) == 0 && key[r.size()] == '/')) return true;
    return false;
  }

  // "; see config/server.yaml" when the package has a config file named after this executable.
  static std::string configHint() {
    const std::string exe = program_invocation_short_name;
    const std::string dir = ros::package::getPath("assignment1");
    if (exe.empty() || dir.empty() || !std::ifstream(dir + "/config/" + exe + ".yaml")) return "";
    return "; see config/" + exe + ".yaml";
  }

  ros::NodeHandle nh_;
  std::vector<std::string> problems_;
  std::map<std::string, std::string> from_;  // resolved name -> the parameter its value came from
  std::set<std::string> read_;               // resolved names asked for
  mutable std::set<std::string> warned_;     // unknown names already warned about
};

}  // namespace assignment1
