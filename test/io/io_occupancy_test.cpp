// Occupancy maps in the ROS map_server format: the PGM reader (P5 and P2), the
// YAML, and the interpretation of pixels exactly as nav2_map_server does it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "temp_dir.hpp"

namespace laneplan::io {
namespace {

namespace fs = std::filesystem;

const std::string kPgm = "maps/occ.pgm";
const std::string kYaml = "maps/occ.yaml";

std::string p5(int width, int height, int maxval, const std::vector<std::uint8_t>& pixels) {
  std::string out = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n" +
                    std::to_string(maxval) + "\n";
  out.append(pixels.begin(), pixels.end());
  return out;
}

// parse_pgm must refuse bytes with a MapError naming the file and the problem.
void expect_pgm_error(const std::string& bytes, const std::string& fragment) {
  try {
    parse_pgm(bytes, kPgm);
    ADD_FAILURE() << "accepted bad PGM, expected: " << fragment;
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), kPgm);
    EXPECT_EQ(e.feature_index(), -1);
    EXPECT_EQ(std::string(e.what()).rfind(kPgm + ": ", 0), 0u) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

void expect_yaml_error(const std::string& text, const std::string& fragment) {
  try {
    parse_occupancy_yaml(text, kYaml);
    ADD_FAILURE() << "accepted bad YAML, expected: " << fragment;
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), kYaml);
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

// --- PGM -----------------------------------------------------------------------

TEST(IoOccupancy, ReadsBinaryPgm) {
  const PgmImage image = parse_pgm(p5(3, 2, 255, {0, 1, 2, 253, 254, 255}), kPgm);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.maxval, 255);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{0, 1, 2, 253, 254, 255}));
}

TEST(IoOccupancy, BinaryRasterStartsAfterOneWhitespaceByte) {
  // The first pixel is a newline (10) and the second a space (32): pixel data,
  // not header whitespace.
  const PgmImage image = parse_pgm(std::string("P5 2 1 255\n\n "), kPgm);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{10, 32}));
}

TEST(IoOccupancy, ReadsHeaderCommentsAndOddWhitespace) {
  const std::string bytes =
      "P5\n# made by hand\n2\t# width\r\n1\f255# comment before the raster\n" +
      std::string("\x07\x08");
  const PgmImage image = parse_pgm(bytes, kPgm);
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 1);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{7, 8}));
}

TEST(IoOccupancy, ReadsAsciiPgm) {
  const PgmImage image = parse_pgm("P2\n# plain\n3 2\n15\n0 5 10\n# row 2\n15\t1 2\n\n", kPgm);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.maxval, 15);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{0, 5, 10, 15, 1, 2}));
}

TEST(IoOccupancy, RefusesOtherFormats) {
  expect_pgm_error("", "not a PGM image");
  expect_pgm_error("GIF89a", "not a PGM image");
  expect_pgm_error("P6\n1 1\n255\n\1\2\3", "P6 (PPM colour) images are not supported");
  expect_pgm_error("P4\n8 1\n\1", "P4 (PBM bitmap) images are not supported");
  expect_pgm_error("\x89PNG\r\n\x1a\n", "PNG images are not supported");
  expect_pgm_error("P52 1 255\n\1\2", "must be followed by whitespace");
}

TEST(IoOccupancy, RefusesTruncatedHeader) {
  expect_pgm_error("P5\n3 2", "truncated header: maxval is missing");
  expect_pgm_error("P5\n3 2\n255", "truncated header: no pixel data after maxval");
  expect_pgm_error("P5 3 2 255# to the end", "comment after maxval runs to the end");
}

TEST(IoOccupancy, RefusesGarbageInHeader) {
  expect_pgm_error("P5\n3 x2\n255\n", "height must be a decimal number, found 'x'");
  expect_pgm_error("P5\n3 -2\n255\n", "height must be a decimal number, found '-'");
  expect_pgm_error("P5\n3.5 2\n255\n", "width is followed by '.' instead of whitespace");
}

TEST(IoOccupancy, RefusesTruncatedBinaryData) {
  expect_pgm_error(p5(3, 2, 255, {1, 2, 3, 4, 5}),
                   "truncated pixel data: expected 6 bytes for 3 x 2, found 5");
}

TEST(IoOccupancy, RefusesExtraBinaryData) {
  expect_pgm_error(p5(3, 2, 255, {1, 2, 3, 4, 5, 6, 7, 8}),
                   "2 bytes of extra data after the 6 bytes of pixel data");
  expect_pgm_error(p5(3, 2, 255, {1, 2, 3, 4, 5, 6, '\n', 7}),
                   "2 bytes of extra data after the 6 bytes of pixel data");
}

