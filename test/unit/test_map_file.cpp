// map_server map files (YAML + PGM) read as map_server reads them.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "assignment1/sim/map_file.h"

namespace assignment1::sim {
namespace {

// A 3 x 2 binary PGM: top row black, grey, white; bottom row white, black, dark grey.
const std::string kPgm = std::string("P5\n# map_saver\n3 2\n255\n") + std::string("\x00\x80\xff\xff\x00\x40", 6);
const std::string kYaml =
    "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

std::string error(const std::string& yaml, const std::string& image = kPgm) {
  try {
    parseMapFile(yaml, "m.yaml", image, "m.pgm");
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

TEST(MapFile, TrinaryAsMapServerReadsIt) {
  const Grid g = parseMapFile(kYaml, "m.yaml", kPgm, "m.pgm");
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_DOUBLE_EQ(g.resolution, 0.05);
  EXPECT_DOUBLE_EQ(g.origin.x, -1.0);
  EXPECT_DOUBLE_EQ(g.origin.y, 2.0);
  // The image's top row is the grid's last: black occupied, mid grey unknown, white free.
  EXPECT_EQ(g.at(0, 1), 100);
  EXPECT_EQ(g.at(1, 1), -1);
  EXPECT_EQ(g.at(2, 1), 0);
  EXPECT_EQ(g.at(0, 0), 0);
  EXPECT_EQ(g.at(1, 0), 100);
  EXPECT_EQ(g.at(2, 0), 100);  // 0x40: occupancy 0.75 > 0.65
  EXPECT_EQ(g.atPoint({-0.975, 2.075}), 100);
}

TEST(MapFile, NegateScaleRawAndAsciiPgm) {
  const Grid n = parseMapFile(kYaml + "", "m.yaml", kPgm, "m.pgm");
  const Grid neg =
      parseMapFile("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n", "m.yaml", kPgm, "m.pgm");
  EXPECT_EQ(neg.at(0, 1), 0);    // black negated: free
  EXPECT_EQ(neg.at(2, 1), 100);  // white negated: occupied
  const Grid scale = parseMapFile(kYaml + "mode: scale\n", "m.yaml", kPgm, "m.pgm");
  EXPECT_GT(scale.at(1, 1), 0);  // mid grey: between free and occupied
  EXPECT_LT(scale.at(1, 1), 100);
  const Grid raw = parseMapFile(kYaml + "mode: raw\n", "m.yaml", kPgm, "m.pgm");
  EXPECT_EQ(raw.at(1, 0), 0);
  const Grid ascii = parseMapFile(kYaml, "m.yaml", "P2\n3 2\n255\n0 128 255\n255 0 64\n", "m.pgm");
  EXPECT_EQ(ascii.cells, n.cells);
}

TEST(MapFile, SixteenBitImagesAndCommentsInTheHeader) {
  // maxval 65535: two bytes a pixel, most significant first; comments between the numbers.
  const std::string pgm = std::string("P5\n3 # width\n2\n# maxval next\n65535\n") +
                          std::string("\x00\x00\x80\x00\xff\xff\xff\xff\x00\x00\x40\x00", 12);
  EXPECT_EQ(parseMapFile(kYaml, "m.yaml", pgm, "m.pgm").cells, parseMapFile(kYaml, "m.yaml", kPgm, "m.pgm").cells);
}

TEST(MapFile, BadFilesAreRefusedWithOneLineSayingWhy) {
  EXPECT_NE(error(kYaml, "P2\n3 2\n255\n0 128 abc\n255 0 64\n").find("pixel 2 is 'abc'"), std::string::npos);
  EXPECT_NE(error(kYaml, "P2\n3 2\n255\n0 128 300\n255 0 64\n").find("not 0 to maxval"), std::string::npos);
  EXPECT_NE(error(kYaml + "mode: [a]\n").find("mode: expected a string"), std::string::npos);
  EXPECT_NE(
      error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.5\noccupied_thresh: 0.5\nmode: scale\n")
          .find("free_thresh must be below"),
      std::string::npos);
  EXPECT_NE(error("resolution: 0.05\norigin: [0, 0, 0]\n").find("m.yaml: missing key"), std::string::npos);
  EXPECT_NE(error(kYaml, "P6\n3 2\n255\n").find("not a PGM"), std::string::npos);
  EXPECT_NE(error(kYaml, "P5\n3 2\n255\n\x01").find("truncated"), std::string::npos);
  EXPECT_NE(error("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n").find("resolution must be > 0"),
            std::string::npos);
  EXPECT_NE(error("image: m.pgm\nresolution: 0.05\norigin: [0, 0]\n").find("origin"), std::string::npos);
  EXPECT_NE(error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\n").find("yaw"), std::string::npos);
  EXPECT_NE(error(kYaml + "mode: fancy\n").find("mode"), std::string::npos);
  EXPECT_NE(error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.9\n").find("free_thresh"),
            std::string::npos);
  EXPECT_NE(error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 2\n").find("negate"), std::string::npos);
}

TEST(MapFile, LoadsTheImageBesideTheYaml) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "/m.pgm", std::ios::binary) << kPgm;
  std::ofstream(dir + "/m.yaml") << kYaml;
  EXPECT_EQ(loadMapFile(dir + "/m.yaml").cells, parseMapFile(kYaml, "m.yaml", kPgm, "m.pgm").cells);
  std::ofstream(dir + "/n.yaml") << "image: nowhere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  try {
    loadMapFile(dir + "/n.yaml");
    ADD_FAILURE() << "a missing image loaded";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("image: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace assignment1::sim
