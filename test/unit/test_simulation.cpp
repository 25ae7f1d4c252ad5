// The stepped simulation: contact, watchdog, odometry and laser timing, without ROS.
#include <gtest/gtest.h>

#include <cmath>

#include "assignment1/sim/occupancy_grid.h"
#include "assignment1/sim/simulation.h"

using namespace assignment1;
using namespace assignment1::sim;

namespace {
// A wall whose near face is at x = 1.925, the robot at the origin facing it.
World wallAhead() { return parseWorld("walls:\n  - {from: [2, -5], to: [2, 5]}\nrobot: {start: [0, 0, 0]}\n", "test"); }
void run(Simulation& sim, double seconds) {
  const int n = int(std::lround(seconds / sim.config().step));
  for (int i = 0; i < n; ++i) sim.step();
}
}  // namespace

TEST(Simulation, RobotDrivenIntoAWallStopsAtContact) {
  Simulation sim(wallAhead(), SimulationConfig{});
  std::string first;
  for (int i = 0; i < 1000; ++i) {
    sim.command({0.5, 0.0});
    const StepEvents ev = sim.step();
    if (first.empty()) first = ev.collision;
  }
  EXPECT_EQ(first, "walls[0]");
  EXPECT_NEAR(sim.pose().x, 1.925 - 0.27, 0.002);
  EXPECT_LE(sim.pose().x, 1.925 - 0.27);
  EXPECT_EQ(sim.collisions(), 1u) << "one contact, however long it is pushed";
  EXPECT_EQ(sim.twist().v, 0.0);
  // Backing away and driving in again is a second collision.
  for (int i = 0; i < 100; ++i) sim.command({-0.3, 0.0}), sim.step();
  for (int i = 0; i < 300; ++i) sim.command({0.5, 0.0}), sim.step();
  EXPECT_EQ(sim.collisions(), 2u);
  EXPECT_EQ(sim.scene().discOverlap(sim.pose().position(), 0.27 - 1e-3), "");
}

TEST(Simulation, SlidingAlongAWallIsNotBlocked) {
  Simulation sim(parseWorld("walls:\n  - {from: [-5, 0.5], to: [5, 0.5]}\nrobot: {start: [0, 0, 0]}\n", "t"),
                 SimulationConfig{});
  for (int i = 0; i < 200; ++i) sim.command({0.5, 0.0}), sim.step();
  const double a = sim.config().limits.acc_lim_x, ramp = 0.5 / a;  // accelerate, then cruise
  EXPECT_NEAR(sim.pose().x, 0.5 * 2.0 - 0.5 * 0.5 * ramp, 0.01);
  EXPECT_EQ(sim.collisions(), 0u);
}

TEST(Simulation, WatchdogStopsTheRobotWithoutCommands) {
  Simulation sim(wallAhead(), SimulationConfig{});
  sim.command({0.5, 0.0});
  run(sim, 0.45);
  EXPECT_GT(sim.twist().v, 0.4) << "still commanded within the timeout";
  run(sim, 0.6);  // past 0.5 s: decelerate from 0.5 m/s
  EXPECT_EQ(sim.twist().v, 0.0);
  const double x = sim.pose().x;
  run(sim, 1.0);
  EXPECT_EQ(sim.pose().x, x);
}

TEST(Simulation, AtRestOnlyOnceNothingWillMoveTheBase) {
  // What lets lockstep stand sim time still: a base at rest stays so until a new command.
  Simulation sim(wallAhead(), SimulationConfig{});
  EXPECT_TRUE(sim.atRest());
  sim.command({0.3, 0.0});
  EXPECT_FALSE(sim.atRest()) << "a fresh command will move it";
  run(sim, 0.3);
  sim.command({0.0, 0.0});
  EXPECT_FALSE(sim.atRest()) << "still braking";
  run(sim, 1.0);
  EXPECT_TRUE(sim.atRest());
  sim.command({0.0, 0.2});
  run(sim, 0.2);
  EXPECT_FALSE(sim.atRest()) << "turning in place";
  run(sim, 1.0);  // the watchdog stops it
  EXPECT_TRUE(sim.atRest());
}

TEST(Simulation, OdometryFollowsMotionAndDrifts) {
  SimulationConfig cfg;
  Simulation exact(wallAhead(), cfg);
  cfg.odom_scale_error_linear = 0.1;
  Simulation drifting(wallAhead(), cfg);
  for (Simulation* s : {&exact, &drifting})
    for (int i = 0; i < 200; ++i) s->command({0.3, 0.4}), s->step();
  EXPECT_NEAR(exact.odomPose().x, exact.pose().x, 1e-9);
  EXPECT_NEAR(exact.odomPose().y, exact.pose().y, 1e-9);
  EXPECT_NEAR(exact.odomPose().yaw, exact.pose().yaw, 1e-9);
  EXPECT_NEAR(norm(drifting.odomPose().position()), 1.1 * norm(drifting.pose().position()), 0.01);
}

