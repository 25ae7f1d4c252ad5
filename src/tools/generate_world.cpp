// generate_world --seed N [--out FILE]: a world of the mission's family, from a seed
// (doc/worlds.md, "World generator"). The YAML goes to stdout or FILE; Pose_B and a summary go
// to stderr. No ROS: a plain program, installed as a package executable so that rosrun finds
// it.
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "assignment1/worldgen/world_generator.h"

namespace {

const char* kUsage =
    "usage: generate_world --seed N [--out FILE]\n"
    "  Writes a random world of the mission's family (a start room, a corridor 0.9-1.6 m wide and\n"
    "  3-12 m long with up to two bends, a main room with tables, shelves, boxes, a desk and\n"
    "  partitions) with the Pose_B it was checked for, as a world file (mission.pose_b).\n"
    "  The same seed always gives the same file.\n"
    "  --seed N     the seed, 0 .. 18446744073709551615\n"
    "  --out FILE   write the world there instead of to stdout\n"
    "  --help       this text\n"
    "  Exit: 0 written; 1 no valid world or FILE not writable; 2 a bad argument.\n";

[[noreturn]] void badArgument(const std::string& why) {
  std::cerr << "generate_world: " << why << " (see --help)\n";
  std::exit(2);
}

std::uint64_t parseSeed(const std::string& text) {
  // Digits only: strtoull would take "-1", " 7" or "0x10" without a word.
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    badArgument("--seed needs a non-negative whole number, got '" + text + "'");
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) badArgument("--seed " + text + " is larger than 18446744073709551615");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  bool have_seed = false;
  std::uint64_t seed = 0;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const std::string& name) -> std::string {
      if (arg.size() > name.size() && arg.compare(0, name.size() + 1, name + "=") == 0)
        return arg.substr(name.size() + 1);
      if (i + 1 >= argc) badArgument(name + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--seed" || arg.rfind("--seed=", 0) == 0) {
      if (have_seed) badArgument("--seed given twice");
      seed = parseSeed(value("--seed"));
      have_seed = true;
    } else if (arg == "--out" || arg.rfind("--out=", 0) == 0) {
      if (!out.empty()) badArgument("--out given twice");
      out = value("--out");
      if (out.empty()) badArgument("--out needs a file name");
    } else {
      badArgument("unknown argument '" + arg + "'");
    }
  }
  if (!have_seed) badArgument("--seed N is required");

  assignment1::worldgen::GeneratedWorld world;
  try {
    world = assignment1::worldgen::generateWorld(seed);
  } catch (const std::exception& e) {
    std::cerr << "generate_world: " << e.what() << "\n";
    return 1;
  }
  if (out.empty()) {
    std::cout << world.yaml << std::flush;
  } else {
    std::ofstream file(out, std::ios::binary);
    file << world.yaml;
    file.close();
    if (!file) {
      std::cerr << "generate_world: cannot write " << out << "\n";
      return 1;
    }
  }
  using assignment1::worldgen::formatFixed;
  const auto& b = world.pose_b;
  std::cerr << "Pose_B: x " << formatFixed(b.x, 3) << " y " << formatFixed(b.y, 3) << " yaw " << formatFixed(b.yaw, 4)
            << " rad (rosrun assignment1 client " << formatFixed(b.x, 3) << " " << formatFixed(b.y, 3) << " 0 0 "
            << formatFixed(b.yaw * 180.0 / assignment1::kPi, 1) << ")\n"
            << world.summary() << "\n";
  return 0;
}
