// The message of the WorldError that parsing a world file's text throws ("" when it parses).
#pragma once

#include <string>

#include "assignment1/sim/world.h"

namespace assignment1::test_support {

inline std::string parseError(const std::string& yaml) {
  try {
    sim::parseWorld(yaml, "test.yaml");
  } catch (const sim::WorldError& e) {
    return e.what();
  }
  return "";
}

}  // namespace assignment1::test_support
