#include "assignment1/sim/world.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>

namespace assignment1::sim {

Footprint Footprint::rectangle(Vec2 c, double hx, double hy, double yaw) {
  Footprint f;
  f.kind = Kind::kRectangle;
  f.center = c;
  f.half_x = hx;
  f.half_y = hy;
  f.yaw = yaw;
  return f;
}

Footprint Footprint::circle(Vec2 c, double r) {
  Footprint f;
  f.kind = Kind::kCircle;
  f.center = c;
  f.radius = r;
  return f;
}

double Footprint::signedDistance(Vec2 p) const {
  const Vec2 d = p - center;
  if (kind == Kind::kCircle) return norm(d) - radius;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double lx = std::abs(c * d.x + s * d.y) - half_x;
  const double ly = std::abs(-s * d.x + c * d.y) - half_y;
  const double outside = std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
  return outside + std::min(std::max(lx, ly), 0.0);
}

void Footprint::bounds(Vec2* min, Vec2* max) const {
  double ex = radius, ey = radius;
  if (kind == Kind::kRectangle) {
    const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
    ex = c * half_x + s * half_y;
    ey = s * half_x + c * half_y;
  }
  *min = {center.x - ex, center.y - ey};
  *max = {center.x + ex, center.y + ey};
}

namespace {

// A number for a message: short even when it is 1e308.
std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Text from the file, fit for a one-line message: control characters (a multi-line value,
// an escaped newline in a key) are escaped and a long text is cut.
std::string printable(const std::string& text, size_t max_size = 60) {
  std::string out;
  for (const char ch : text) {
    if (out.size() >= max_size) return out + "...";
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\n')
      out += "\\n";
    else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\x%02x", u);
      out += esc;
    } else
      out += ch;
  }
  return out;
}

// Reads one entry, with the context needed to say exactly where a problem is.
class EntryReader {
 public:
  EntryReader(const YAML::Node& node, std::string source, std::string label, std::initializer_list<const char*> allowed)
      : node_(node), source_(std::move(source)), label_(std::move(label)) {
    if (!node_.IsMap()) fail("expected a mapping of keys to values");
    for (const auto& kv : node_) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      if (!kv.first.IsScalar())
        fail("keys must be plain names, got '" + printable(YAML::Dump(kv.first)) + "' (allowed: " + list + ")");
      const std::string key = kv.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }))
        fail("unknown key '" + printable(key) + "' (allowed: " + list + ")");
    }
  }

  [[noreturn]] void fail(const std::string& what) const { throw WorldError(source_ + ": " + label_ + ": " + what); }

  double number(const char* key, const double* fallback = nullptr) const {
    const YAML::Node v = node_[key];
    if (!v) {
      if (fallback) return *fallback;
      fail(std::string("missing key '") + key + "'");
    }
    return toNumber(v, key);
  }

  // A size: > 0 and at most `max`.
  double positive(const char* key, double fallback, double max) const {
    const double v = number(key, &fallback);
    checkPositive(key, v, max);
    return v;
  }

  void checkPositive(const std::string& what, double v, double max) const {
    if (!(v > 0.0)) fail(what + " must be > 0 (got " + num(v) + ")");
    if (v > max) fail(what + " must be at most " + num(max) + " m (got " + num(v) + ")");
  }

  // A point: both coordinates within kMaxWorldCoordinate of the origin.
  Vec2 point(const char* key) const {
    const std::vector<double> v = numbers(key, 2);
    checkCoordinates(key, v[0], v[1]);
    return {v[0], v[1]};
  }

  void checkCoordinates(const std::string& what, double x, double y) const {
    if (std::abs(x) > kMaxWorldCoordinate || std::abs(y) > kMaxWorldCoordinate)
      fail(what + ": (" + num(x) + ", " + num(y) + ") is more than " + num(kMaxWorldCoordinate) +
           " m from the origin in x or y (the limit of a world's extent)");
  }

  // The whole obstacle within the world's extent, not only its centre.
  void checkExtent(const Footprint& f) const {
    Vec2 lo, hi;
    f.bounds(&lo, &hi);
    const double reach = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(hi.x), std::abs(hi.y)});
    if (!(reach <= kMaxWorldCoordinate))
      fail("reaches " + num(reach) + " m from the origin in x or y, beyond the limit of a world's extent (" +
           num(kMaxWorldCoordinate) + " m)");
  }

  std::vector<double> numbers(const char* key, size_t count, bool required = true) const {
    const YAML::Node v = node_[key];
    if (!v) {
      if (required) fail(std::string("missing key '") + key + "'");
      return {};
    }
    if (!v.IsSequence() || v.size() != count)
      fail(std::string(key) + ": expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (const auto& e : v) out.push_back(toNumber(e, key));
    return out;
  }

  bool flag(const char* key, bool fallback) const {
    const YAML::Node v = node_[key];
    if (!v) return fallback;
    bool b = false;
    if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b))
      fail(std::string(key) + ": expected true or false, got '" + printable(YAML::Dump(v)) + "'");
    return b;
  }

 private:
  double toNumber(const YAML::Node& v, const char* key) const {
    double d = 0.0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, d) || !std::isfinite(d))
      fail(std::string(key) + ": expected a finite number, got '" + printable(YAML::Dump(v)) + "'");
    return d;
  }

  const YAML::Node& node_;
  std::string source_;
  std::string label_;
};