// A trailing newline (common in writers) is not extra data.
TEST(IoOccupancy, AcceptsTrailingNewlineAfterBinaryRaster) {
  const PgmImage img = parse_pgm(p5(3, 2, 255, {1, 2, 3, 4, 5, 6, '\n'}), "t.pgm");
  EXPECT_EQ(img.pixels.size(), 6u);
  EXPECT_EQ(img.pixels[5], 6);
}

TEST(IoOccupancy, RefusesTruncatedAsciiData) {
  expect_pgm_error("P2 2 2 255 1 2 3   ", "truncated pixel data: found 3 of 4 values");
  // Too short to hold the values at all: refused before the raster is allocated.
  expect_pgm_error("P2 2 2 255 1 2 3",
                   "truncated pixel data: 4 values for 2 x 2 need at least 7 bytes, found 6");
  expect_pgm_error("P2 16384 16384 255 1 2 3", "268435456 values for 16384 x 16384");
}

TEST(IoOccupancy, RefusesExtraAsciiData) {
  expect_pgm_error("P2 2 1 255 1 2 3", "extra data after the 2 pixel values");
  expect_pgm_error("P2 2 1 255 1 2 x", "extra data after the 2 pixel values");
  expect_pgm_error("P2 2 1 255 1 2x", "pixel value at column 1, row 0 is followed by 'x'");
}

TEST(IoOccupancy, RefusesPixelAboveMaxval) {
  expect_pgm_error(p5(2, 2, 100, {0, 100, 101, 0}),
                   "pixel value 101 at column 0, row 1 is above maxval 100");
  expect_pgm_error("P2 2 1 9 3 10", "pixel value 10 at column 1, row 0 is above maxval 9");
}

TEST(IoOccupancy, RefusesSixteenBitImagesClearly) {
  expect_pgm_error("P5 1 1 65535\n\1\2",
                   "16-bit PGM (maxval 65535) is not supported; only 8-bit images");
}

TEST(IoOccupancy, RefusesInvalidMaxval) {
  expect_pgm_error("P5 1 1 0\n\1", "maxval 0 is invalid");
  expect_pgm_error("P5 1 1 70000\n\1", "maxval 70000 is invalid");
}

TEST(IoOccupancy, RefusesEmptyImage) {
  expect_pgm_error("P5 0 5 255\n", "image size 0 x 5 is empty");
}

TEST(IoOccupancy, RefusesAbsurdSizesWithoutAllocating) {
  expect_pgm_error("P5 20000 20000 255\n", "image size 20000 x 20000 is absurd");
  expect_pgm_error("P5 16384 16384 255\n\1", "expected 268435456 bytes for 16384 x 16384, found 1");
  // 2^32 x 2^32 would overflow 64-bit products of unchecked header numbers.
  expect_pgm_error("P5 4294967296 4294967296 255\n", "width is absurdly large");
  expect_pgm_error("P2 99999999999999999999999 1 255\n", "width is absurdly large");
}

// --- map_server YAML -------------------------------------------------------------

TEST(IoOccupancy, ReadsMapServerYaml) {
  const OccupancyYaml y = parse_occupancy_yaml(
      "image: garage.pgm\nmode: scale\nresolution: 0.05\norigin: [-1.5, 2.25, 0.0]\n"
      "negate: 1\noccupied_thresh: 0.7\nfree_thresh: 0.2\n",
      kYaml);
  EXPECT_EQ(y.image, "garage.pgm");
  EXPECT_EQ(y.mode, OccupancyYaml::Mode::kScale);
  EXPECT_EQ(y.resolution, 0.05);
  EXPECT_EQ(y.origin_x, -1.5);
  EXPECT_EQ(y.origin_y, 2.25);
  EXPECT_EQ(y.origin_yaw, 0.0);
  EXPECT_TRUE(y.negate);
  EXPECT_EQ(y.occupied_thresh, 0.7);
  EXPECT_EQ(y.free_thresh, 0.2);
}

TEST(IoOccupancy, YamlDefaultsAreMapServers) {
  const OccupancyYaml y =
      parse_occupancy_yaml("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\n", kYaml);
  EXPECT_EQ(y.mode, OccupancyYaml::Mode::kTrinary);
  EXPECT_FALSE(y.negate);
  EXPECT_EQ(y.occupied_thresh, 0.65);
  EXPECT_EQ(y.free_thresh, 0.196);
  for (const char* negate : {"true", "false", "0"}) {
    const OccupancyYaml n = parse_occupancy_yaml(
        std::string("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: ") + negate, kYaml);
    EXPECT_EQ(n.negate, std::string(negate) == "true") << negate;
  }
}

