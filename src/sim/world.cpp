#include "assignment1/sim/world.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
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

// Reads one entry, with the context needed to say exactly where a problem is.
class EntryReader {
 public:
  EntryReader(const YAML::Node& node, std::string source, std::string label,
              std::initializer_list<const char*> allowed)
      : node_(node), source_(std::move(source)), label_(std::move(label)) {
    if (!node_.IsMap()) fail("expected a mapping of keys to values");
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail("unknown key '" + key + "' (allowed: " + list + ")");
      }
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw WorldError(source_ + ": " + label_ + ": " + what);
  }

  double number(const char* key, const double* fallback = nullptr) const {
    const YAML::Node v = node_[key];
    if (!v) {
      if (fallback) return *fallback;
      fail(std::string("missing key '") + key + "'");
    }
    return toNumber(v, key);
  }

  double positive(const char* key, double fallback) const {
    const double v = number(key, &fallback);
    if (!(v > 0.0)) fail(std::string(key) + " must be > 0 (got " + std::to_string(v) + ")");
    return v;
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
      fail(std::string(key) + ": expected true or false, got '" + YAML::Dump(v) + "'");
    return b;
  }

 private:
  double toNumber(const YAML::Node& v, const char* key) const {
    double d = 0.0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, d) || !std::isfinite(d))
      fail(std::string(key) + ": expected a finite number, got '" + YAML::Dump(v) + "'");
    return d;
  }

  const YAML::Node& node_;
  std::string source_;
  std::string label_;
};

Vec2 toVec(const std::vector<double>& v) { return {v[0], v[1]}; }

void readSection(const YAML::Node& root, const char* section, const std::string& source,
                 const std::function<void(const YAML::Node&, const std::string&)>& read_entry) {
  const YAML::Node list = root[section];
  if (!list || list.IsNull()) return;
  if (!list.IsSequence()) throw WorldError(source + ": " + section + ": expected a list of entries");
  for (size_t i = 0; i < list.size(); ++i)
    read_entry(list[i], std::string(section) + "[" + std::to_string(i) + "]");
}

}  // namespace

World parseWorld(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw WorldError(source + ": not valid YAML: " + e.what());
  }
  World world;
  world.source = source;
  const EntryReader top(root, source, "top level", {"name", "walls", "boxes", "cylinders", "robot"});
  if (root["name"]) {
    if (!root["name"].IsScalar()) top.fail("name: expected a string");
    world.name = root["name"].as<std::string>();
  }

  readSection(root, "walls", source, [&](const YAML::Node& n, const std::string& label) {
    const EntryReader e(n, source, label, {"from", "to", "thickness", "height", "in_map"});
    const Vec2 a = toVec(e.numbers("from", 2)), b = toVec(e.numbers("to", 2));
    const double length = norm(b - a);
    if (!(length > 0.0)) e.fail("from and to are the same point");
    const double thickness = e.positive("thickness", kDefaultWallThickness);
    // The segment is the centre line of a box of that length: no end caps, as in Gazebo.
    world.obstacles.push_back({label,
                               Footprint::rectangle(0.5 * (a + b), 0.5 * length, 0.5 * thickness,
                                                    std::atan2(b.y - a.y, b.x - a.x)),
                               e.positive("height", kDefaultWallHeight), e.flag("in_map", true)});
  });
  readSection(root, "boxes", source, [&](const YAML::Node& n, const std::string& label) {
    const EntryReader e(n, source, label, {"center", "size", "yaw", "height", "in_map"});
    const Vec2 c = toVec(e.numbers("center", 2));
    const std::vector<double> size = e.numbers("size", 2);
    if (!(size[0] > 0.0 && size[1] > 0.0)) e.fail("size must be > 0 in both directions");
    const double zero = 0.0;
    world.obstacles.push_back({label,
                               Footprint::rectangle(c, 0.5 * size[0], 0.5 * size[1], e.number("yaw", &zero)),
                               e.positive("height", kDefaultBoxHeight), e.flag("in_map", true)});
  });
  readSection(root, "cylinders", source, [&](const YAML::Node& n, const std::string& label) {
    const EntryReader e(n, source, label, {"center", "radius", "height", "in_map"});
    const Vec2 c = toVec(e.numbers("center", 2));
    const double r = e.number("radius");
    if (!(r > 0.0)) e.fail("radius must be > 0 (got " + std::to_string(r) + ")");
    world.obstacles.push_back({label, Footprint::circle(c, r),
                               e.positive("height", kDefaultCylinderHeight), e.flag("in_map", false)});
  });

  const YAML::Node robot = root["robot"];
  if (!robot) top.fail("missing key 'robot'");
  const EntryReader r(robot, source, "robot", {"start"});
  const std::vector<double> start = r.numbers("start", 3);
  world.start = {start[0], start[1], normalizeAngle(start[2])};
  return world;
}

World loadWorldFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw WorldError(path + ": cannot open the world file");
  std::stringstream text;
  text << in.rdbuf();
  return parseWorld(text.str(), path);
}

}  // namespace assignment1::sim
