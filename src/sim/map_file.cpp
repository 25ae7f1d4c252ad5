#include "assignment1/sim/map_file.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "assignment1/sim/occupancy_grid.h"

namespace assignment1::sim {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& what) { throw WorldError(source + ": " + what); }

double number(const YAML::Node& root, const std::string& key, const std::string& source) {
  const YAML::Node n = root[key];
  if (!n) fail(source, "missing key '" + key + "'");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(YAML::Mark(), "");
    return v;
  } catch (const YAML::Exception&) {
    fail(source, key + ": expected a finite number");
  }
}

std::string text(const YAML::Node& root, const std::string& key, const std::string& source) {
  try {
    if (root[key].IsScalar()) return root[key].as<std::string>();
  } catch (const YAML::Exception&) {
  }
  fail(source, key + ": expected a string");
}

struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<int> pixels;  // row-major from the top row
};

// A PGM's header token, skipping white space and # comments.
std::string token(const std::string& b, size_t* pos) {
  while (*pos < b.size()) {
    if (std::isspace(static_cast<unsigned char>(b[*pos])))
      ++*pos;
    else if (b[*pos] == '#')
      while (*pos < b.size() && b[*pos] != '\n') ++*pos;
    else
      break;
  }
  const size_t start = *pos;
  while (*pos < b.size() && !std::isspace(static_cast<unsigned char>(b[*pos]))) ++*pos;
  return b.substr(start, *pos - start);
}

Pgm readPgm(const std::string& b, const std::string& name) {
  size_t pos = 0;
  const std::string magic = token(b, &pos);
  if (magic != "P5" && magic != "P2") fail(name, "not a PGM image (P5 or P2; map_saver writes P5)");
  Pgm p;
  for (int* field : {&p.width, &p.height, &p.maxval}) {
    const std::string t = token(b, &pos);
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || v <= 0 || v > 100000) fail(name, "malformed PGM header ('" + t + "')");
    *field = int(v);
  }
  if (p.maxval > 65535) fail(name, "PGM maxval above 65535");
  if (long(p.width) * long(p.height) > kMaxGridCells) fail(name, "image larger than the grid allows");
  const size_t n = size_t(p.width) * size_t(p.height);
  p.pixels.resize(n);
  if (magic == "P5") {
    ++pos;  // the single white space after maxval
    const size_t bytes = p.maxval > 255 ? 2 : 1;
    if (b.size() < pos + n * bytes) fail(name, "truncated: " + std::to_string(n) + " pixels expected");
    for (size_t i = 0; i < n; ++i) {
      const auto at = [&](size_t k) { return int(static_cast<unsigned char>(b[pos + k])); };
      p.pixels[i] = bytes == 1 ? at(i) : (at(2 * i) << 8) | at(2 * i + 1);
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      const std::string t = token(b, &pos);
      if (t.empty()) fail(name, "truncated: " + std::to_string(n) + " pixels expected");
      char* end = nullptr;
      const long v = std::strtol(t.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > p.maxval)
        fail(name, "pixel " + std::to_string(i) + " is '" + t + "', not 0 to maxval");
      p.pixels[i] = int(v);
    }
  }
  for (size_t i = 0; i < n; ++i)  // 16-bit P5 values above maxval
    if (p.pixels[i] > p.maxval) fail(name, "pixel " + std::to_string(i) + " above maxval");
  return p;
}

}  // namespace

