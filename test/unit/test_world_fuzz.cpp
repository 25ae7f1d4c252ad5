// Malformed world files: deterministic mutations of the shipped worlds' text must either parse
// into a world within the documented limits (which then rasterises, or is refused with a
// WorldError) or be refused with a one-line WorldError naming the file - never another
// exception type, never a crash or an absurd allocation.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "assignment1/sim/occupancy_grid.h"
#include "assignment1/sim/world.h"

using namespace assignment1;
using namespace assignment1::sim;

namespace {

constexpr int kMutationsPerWorld = 2000;
constexpr unsigned kSeed = 20240917u;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Spans of the text that look like numbers: what the value replacements aim at.
std::vector<std::pair<size_t, size_t>> numberSpans(const std::string& t) {
  std::vector<std::pair<size_t, size_t>> spans;
  const auto in_number = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == 'e';
  };
  for (size_t i = 0; i < t.size();) {
    if (!std::isdigit(static_cast<unsigned char>(t[i])) &&
        !(t[i] == '-' && i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1])))) {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j < t.size() && in_number(t[j])) ++j;
    spans.emplace_back(i, j - i);
    i = j;
  }
  return spans;
}

const std::vector<std::string> kValues = {
    "1e6",    "100000", "-100000", "1e308",  "-1e308", "1e400", "nan",  ".nan",     "NaN",  "inf",  ".inf", "-.inf",
    "",       "0",      "-0",      "1e-308", "999.99", "-1000", "1000", "1000.001", "2000", "-4e3", "abc",  "[1, 2]",
    "{a: 1}", "~",      "null",    "0x10",   "\"5\"",  "true",  "[]",   "{}",       "- 1",  "3.",   ".5",   "1e9"};
const std::string kPunctuation = "[]{}:,-#&*!|>'\"%@`?\\\n \t";

std::string mutate(std::string t, std::mt19937& rng) {
  const auto pick = [&](size_t n) { return n == 0 ? size_t(0) : size_t(rng() % n); };
  const int count = 1 + int(rng() % 3);
  for (int k = 0; k < count && !t.empty(); ++k) {
    switch (rng() % 6) {
      case 0:  // delete a few characters
        t.erase(pick(t.size()), 1 + pick(4));
        break;
      case 1: {  // duplicate a run
        const size_t at = pick(t.size());
        t.insert(at, t.substr(at, 1 + pick(12)));
        break;
      }
      case 2:  // swap two characters
        std::swap(t[pick(t.size())], t[pick(t.size())]);
        break;
      case 3: {  // replace a number with a huge, negative, non-finite, empty or wrong value
        const auto spans = numberSpans(t);
        if (spans.empty()) break;
        const auto& s = spans[pick(spans.size())];
        t.replace(s.first, s.second, kValues[pick(kValues.size())]);
        break;
      }
      case 4:  // truncate
        t.resize(pick(t.size()));
        break;
      default:  // insert YAML punctuation
        t.insert(pick(t.size() + 1), 1 + pick(2), kPunctuation[pick(kPunctuation.size())]);
        break;
    }
  }
  return t;
}

// Why a parsed world breaks the documented limits ("" when it does not).
std::string limitViolation(const World& w) {
  const auto within = [](double v) { return std::isfinite(v) && std::abs(v) <= kMaxWorldCoordinate; };
  if (!within(w.start.x) || !within(w.start.y) || !std::isfinite(w.start.yaw)) return "start";
  for (const Obstacle& o : w.obstacles) {
    const Footprint& f = o.footprint;
    Vec2 lo, hi;
    f.bounds(&lo, &hi);
    if (!within(lo.x) || !within(lo.y) || !within(hi.x) || !within(hi.y)) return o.label + ": extent";
    if (!(o.height > 0.0 && o.height <= kMaxObstacleHeight)) return o.label + ": height";
    if (!std::isfinite(f.yaw)) return o.label + ": yaw";
    if (f.kind == Footprint::Kind::kCircle) {
      if (!(f.radius > 0.0 && f.radius <= kMaxObstacleSize)) return o.label + ": radius";
    } else if (!(f.half_x > 0.0 && f.half_y > 0.0 && f.half_x <= std::sqrt(2.0) * kMaxWorldCoordinate &&
                 f.half_y <= 0.5 * kMaxObstacleSize)) {
      return o.label + ": size";
    }
  }
  return "";
}

// Why a WorldError's message is not one line naming the file ("" when it is).
std::string badMessage(const std::string& what, const std::string& source) {
  if (what.rfind(source + ": ", 0) != 0) return "does not start with the source name";
  if (what.find_first_of("\n\r") != std::string::npos) return "is not one line";
  return "";
}

struct Outcome {
  int parsed = 0, refused = 0, rasterised = 0, map_refused = 0, failures = 0;
};

void fuzz(const std::string& source, Outcome* out) {
  const std::string original = readFile(source);
  ASSERT_FALSE(original.empty()) << source;
  ASSERT_NO_THROW(parseWorld(original, source)) << "the unmutated world must parse";
  std::mt19937 rng(kSeed);
  const auto fail = [&](const std::string& why, const std::string& text) {
    if (++out->failures <= 5) ADD_FAILURE() << source << ": " << why << "\n--- mutated text ---\n" << text;
  };
  for (int i = 0; i < kMutationsPerWorld; ++i) {
    const std::string text = mutate(original, rng);
    try {
      const World w = parseWorld(text, source);
      ++out->parsed;
      const std::string violation = limitViolation(w);
      if (!violation.empty()) fail("parsed a world outside the limits (" + violation + ")", text);
      try {
        const Grid g = rasterise(w, 0.05, 0.5);
        ++out->rasterised;
        if (g.cells.size() != size_t(g.width) * size_t(g.height)) fail("inconsistent grid", text);
      } catch (const WorldError& e) {
        ++out->map_refused;
        const std::string bad = badMessage(e.what(), source);
        if (!bad.empty()) fail("rasterise's message " + bad + ": " + e.what(), text);
      }
    } catch (const WorldError& e) {
      ++out->refused;
      const std::string bad = badMessage(e.what(), source);
      if (!bad.empty()) fail("the message " + bad + ": " + e.what(), text);
    } catch (const std::exception& e) {
      fail(std::string("threw ") + typeid(e).name() + " instead of WorldError: " + e.what(), text);
    } catch (...) {
      fail("threw something that is not a std::exception", text);
    }
  }
}

}  // namespace

TEST(WorldFuzz, MutatedShippedWorldsParseWithinLimitsOrFailWithOneLine) {
  for (const char* source : {WORLDS_DIR "/robotics_library.yaml", WORLDS_DIR "/straight_corridor.yaml"}) {
    Outcome out;
    fuzz(source, &out);
    EXPECT_EQ(out.failures, 0) << source;
    // The mutations exercise both outcomes, not only one of them.
    EXPECT_GT(out.parsed, kMutationsPerWorld / 20) << source;
    EXPECT_GT(out.refused, kMutationsPerWorld / 20) << source;
    std::printf("[ fuzz     ] %s: %d mutations, %d parsed (%d rasterised, %d maps refused), %d refused\n", source,
                kMutationsPerWorld, out.parsed, out.rasterised, out.map_refused, out.refused);
  }
}
