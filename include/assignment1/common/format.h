// Numbers in the texts people read (feedback, abort reasons, logs).
#pragma once

#include <cstdio>
#include <string>

namespace assignment1 {

/// `v` with `digits` decimals: fixed(2.0) == "2.0", fixed(3.214, 2) == "3.21".
inline std::string fixed(double v, int digits = 1) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

}  // namespace assignment1