TEST(IoOccupancy, RefusesRotatedOrigin) {
  expect_yaml_error("image: a.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n",
                    "origin yaw 0.5 is not supported, only 0");
}

TEST(IoOccupancy, RefusesMissingKeys) {
  expect_yaml_error("resolution: 1\norigin: [0, 0, 0]\n", "missing required key image");
  expect_yaml_error("image: a.pgm\norigin: [0, 0, 0]\n", "missing required key resolution");
  expect_yaml_error("image: a.pgm\nresolution: 1\n", "missing required key origin");
}

TEST(IoOccupancy, RefusesBadResolution) {
  expect_yaml_error("image: a.pgm\nresolution: 0\norigin: [0, 0, 0]\n",
                    "line 2: resolution 0 must be positive");
  expect_yaml_error("image: a.pgm\nresolution: fine\norigin: [0, 0, 0]\n",
                    "resolution must be a finite number, got \"fine\"");
}

TEST(IoOccupancy, RefusesBadOrigin) {
  expect_yaml_error("image: a.pgm\nresolution: 1\norigin: [0, 0]\n",
                    "origin must be a list [x, y, yaw]");
  expect_yaml_error("image: a.pgm\nresolution: 1\norigin: [0, .inf, 0]\n",
                    "origin y must be a finite number");
  expect_yaml_error("image: a.pgm\nresolution: 1\norigin: [3e7, 0, 0]\n", "is absurd");
}

TEST(IoOccupancy, RefusesBadNegate) {
  expect_yaml_error("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 2\n",
                    "negate must be 0, 1, true or false, got \"2\"");
}

TEST(IoOccupancy, RefusesBadThresholds) {
  const std::string base = "image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\n";
  expect_yaml_error(base + "occupied_thresh: 1.5\n", "occupied_thresh 1.5 is out of range [0, 1]");
  expect_yaml_error(base + "free_thresh: -0.1\n", "free_thresh -0.1 is out of range [0, 1]");
  expect_yaml_error(base + "free_thresh: 0.7\noccupied_thresh: 0.6\n",
                    "free_thresh 0.7 must be smaller than occupied_thresh 0.6");
}

TEST(IoOccupancy, RefusesUnknownMode) {
  expect_yaml_error("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: fancy\n",
                    "line 4: mode must be trinary, scale or raw, got \"fancy\"");
}

TEST(IoOccupancy, RefusesYamlSyntaxErrors) {
  expect_yaml_error("image: [a.pgm\nresolution: 1\n", "YAML syntax error at line");
  expect_yaml_error("- a\n- b\n", "must be a mapping");
}

// --- map_server interpretation ----------------------------------------------------

OccupancyYaml yaml(OccupancyYaml::Mode mode = OccupancyYaml::Mode::kTrinary, bool negate = false) {
  OccupancyYaml y;
  y.image = "x.pgm";
  y.resolution = 0.05;
  y.mode = mode;
  y.negate = negate;
  return y;
}

PgmImage row(std::vector<std::uint8_t> pixels, int maxval = 255) {
  PgmImage image;
  image.width = static_cast<int>(pixels.size());
  image.height = 1;
  image.maxval = maxval;
  image.pixels = std::move(pixels);
  return image;
}

std::vector<std::int8_t> cells(const PgmImage& image, const OccupancyYaml& y) {
  return occupancy_from_image(image, y, kYaml).cells;
}

TEST(IoOccupancy, TrinaryIsMapServers) {
  // occ = 1 - value/255: 0 -> 1 (occupied), 254 -> 0.004 (free), 205 -> 0.196078
  // (just above free_thresh 0.196: unknown), 89 -> 0.651 (occupied), 90 -> 0.647.
  EXPECT_EQ(cells(row({0, 254, 255, 205, 89, 90}), yaml()),
            (std::vector<std::int8_t>{100, 0, 0, -1, 100, -1}));
}

TEST(IoOccupancy, NegateSwapsBlackAndWhite) {
  EXPECT_EQ(cells(row({0, 254, 255, 50, 166, 165}), yaml(OccupancyYaml::Mode::kTrinary, true)),
            (std::vector<std::int8_t>{0, 100, 100, -1, 100, -1}));
}

