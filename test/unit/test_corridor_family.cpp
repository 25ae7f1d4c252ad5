// The corridor law's default mode on generated worlds of the building family (doc/server.md,
// "The corridor law"): from the corners of the start box the robot reaches the end of every
// corridor with no collision, and the end is detected as it leaves. The seeds are tuning seeds
// (1000-9999), most of them worlds where an earlier law or end detector failed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/mission/mission.h"
#include "assignment1/worldgen/world_generator.h"

using namespace assignment1;

namespace {

// How the law and end detector of commit b7be770 failed there (from every start alike, unless
// a start is named): "the end" = hit a corridor wall within 0.6 m of its end, turned towards a
// farthest reading far into the main room while the body was still beside the wall.
// The starts below are chosen so that each world where a start is named gets that start.
constexpr std::uint64_t kSeeds[] = {
    1016,  // 1.42 m wide, straight, 10.1 m long: the end (the right wall's)
    1033,  // 0.93 m, straight: the end, 0.4 m before it
    1065,  // 1.05 m, bends -13 and +14 degrees: the end
    1071,  // 0.99 m, a bend of 10 degrees, 4.0 m: the end
    1079,  // 1.12 m, straight, 10.4 m: the end
    1100,  // 0.97 m, a bend of -13 degrees: the end
    1121,  // 0.99 m, bends 4 and 13 degrees: the end
    1125,  // 1.60 m, straight: the end; and off its middle neither side is nearer than 0.9 m, so
           //   the old detector never knew it was in the corridor
    1132,  // 0.90 m, straight: the end
    1149,  // 1.07 m, straight: the end
    1153,  // 0.97 m, a bend of 14 degrees: the end
    1155,  // 0.93 m, a bend of 7 degrees, 10 m: the end
    1160,  // 0.98 m, a bend of 13 degrees, 3.9 m: the end
    1193,  // 0.96 m, bends -3 and 14 degrees, 11.9 m: from (0.3, -0.3, -20), the right door post
    1183,  // 1.06 m, a bend of -12 degrees: the end
    // Passed with b7be770, failed with a first version of the clear-path goal (the farthest
    // clear reading rather than the clear bearing nearest the farthest reading's): from a
    // corner facing the front wall, it turned into the start room or into the door post.
    1004,  // 0.91 m, straight, 11.5 m
    1068,  // 0.90 m, bends -4 and -10 degrees
    1198,  // 0.95 m, straight
    // Never failed.
    1003,
    1010,
};

struct Start {
  double dx, dy, deg;
};
// Corners of the start box (x, y within 0.3 m, yaw within 20 degrees), two in each world (a
// run takes about 0.2 s of CPU): a front one, turned towards the wall beside the doorway, and
// a back one, turned in to the middle, each of the four in every other world.
constexpr Start kFront[] = {{0.3, 0.3, 20}, {0.3, -0.3, -20}};
constexpr Start kBack[] = {{-0.3, 0.3, -20}, {-0.3, -0.3, 20}};

}  // namespace

TEST(CorridorFamily, CenteringLawThroughGeneratedCorridorsFromTheBoxCorners) {
  int k = 0;
  for (const std::uint64_t seed : kSeeds) {
    const worldgen::GeneratedWorld g = worldgen::generateWorld(seed);
    for (const Start& st : {kFront[k % 2], kBack[(k / 2) % 2]}) {
      sim::World w = g.world;
      w.start = {w.start.x + st.dx, w.start.y + st.dy, w.start.yaw + st.deg * kPi / 180};
      sim::Simulation s(w, sim::SimulationConfig{});
      const closed_loop::MissionRun r = closed_loop::driveCorridor(s, mission::CorridorLawConfig{});
      const std::string where = "seed " + std::to_string(seed) + " (" + g.summary() + "), start " +
                                std::to_string(st.dx) + " " + std::to_string(st.dy) + " " + std::to_string(st.deg);
      EXPECT_TRUE(r.corridor_done) << where;
      EXPECT_EQ(r.collisions, 0u) << where;
      // Where the end was detected: the robot's centre past the main room's entry wall, soon.
      const Pose2D& room = g.main_room;
      const double past =
          std::cos(room.yaw) * (r.corridor_end_pose.x - room.x) + std::sin(room.yaw) * (r.corridor_end_pose.y - room.y);
      EXPECT_GT(past, 0.0) << where << ": detected before the corridor's end";
      EXPECT_LT(past, 1.5) << where << ": detected late";
    }
    ++k;
  }
}