void readSection(const YAML::Node& root, const char* section, const std::string& source,
                 const std::function<void(const YAML::Node&, const std::string&)>& read_entry) {
  const YAML::Node list = root[section];
  if (!list || list.IsNull()) return;
  if (!list.IsSequence()) throw WorldError(source + ": " + section + ": expected a list of entries");
  for (size_t i = 0; i < list.size(); ++i) read_entry(list[i], std::string(section) + "[" + std::to_string(i) + "]");
}

}  // namespace

World parseWorld(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw WorldError(source + ": not valid YAML: " + printable(e.what(), 300));
  }
  World world;
  world.source = source;
  const EntryReader top(root, source, "top level", {"name", "walls", "boxes", "cylinders", "robot", "mission"});
  if (root["name"]) {
    if (!root["name"].IsScalar()) top.fail("name: expected a string");
    world.name = root["name"].as<std::string>();
  }

  readSection(root, "walls", source, [&](const YAML::Node& n, const std::string& label) {
    const EntryReader e(n, source, label, {"from", "to", "thickness", "height", "in_map"});
    const Vec2 a = e.point("from"), b = e.point("to");
    const double length = norm(b - a);
    if (!(length > 0.0)) e.fail("from and to are the same point");
    const double thickness = e.positive("thickness", kDefaultWallThickness, kMaxObstacleSize);
    // The segment is the centre line of a box of that length: no end caps, as in Gazebo.
    const Footprint f =
        Footprint::rectangle(0.5 * (a + b), 0.5 * length, 0.5 * thickness, std::atan2(b.y - a.y, b.x - a.x));
    e.checkExtent(f);
    world.obstacles.push_back(
        {label, f, e.positive("height", kDefaultWallHeight, kMaxObstacleHeight), e.flag("in_map", true)});
  });
  readSection(root, "boxes", source, [&](const YAML::Node& n, const std::string& label) {
    const EntryReader e(n, source, label, {"center", "size", "yaw", "height", "in_map"});
    const Vec2 c = e.point("center");
    const std::vector<double> size = e.numbers("size", 2);
    if (!(size[0] > 0.0 && size[1] > 0.0)) e.fail("size must be > 0 in both directions");
    e.checkPositive("size[0]", size[0], kMaxObstacleSize);
    e.checkPositive("size[1]", size[1], kMaxObstacleSize);
    const double zero = 0.0;
    const Footprint f = Footprint::rectangle(c, 0.5 * size[0], 0.5 * size[1], e.number("yaw", &zero));
    e.checkExtent(f);
    world.obstacles.push_back(
        {label, f, e.positive("height", kDefaultBoxHeight, kMaxObstacleHeight), e.flag("in_map", true)});
  });
  readSection(root, "cylinders", source, [&](const YAML::Node& n, const std::string& label) {
    const EntryReader e(n, source, label, {"center", "radius", "height", "in_map"});
    const Vec2 c = e.point("center");
    const double r = e.number("radius");
    e.checkPositive("radius", r, kMaxObstacleSize);
    const Footprint f = Footprint::circle(c, r);
    e.checkExtent(f);
    world.obstacles.push_back(
        {label, f, e.positive("height", kDefaultCylinderHeight, kMaxObstacleHeight), e.flag("in_map", false)});
  });

  const YAML::Node robot = root["robot"];
  if (!robot) top.fail("missing key 'robot'");
  const EntryReader r(robot, source, "robot", {"start"});
  const std::vector<double> start = r.numbers("start", 3);
  r.checkCoordinates("start", start[0], start[1]);
  world.start = {start[0], start[1], normalizeAngle(start[2])};

  // Optional: the goal the world was made for. Within the extent limits, like the start.
  const YAML::Node mission = root["mission"];
  if (mission) {
    const EntryReader m(mission, source, "mission", {"pose_b"});
    const std::vector<double> pose_b = m.numbers("pose_b", 3);
    m.checkCoordinates("pose_b", pose_b[0], pose_b[1]);
    world.pose_b = Pose2D{pose_b[0], pose_b[1], normalizeAngle(pose_b[2])};
  }
  return world;
}

World loadWorldFile(const std::string& path) {
  // An ifstream opens a directory and then reads nothing: say what it is instead.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw WorldError(path + ": is a directory, not a world file");
  std::ifstream in(path);
  if (!in) throw WorldError(path + ": cannot open the world file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw WorldError(path + ": cannot read the world file");
  return parseWorld(text.str(), path);
}

}  // namespace assignment1::sim