TEST(IoOccupancy, ThresholdsAreStrict) {
  // maxval 4 makes occ exactly 1, 0.75, 0.5, 0.25, 0: a value equal to a
  // threshold is neither occupied nor free.
  OccupancyYaml y = yaml();
  y.occupied_thresh = 0.75;
  y.free_thresh = 0.25;
  EXPECT_EQ(cells(row({0, 1, 2, 3, 4}, 4), y), (std::vector<std::int8_t>{100, -1, -1, -1, 0}));
}

TEST(IoOccupancy, ScaleInterpolatesBetweenThresholds) {
  // 128: occ = 127/255 = 0.49804; (0.49804 - 0.196) / (0.65 - 0.196) * 100 = 66.53 -> 67.
  // 200: occ = 0.21569 -> 4.34 -> 4.  90: occ = 0.64706 -> 99.35 -> 99.
  EXPECT_EQ(cells(row({0, 128, 200, 90, 254}), yaml(OccupancyYaml::Mode::kScale)),
            (std::vector<std::int8_t>{100, 67, 4, 99, 0}));
}

TEST(IoOccupancy, ScaleWithNegate) {
  // negate: occ = value/255; 127 -> 0.49804 -> 67.
  EXPECT_EQ(cells(row({255, 127, 0}), yaml(OccupancyYaml::Mode::kScale, true)),
            (std::vector<std::int8_t>{100, 67, 0}));
}

TEST(IoOccupancy, RawKeepsValuesUpToHundred) {
  EXPECT_EQ(cells(row({0, 1, 50, 100, 101, 255}), yaml(OccupancyYaml::Mode::kRaw)),
            (std::vector<std::int8_t>{0, 1, 50, 100, -1, -1}));
  // map_server ignores negate in raw mode.
  EXPECT_EQ(cells(row({0, 50, 200}), yaml(OccupancyYaml::Mode::kRaw, true)),
            (std::vector<std::int8_t>{0, 50, -1}));
}

TEST(IoOccupancy, RawScalesOtherMaxvalsTo255) {
  // map_server sees a maxval-100 image on the 0..255 scale: 20 -> round(51) = 51,
  // 39 -> round(99.45) = 99, 40 -> 102 (unknown).
  EXPECT_EQ(cells(row({0, 20, 39, 40}, 100), yaml(OccupancyYaml::Mode::kRaw)),
            (std::vector<std::int8_t>{0, 51, 99, -1}));
}

TEST(IoOccupancy, TopImageRowBecomesTopGridRow) {
  // Image lines, top first:     Grid rows, top (row 2) first:
  //   line 0:   0 254             row 2: 100   0
  //   line 1: 254 205             row 1:   0  -1
  //   line 2:   0   0             row 0: 100 100
  PgmImage image;
  image.width = 2;
  image.height = 3;
  image.pixels = {0, 254, 254, 205, 0, 0};
  const OccupancyYaml y = yaml();
  const OccupancyData grid = occupancy_from_image(image, y, kYaml);
  EXPECT_EQ(grid.frame.width, 2);
  EXPECT_EQ(grid.frame.height, 3);
  EXPECT_EQ(grid.at(0, 2), 100);
  EXPECT_EQ(grid.at(1, 2), 0);
  EXPECT_EQ(grid.at(0, 1), 0);
  EXPECT_EQ(grid.at(1, 1), -1);
  EXPECT_EQ(grid.at(0, 0), 100);
  EXPECT_EQ(grid.at(1, 0), 100);
  EXPECT_EQ(grid.file, kYaml);
}

TEST(IoOccupancy, RefusesImageThatDoesNotMatchItsSize) {
  PgmImage image = row({1, 2, 3});
  image.width = 4;
  EXPECT_THROW(occupancy_from_image(image, yaml(), kYaml), MapError);
}

// --- files --------------------------------------------------------------------------

using test::TempDir;

TEST(IoOccupancy, LoadsImageRelativeToYamlFolder) {
  const TempDir dir;
  dir.write("maps/img/occ.pgm", p5(2, 1, 255, {0, 254}));
  const std::string yaml_path =
      dir.write("maps/occ.yaml", "image: img/occ.pgm\nresolution: 0.1\norigin: [1, 2, 0]\n");
  const OccupancyData grid = load_occupancy(yaml_path);
  EXPECT_EQ(grid.file, yaml_path);
  EXPECT_EQ(fs::path(grid.image_file), fs::path(dir.path("maps/img/occ.pgm")));
  EXPECT_EQ(grid.frame.resolution, 0.1);
  EXPECT_EQ(grid.frame.origin, (Point2{1, 2}));
  EXPECT_EQ(grid.cells, (std::vector<std::int8_t>{100, 0}));
}

