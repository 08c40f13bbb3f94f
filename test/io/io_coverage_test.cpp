// Checks of src/io/ that the fuzz corpora cannot reach because no file can get
// there: values built in code (the importers hand MapData to check_geometry; a
// caller may build an OccupancyYaml for occupancy_from_image), which the text
// parsers would have refused first. Found by ci/coverage (docs/testing.md).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "io/geometry_check.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "test_text.hpp"

namespace laneplan::io {
namespace {

using test::all_text;

// A lane with a NaN or an infinite vertex (an importer's projection gone wrong)
// is one error naming the lane; it is not also counted as "fewer than 2 distinct
// vertices" (NaN compares unequal to itself) nor checked for near-duplicates.
//   L1: (0,0) -> (NaN,1) -> (2,0)      L2: (0,0) -> (inf,0)      L3: (0,0) -> (5,0)
TEST(IoCoverage, LaneWithNonFiniteVertexBuiltInCodeIsOneError) {
  MapData data;
  data.semantic_file = "imported.osm";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  LaneData l1;
  l1.id = "L1";
  l1.feature_index = 0;
  l1.points = {{0, 0}, {nan, 1}, {2, 0}};
  LaneData l2;
  l2.id = "L2";
  l2.feature_index = 1;
  l2.points = {{0, 0}, {inf, 0}};
  LaneData l3;
  l3.id = "L3";
  l3.feature_index = 2;
  l3.points = {{0, 0}, {5, 0}};
  data.lanes = {l1, l2, l3};
  Diagnostics diagnostics;
  detail::check_geometry(data, diagnostics);
  ASSERT_EQ(diagnostics.size(), 2u) << all_text(diagnostics);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(diagnostics[i].severity, Severity::kError);
    EXPECT_EQ(diagnostics[i].file, "imported.osm");
    EXPECT_EQ(diagnostics[i].feature_index, static_cast<long>(i));
    EXPECT_EQ(diagnostics[i].feature_id, i == 0 ? "L1" : "L2");
    EXPECT_EQ(diagnostics[i].message, "lane has a coordinate that is not finite");
  }
}

OccupancyYaml good_yaml() {
  OccupancyYaml yaml;
  yaml.image = "code.pgm";
  yaml.resolution = 0.05;
  return yaml;
}

PgmImage two_pixels() {
  PgmImage image;
  image.width = 2;
  image.height = 1;
  image.maxval = 255;
  image.pixels = {0, 254};
  return image;
}

void expect_refused(const OccupancyYaml& yaml, const std::string& message) {
  try {
    occupancy_from_image(two_pixels(), yaml, "code.yaml");
    ADD_FAILURE() << "accepted, expected: " << message;
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), "code.yaml");
    EXPECT_EQ(e.message(), message);
  }
}

// occupancy_from_image checks an OccupancyYaml built in code as the YAML parser
// checks a file: scale mode divides by occupied_thresh - free_thresh, and a zero
// or NaN resolution, an absurd origin or a rotated grid would reach every
// consumer of the grid.
TEST(IoCoverage, OccupancyYamlBuiltInCodeIsCheckedLikeAFile) {
  ASSERT_NO_THROW(occupancy_from_image(two_pixels(), good_yaml(), "code.yaml"));
  OccupancyYaml yaml = good_yaml();
  yaml.resolution = 0.0;
  expect_refused(yaml, "resolution 0 must be a positive number (m/cell)");
  yaml.resolution = std::numeric_limits<double>::quiet_NaN();
  expect_refused(yaml, "resolution nan must be a positive number (m/cell)");
  yaml = good_yaml();
  yaml.origin_y = -3e7;
  expect_refused(yaml, "origin [0, -3e+07] is absurd (|c| > 2.1e7 m)");
  yaml = good_yaml();
  yaml.origin_yaw = 0.5;
  expect_refused(yaml, "origin yaw 0.5 is not supported, only 0");
  yaml = good_yaml();
  yaml.mode = OccupancyYaml::Mode::kScale;
  yaml.free_thresh = 0.65;  // == occupied_thresh: scale mode would divide by zero
  expect_refused(yaml, "free_thresh 0.65 must be smaller than occupied_thresh 0.65");
}

}  // namespace
}  // namespace laneplan::io
