// The whole mission, default methods, on 20 generated worlds it was never tuned on (seeds
// 30000-30019; tuning uses 1000-9999, doc/evaluation.md's figures 20000-20199): each SUCCEEDED
// with no collision, every table in clear view from Pose_B found within 2 cm, and no false one.
// The runs are closed_loop::runMission, what `rosrun assignment1 evaluate` measures.
#include <gtest/gtest.h>

#include <cstdio>

#include "assignment1/eval/closed_loop.h"
#include "assignment1/eval/scoring.h"
#include "assignment1/worldgen/world_generator.h"

using namespace assignment1;

TEST(MissionWorlds, TwentyUnseenBuildingsEndToEnd) {
  int succeeded = 0, in_view = 0, found = 0, false_tables = 0;
  double worst = 0.0;
  for (std::uint64_t seed = 30000; seed < 30020; ++seed) {
    const worldgen::GeneratedWorld g = worldgen::generateWorld(seed);
    sim::Simulation sim(g.world, sim::SimulationConfig{});
    const closed_loop::MissionRun r =
        closed_loop::runMission(sim, {g.pose_b.x, g.pose_b.y, g.pose_b.yaw, true}, mission::MissionConfig{});
    std::vector<Vec2> reported;
    for (const mission::Table& t : r.tables) reported.push_back(t.position);
    std::vector<eval::TrueTable> truth;
    for (const worldgen::Table& t : g.tables) truth.push_back({t.center, t.in_view});
    const eval::TableScore s = eval::scoreTables(reported, truth);
    const std::string world = "seed " + std::to_string(seed) + " (" + g.summary() + ")";
    EXPECT_EQ(r.outcome, mission::Mission::Outcome::kSucceeded) << world << ": " << r.text;
    EXPECT_EQ(r.collisions, 0u) << world;
    EXPECT_EQ(s.missed, 0) << world << ": " << r.text;
    EXPECT_EQ(s.false_tables, 0) << world;
    EXPECT_LE(s.max_error, 0.02) << world;
    succeeded += r.outcome == mission::Mission::Outcome::kSucceeded && r.collisions == 0;
    in_view += g.tables_in_view;
    found += s.found;
    false_tables += s.false_tables;
    worst = std::max(worst, s.max_error);
  }
  std::printf(
      "20 unseen worlds: %d succeeded without collision; %d of %d tables in view found, %d false, worst "
      "centre error %.1f mm\n",
      succeeded, found, in_view, false_tables, 1000 * worst);
}
