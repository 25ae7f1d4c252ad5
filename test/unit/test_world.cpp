// World files: the default world's contents and one error per kind of malformed entry.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <vector>

#include "assignment1/sim/occupancy_grid.h"
#include "assignment1/sim/simulation.h"
#include "assignment1/sim/world.h"
#include "support/parse_error.h"

using namespace assignment1;
using namespace assignment1::sim;

namespace {
using test_support::parseError;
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
  EXPECT_EQ(boxes, 9);  // low bookshelf, 4 tall bookshelves, the desk's 4 panels
  EXPECT_EQ(cylinders, 4);
  EXPECT_DOUBLE_EQ(w.start.x, 0.0);
  EXPECT_DOUBLE_EQ(w.start.y, 0.0);
}

TEST(World, DefaultWorldHasTheCoursesFurnitureAtTheLaserPlane) {
  // The course's world (robotics_library.world with its <state>, the AWS meshes cut at 0.095 m),
  // in map: centre, size along the item's axes, yaw, height. To 1 cm, and none of it on /map.
  struct Item {
    double x, y, sx, sy, yaw, height;
  };
  const Item course[] = {{9.658, 0.609, 0.856, 0.867, 0.0, 0.758},       {7.819, -4.666, 2.668, 0.333, -0.0052, 2.041},
                         {10.499, -4.666, 2.668, 0.333, -0.0052, 2.041}, {13.729, -3.497, 2.668, 0.333, 1.5861, 2.041},
                         {11.700, 1.933, 2.668, 0.333, -3.1383, 2.041},  {9.166, -0.231, 0.062, 0.606, -1.5769, 0.832},
                         {8.974, -1.590, 2.696, 0.010, -1.5769, 0.832},  {9.350, -1.593, 2.696, 0.010, -1.5769, 0.832},
                         {9.149, -2.957, 0.062, 0.606, -1.5769, 0.832}};
  const World w = loadWorldFile(WORLDS_DIR "/robotics_library.yaml");
  std::vector<const Obstacle*> boxes;
  for (const Obstacle& o : w.obstacles)
    if (o.label.rfind("boxes", 0) == 0) boxes.push_back(&o);
  ASSERT_EQ(boxes.size(), std::size(course));
  for (const Item& c : course) {
    const Obstacle* match = nullptr;
    for (const Obstacle* o : boxes)
      if (std::hypot(o->footprint.center.x - c.x, o->footprint.center.y - c.y) < 0.01) match = o;
    ASSERT_NE(match, nullptr) << "no box at (" << c.x << ", " << c.y << ")";
    const Footprint& f = match->footprint;
    // The same rectangle: both half extents, the yaw modulo a half turn.
    EXPECT_NEAR(2.0 * f.half_x, c.sx, 0.01) << match->label;
    EXPECT_NEAR(2.0 * f.half_y, c.sy, 0.01) << match->label;
    EXPECT_NEAR(std::abs(std::sin(f.yaw - c.yaw)), 0.0, 0.01) << match->label;
    EXPECT_NEAR(match->height, c.height, 0.01) << match->label;
    EXPECT_FALSE(match->in_map) << match->label << ": the course's map holds the walls only";
  }
  // On the map: the walls, nothing of the furniture or the tables.
  const Grid g = rasterise(w, 0.05, 0.5);
  for (const Item& c : course) EXPECT_EQ(g.atPoint({c.x, c.y}), 0) << "(" << c.x << ", " << c.y << ")";
  for (const Obstacle& o : w.obstacles)
    if (o.label.rfind("walls", 0) == 0) EXPECT_EQ(g.atPoint(o.footprint.center), 100) << o.label;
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

TEST(World, ExtentBeyondTheLimitsIsRefusedNamingTheEntry) {
  // The reported crash: an obstacle 100 km away made the map a 2-million-cell square.
  const std::string far = parseError(std::string("walls:\n  - {from: [0, 0], to: [1, 0]}\n"
                                                 "  - {from: [100000, 0], to: [100001, 0]}\n") +
                                     kRobot);
  EXPECT_EQ(far.rfind("test.yaml: walls[1]: from: (100000, 0) is more than 1000 m from the origin", 0), 0u) << far;
  EXPECT_NE(parseError(std::string("cylinders:\n  - {center: [-1e308, 0], radius: 0.2}\n") + kRobot)
                .find("cylinders[0]: center: (-1e+308, 0) is more than 1000 m"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("boxes:\n  - {center: [0, 5], size: [1e6, 1]}\n") + kRobot)
                .find("boxes[0]: size[0] must be at most 1000 m (got 1e+06)"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("cylinders:\n  - {center: [0, 5], radius: 1001}\n") + kRobot)
                .find("cylinders[0]: radius must be at most 1000 m"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("walls:\n  - {from: [0, 5], to: [1, 5], thickness: 5000}\n") + kRobot)
                .find("walls[0]: thickness must be at most 1000 m"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("walls:\n  - {from: [0, 5], to: [1, 5], height: 1e5}\n") + kRobot)
                .find("walls[0]: height must be at most 100 m"),
            std::string::npos);
  // Centre within the limit, the footprint beyond it.
  EXPECT_NE(parseError(std::string("boxes:\n  - {center: [900, 0], size: [300, 1]}\n") + kRobot)
                .find("boxes[0]: reaches 1050 m from the origin"),
            std::string::npos);
  EXPECT_NE(parseError("robot: {start: [0, 2000, 0]}\n").find("test.yaml: robot: start: (0, 2000) is more than 1000 m"),
            std::string::npos);
  EXPECT_NE(parseError(std::string("walls:\n  - {from: [0, 0], to: [1, .inf]}\n") + kRobot)
                .find("walls[0]: to: expected a finite number, got '.inf'"),
            std::string::npos);
  // At the limit is fine.
  EXPECT_EQ(
      parseError(std::string("walls:\n  - {from: [-999, 0], to: [999, 0], thickness: 1, height: 100}\n") + kRobot), "");
}

TEST(World, MessagesStayOnOneLine) {
  const std::string nested =
      parseError(std::string("cylinders:\n  - {center: [[1, 2], [3, 4]], radius: 0.2}\n") + kRobot);
  EXPECT_NE(nested.find("cylinders[0]: center: expected a finite number"), std::string::npos) << nested;
  EXPECT_EQ(nested.find('\n'), std::string::npos) << nested;
  const std::string key =
      parseError(std::string("walls:\n  - {\"thick\\nness\": 1, from: [0, 0], to: [1, 0]}\n") + kRobot);
  EXPECT_NE(key.find("walls[0]: unknown key 'thick\\nness'"), std::string::npos) << key;
  const std::string complex_key = parseError(std::string("walls:\n  - {[a, b]: 1}\n") + kRobot);
  EXPECT_NE(complex_key.find("walls[0]: keys must be plain names"), std::string::npos) << complex_key;
  EXPECT_EQ(complex_key.find('\n'), std::string::npos) << complex_key;
}

TEST(World, ADirectoryIsNotAWorldFile) {
  try {
    loadWorldFile(WORLDS_DIR);
    FAIL() << "no error for a directory";
  } catch (const WorldError& e) {
    EXPECT_EQ(std::string(e.what()), std::string(WORLDS_DIR) + ": is a directory, not a world file");
  }
}

TEST(World, RasteriseRefusesAnAbsurdGrid) {
  // A world built in code skips parseWorld's limits; rasterise still refuses to allocate.
  World w;
  w.source = "code";
  w.obstacles.push_back({"cylinders[0]", Footprint::circle({400.0, 400.0}, 1.0), 1.0, true});
  try {
    rasterise(w, 0.05, 0.5);  // 8000 x 8000 cells
    FAIL() << "a 64-million-cell map was made";
  } catch (const WorldError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("code: cannot rasterise the map: it would be ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than the limit of 50000000 cells"), std::string::npos) << e.what();
  }
  const Grid coarse = rasterise(w, 1.0, 0.5);
  EXPECT_EQ(coarse.cells.size(), size_t(coarse.width) * size_t(coarse.height));
  EXPECT_EQ(coarse.atPoint({400.0, 400.0}), 100);
  w.obstacles[0].footprint.center = {1e300, 0.0};
  EXPECT_THROW(rasterise(w, 0.05, 0.5), WorldError);
  w.obstacles[0].footprint.center = {std::nan(""), 0.0};
  EXPECT_THROW(rasterise(w, 0.05, 0.5), WorldError);
  w.obstacles[0].footprint.center = {1.0, 0.0};
  EXPECT_THROW(rasterise(w, 0.0, 0.5), WorldError);
  EXPECT_THROW(rasterise(w, 0.05, -1.0), WorldError);
  EXPECT_NO_THROW(rasterise(w, 0.05, 0.5));
}