Grid parseMapFile(const std::string& yaml_text, const std::string& source, const std::string& image_bytes,
                  const std::string& image_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail(source, std::string("not YAML: ") + e.what());
  }
  if (!root.IsMap()) fail(source, "expected a map_server map file (keys image, resolution, origin, ...)");
  if (!root["image"]) fail(source, "missing key 'image'");
  const double resolution = number(root, "resolution", source);
  if (!(resolution > 0.0)) fail(source, "resolution must be > 0");
  const YAML::Node origin = root["origin"];
  if (!origin || !origin.IsSequence() || origin.size() != 3) fail(source, "origin: expected [x, y, yaw]");
  double o[3];
  for (int i = 0; i < 3; ++i) {
    try {
      o[i] = origin[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(source, "origin: expected [x, y, yaw] as numbers");
    }
    if (!std::isfinite(o[i])) fail(source, "origin: expected finite numbers");
  }
  if (o[2] != 0.0) fail(source, "origin: a yaw other than 0 is not supported (the grid is axis-aligned)");
  const double occupied = root["occupied_thresh"] ? number(root, "occupied_thresh", source) : 0.65;
  const double free = root["free_thresh"] ? number(root, "free_thresh", source) : 0.196;
  if (!(occupied >= 0.0 && occupied <= 1.0 && free >= 0.0 && free <= 1.0))
    fail(source, "occupied_thresh and free_thresh must lie in [0, 1]");
  if (free > occupied) fail(source, "free_thresh must not exceed occupied_thresh");
  int negate = 0;
  if (root["negate"]) {
    try {
      negate = root["negate"].as<int>();
    } catch (const YAML::Exception&) {
      fail(source, "negate: expected 0 or 1");
    }
    if (negate != 0 && negate != 1) fail(source, "negate: expected 0 or 1");
  }
  const std::string mode = root["mode"] ? text(root, "mode", source) : "trinary";
  if (mode != "trinary" && mode != "scale" && mode != "raw")
    fail(source, "mode: expected trinary, scale or raw, got '" + mode + "'");
  if (mode == "scale" && !(free < occupied)) fail(source, "mode scale: free_thresh must be below occupied_thresh");

  const Pgm img = readPgm(image_bytes, image_name);
  Grid g;
  g.width = img.width;
  g.height = img.height;
  g.resolution = resolution;
  g.origin = {o[0], o[1]};
  g.cells.resize(img.pixels.size());
  for (int row = 0; row < img.height; ++row) {
    for (int col = 0; col < img.width; ++col) {
      // map_server: the colour on a 0-255 scale, negated if asked; the image's top row is the
      // grid's last.
      double color = img.pixels[size_t(row) * size_t(img.width) + size_t(col)] * 255.0 / img.maxval;
      if (negate) color = 255.0 - color;
      int8_t v;
      if (mode == "raw") {
        v = int8_t(std::lround(color));
      } else {
        const double occ = (255.0 - color) / 255.0;
        if (occ > occupied)
          v = 100;
        else if (occ < free)
          v = 0;
        else if (mode == "trinary")
          v = -1;
        else
          v = int8_t(1 + int(98.0 * (occ - free) / (occupied - free)));  // truncated, as map_server
      }
      g.cells[size_t(img.height - 1 - row) * size_t(img.width) + size_t(col)] = v;
    }
  }
  return g;
}

Grid loadMapFile(const std::string& yaml_path) {
  std::ifstream f(yaml_path);
  if (!f) fail(yaml_path, "cannot open the map file");
  std::stringstream yaml;
  yaml << f.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(yaml.str());
  } catch (const YAML::Exception& e) {
    fail(yaml_path, std::string("not YAML: ") + e.what());
  }
  if (!root.IsMap() || !root["image"]) fail(yaml_path, "missing key 'image'");
  std::string image = text(root, "image", yaml_path);
  if (image.empty()) fail(yaml_path, "image: empty");
  if (image[0] != '/') {
    const size_t slash = yaml_path.rfind('/');
    image = (slash == std::string::npos ? std::string() : yaml_path.substr(0, slash + 1)) + image;
  }
  std::ifstream in(image, std::ios::binary);
  if (!in) fail(yaml_path, "image: cannot open '" + image + "'");
  std::stringstream bytes;
  bytes << in.rdbuf();
  return parseMapFile(yaml.str(), yaml_path, bytes.str(), image);
}

}  // namespace assignment1::sim