TEST(Simulation, ScansComeAtTheLaserRateStampedAtTheirStart) {
  Simulation sim(wallAhead(), SimulationConfig{});
  int scans = 0;
  double last = -1;
  for (int i = 0; i < 1000; ++i) {  // 10 s
    if (sim.step().scan_ready) {
      ++scans;
      const double stamp = sim.lastScan().stamp;
      EXPECT_NEAR(std::fmod(stamp + 1e-9, 0.1), 0.0, 1e-6);
      EXPECT_GT(stamp, last);
      EXPECT_LT(sim.time() - stamp, 0.1) << "delivered once the sweep is over";
      last = stamp;
    }
  }
  EXPECT_GE(scans, 99);
  EXPECT_LE(scans, 100);
}

TEST(Simulation, LastScanCarriesTheLasersGeometry) {
  Simulation sim(wallAhead(), SimulationConfig{});
  while (!sim.step().scan_ready) {
  }
  const Scan& s = sim.lastScan();
  const LaserConfig& l = sim.config().laser;
  EXPECT_EQ(s.angle_min, l.angle_min);
  EXPECT_EQ(s.angle_increment, l.angleIncrement());
  EXPECT_EQ(s.range_min, l.range_min);
  EXPECT_EQ(s.range_max, l.range_max);
  ASSERT_EQ(s.ranges.size(), size_t(l.beams));
  EXPECT_NEAR(s.bearing(size_t(l.beams - 1)), l.angle_max, 1e-9);
  EXPECT_NEAR(s.ranges[333], 1.925 - l.mount_x, 0.03) << "the wall straight ahead";
}

TEST(Simulation, LaserNoiseDependsOnSeedAndTimeNotOnHistory) {
  // B's first sweep is cut short by a reset, so B makes one scan fewer than A before t = 1 s:
  // a single random stream would give all later scans other noise.
  Simulation a(wallAhead(), SimulationConfig{}), b(wallAhead(), SimulationConfig{});
  run(a, 1.0);
  b.step();
  b.step();
  b.reset();
  run(b, 0.98);
  ASSERT_DOUBLE_EQ(a.lastScan().stamp, b.lastScan().stamp);
  EXPECT_EQ(a.lastScan().ranges, b.lastScan().ranges);
  SimulationConfig other;
  other.seed = 2;
  Simulation c(wallAhead(), other);
  run(c, 1.0);
  EXPECT_NE(a.lastScan().ranges, c.lastScan().ranges);
  const std::vector<float> before = a.lastScan().ranges;
  run(a, 0.1);  // and the next sweep, from the same pose, is not a copy of the last
  EXPECT_NE(before, a.lastScan().ranges);
}

TEST(Simulation, TeleportRefusesObstaclesAndStopsTheRobot) {
  Simulation sim(wallAhead(), SimulationConfig{});
  sim.command({0.5, 0.0});
  run(sim, 0.3);
  const std::string why = sim.teleport({1.9, 0.0, 0.0});
  EXPECT_NE(why.find("overlaps walls[0]"), std::string::npos) << why;
  EXPECT_NE(sim.teleport({NAN, 0.0, 0.0}), "");
  EXPECT_EQ(sim.teleport({-1.0, 1.0, 1.0}), "");
  EXPECT_DOUBLE_EQ(sim.pose().x, -1.0);
  EXPECT_EQ(sim.twist().v, 0.0);
  run(sim, 0.5);
  EXPECT_DOUBLE_EQ(sim.pose().x, -1.0) << "the old command does not survive a teleport";
  sim.reset();
  EXPECT_DOUBLE_EQ(sim.pose().x, 0.0);
}

TEST(OccupancyGrid, MapHoldsInMapEntriesOnly) {
  const World w = loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  const Grid g = rasterise(w, 0.05, 0.5);
  EXPECT_EQ(g.atPoint({0.79, 1.0}), 100) << "wall 1";
  EXPECT_EQ(g.atPoint({0.0, 0.0}), 0) << "start";
  EXPECT_EQ(g.atPoint({3.0, 0.0}), 0) << "corridor";
  EXPECT_EQ(g.atPoint({9.69, -1.5}), 100) << "the partition";
  EXPECT_EQ(g.atPoint({9.658, 0.609}), 0) << "the furniture is not on the map (the course's holds the walls only)";
  EXPECT_EQ(g.atPoint({11.455, -3.794}), 0) << "tables are not on the map";
  EXPECT_EQ(g.atPoint({-50, 0}), -1);
  // The corridor stays open: cells between the walls at x = 3.
  int free = 0;
  for (double y = -0.5; y <= 0.5; y += 0.05) free += g.atPoint({3.0, y}) == 0;
  EXPECT_GE(free, 17);
}