TEST(IoOccupancy, MissingImageNamesTheImage) {
  const TempDir dir;
  const std::string yaml_path =
      dir.write("occ.yaml", "image: nowhere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  try {
    load_occupancy(yaml_path);
    FAIL() << "loaded a map without its image";
  } catch (const MapError& e) {
    EXPECT_EQ(fs::path(e.file()), fs::path(dir.path("nowhere.pgm")));
    EXPECT_NE(e.message().find("cannot read file"), std::string::npos) << e.what();
  }
}

TEST(IoOccupancy, BadImageNamesTheImage) {
  const TempDir dir;
  dir.write("occ.pgm", p5(2, 2, 255, {1, 2, 3}));
  const std::string yaml_path =
      dir.write("occ.yaml", "image: occ.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  try {
    load_occupancy(yaml_path);
    FAIL() << "loaded a truncated image";
  } catch (const MapError& e) {
    EXPECT_EQ(fs::path(e.file()), fs::path(dir.path("occ.pgm")));
    EXPECT_NE(e.message().find("truncated pixel data"), std::string::npos) << e.what();
  }
}

// --- the real Nav2 maps --------------------------------------------------------------

// Nav2's sample maps (Apache-2.0) are not part of this repository: the tests look
// for them in $LANEPLAN_NAV2_MAPS, else in shared/data/nav2 beside the source
// folder, and skip, saying where they looked, when they are absent.
fs::path nav2_dir() {
  if (const char* env = std::getenv("LANEPLAN_NAV2_MAPS")) return env;
  return fs::path(LANEPLAN_SOURCE_DIR).parent_path() / "shared" / "data" / "nav2";
}
const fs::path kNav2 = nav2_dir();

std::array<int, 3> histogram(const OccupancyData& grid) {  // free, occupied, unknown
  std::array<int, 3> counts{0, 0, 0};
  for (const std::int8_t c : grid.cells) ++counts[c == 0 ? 0 : c == 100 ? 1 : 2];
  return counts;
}

TEST(IoOccupancy, LoadsNav2Depot) {
  if (!fs::exists(kNav2 / "depot.yaml"))
    GTEST_SKIP() << "Nav2 sample maps not found in " << kNav2 << " (set LANEPLAN_NAV2_MAPS)";
  const OccupancyData grid = load_occupancy((kNav2 / "depot.yaml").string());
  EXPECT_EQ(grid.frame.width, 604);
  EXPECT_EQ(grid.frame.height, 307);
  EXPECT_EQ(grid.frame.resolution, 0.05);
  EXPECT_EQ(grid.frame.origin, (Point2{0.0, 0.0}));
  ASSERT_EQ(grid.cells.size(), 604u * 307u);
  // free_thresh 0.25 makes the grey 205 (occ 0.196) free; 0 is a wall.
  EXPECT_EQ(histogram(grid), (std::array<int, 3>{179481, 5947, 0}));
  EXPECT_EQ(grid.at(157, 306), 100);  // image pixel (157, 0): the first black one
  EXPECT_EQ(grid.at(156, 306), 0);
  EXPECT_EQ(grid.at(302, 153), 0);  // image pixel (302, 153) = 254
}

TEST(IoOccupancy, LoadsNav2Warehouse) {
  if (!fs::exists(kNav2 / "warehouse.yaml"))
    GTEST_SKIP() << "Nav2 sample maps not found in " << kNav2 << " (set LANEPLAN_NAV2_MAPS)";
  const OccupancyData grid = load_occupancy((kNav2 / "warehouse.yaml").string());
  EXPECT_EQ(grid.frame.width, 1006);
  EXPECT_EQ(grid.frame.height, 1674);
  EXPECT_EQ(grid.frame.resolution, 0.03);
  EXPECT_EQ(grid.frame.origin, (Point2{-15.1, -25.0}));
  // free_thresh 0.1 leaves 205 unknown.
  EXPECT_EQ(histogram(grid), (std::array<int, 3>{1422292, 30951, 230801}));
  EXPECT_EQ(grid.at(0, 1673), -1);   // image pixel (0, 0) = 205
  EXPECT_EQ(grid.at(9, 1673), 100);  // image pixel (9, 0) = 0
  EXPECT_EQ(grid.at(10, 1673), 0);   // image pixel (10, 0) = 254
  EXPECT_EQ(grid.at(0, 0), -1);      // last image line
}

}  // namespace
}  // namespace laneplan::io
