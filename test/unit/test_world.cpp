// World files: the default world's contents and one error per kind of malformed entry.
#include <gtest/gtest.h>

#include "assignment1/sim/simulation.h"
#include "assignment1/sim/world.h"

using namespace assignment1;
using namespace assignment1::sim;

namespace {
// The message of the WorldError that parsing `yaml` throws ("" when it parses).
std::string parseError(const std::string& yaml) {
  try {
    parseWorld(yaml, "test.yaml");
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}
const char* kRobot = "robot: {start: [0, 0, 0]}\n";
}  // namespace

TEST(World, DefaultWorldHasTheReferenceGeometry) {
  const World w = loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  EXPECT_EQ(w.name, "robotics_library");
  int walls = 0, boxes = 0, cylinders = 0;
  for (const Obstacle& o : w.obstacles) {
    if (o.label.rfind("walls", 0) == 0) ++walls;
    if (o.label.rfind("boxes", 0) == 0) ++boxes;
    if (o.label.rfind("cylinders", 0) == 0) {
      ++cylinders;
      EXPECT_FALSE(o.in_map) << o.label << ": the original map lacks the tables";
      EXPECT_NEAR(o.footprint.radius, 0.1831, 1e-9);
    }
  }
  EXPECT_EQ(walls, 17);
  EXPECT_EQ(boxes, 9);  // low bookshelf, 4 desk legs, 4 tall bookshelves
  EXPECT_EQ(cylinders, 4);
  EXPECT_DOUBLE_EQ(w.start.x, 0.0);
  EXPECT_DOUBLE_EQ(w.start.y, 0.0);
}

TEST(World, WallDefaultsAndGeometry) {
  const World w = parseWorld(std::string("walls:\n  - {from: [0, 0], to: [2, 0]}\n") + kRobot, "t");
  ASSERT_EQ(w.obstacles.size(), 1u);
  const Footprint& f = w.obstacles[0].footprint;
  EXPECT_NEAR(f.half_x, 1.0, 1e-12);
  EXPECT_NEAR(f.half_y, 0.5 * kDefaultWallThickness, 1e-12);
  EXPECT_DOUBLE_EQ(w.obstacles[0].height, kDefaultWallHeight);
  EXPECT_TRUE(w.obstacles[0].in_map);
  EXPECT_NEAR(f.signedDistance({1.0, 1.0}), 1.0 - 0.075, 1e-12);
  EXPECT_LT(f.signedDistance({1.0, 0.0}), 0.0);
}

TEST(World, MissingKeyNamesFileEntryAndKey) {
  const std::string e = parseError(std::string("walls:\n  - {from: [0, 0]}\n") + kRobot);
  EXPECT_NE(e.find("test.yaml: walls[0]: missing key 'to'"), std::string::npos) << e;
}

TEST(World, WrongTypeIsNamed) {
  const std::string e = parseError(std::string("cylinders:\n  - {center: [1, abc], radius: 0.2}\n") + kRobot);
  EXPECT_NE(e.find("cylinders[0]: center: expected a finite number, got 'abc'"), std::string::npos) << e;
  const std::string e2 = parseError(std::string("boxes:\n  - {center: [1, 2, 3], size: [1, 1]}\n") + kRobot);
  EXPECT_NE(e2.find("boxes[0]: center: expected a list of 2 numbers"), std::string::npos) << e2;
  const std::string e3 = parseError(std::string("walls:\n  - {from: [0, 0], to: [1, 0], in_map: maybe}\n") + kRobot);
  EXPECT_NE(e3.find("walls[0]: in_map: expected true or false"), std::string::npos) << e3;
}

TEST(World, UnknownKeyIsNamed) {
  const std::string e = parseError(std::string("walls:\n  - {from: [0, 0], to: [1, 0], thikness: 0.2}\n") + kRobot);
  EXPECT_NE(e.find("walls[0]: unknown key 'thikness'"), std::string::npos) << e;
  const std::string top = parseError(std::string("tables: []\n") + kRobot);
  EXPECT_NE(top.find("top level: unknown key 'tables'"), std::string::npos) << top;
}

TEST(World, NegativeSizesAreRefused) {
  EXPECT_NE(parseError(std::string("boxes:\n  - {center: [1, 1], size: [-1, 1]}\n") + kRobot)
                .find("boxes[0]: size must be > 0"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("cylinders:\n  - {center: [1, 1], radius: -0.2}\n") + kRobot)
                .find("cylinders[0]: radius must be > 0"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("walls:\n  - {from: [0, 0], to: [1, 0], thickness: 0}\n") + kRobot)
                .find("walls[0]: thickness must be > 0"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("walls:\n  - {from: [1, 1], to: [1, 1]}\n") + kRobot).find("same point"),
            std::string::npos);
}

TEST(World, MissingRobotAndBadYaml) {
  EXPECT_NE(parseError("walls: []\n").find("missing key 'robot'"), std::string::npos);
  EXPECT_NE(parseError("walls: [\n").find("test.yaml: not valid YAML"), std::string::npos);
  try {
    loadWorldFile("/nonexistent/world.yaml");
    FAIL() << "no error for a missing file";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.yaml: cannot open"), std::string::npos);
  }
}

TEST(World, StartInsideAnObstacleIsRefused) {
  World w = parseWorld("walls:\n  - {from: [0.2, -1], to: [0.2, 1]}\nrobot: {start: [0, 0, 0]}\n", "test.yaml");
  try {
    Simulation sim(w, SimulationConfig{});
    FAIL() << "a start pose 0.2 m from a wall was accepted for a 0.27 m robot";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml: robot.start:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("walls[0]"), std::string::npos) << e.what();
  }
  w.start = {-1.0, 0.0, 0.0};
  EXPECT_NO_THROW(Simulation(w, SimulationConfig{}));
}
