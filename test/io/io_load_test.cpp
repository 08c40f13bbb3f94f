// Whole-map loading (manifest -> semantic -> occupancy), the geometry checks run
// on load, and the diagnostic format shared by every loader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "io/geometry_check.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "temp_dir.hpp"
#include "test_text.hpp"

namespace laneplan::io {
namespace {

using test::all_text;
using test::same_file;

namespace fs = std::filesystem;

using test::TempDir;

std::string collection(const std::string& features) {
  return R"({"type": "FeatureCollection", "features": [)" + features + "]}";
}

std::string polygon_feature(const std::string& kind, const std::string& id,
                            const std::string& rings) {
  return R"({"type": "Feature", "properties": {"kind": ")" + kind + R"(", "id": ")" + id +
         R"("}, "geometry": {"type": "Polygon", "coordinates": )" + rings + "}}";
}

std::string lane_feature(const std::string& id, const std::string& points) {
  return R"({"type": "Feature", "properties": {"kind": "lane", "id": ")" + id +
         R"("}, "geometry": {"type": "LineString", "coordinates": )" + points + "}}";
}

// A 10 m x 4 m passage with a lane each way:
//   (0,4) +-----------------+ (10,4)
//         |  <---- L2 ----  |
//         |  ---- L1 ---->  |
//   (0,0) +-----------------+ (10,0)
const std::string kGoodSemantic =
    collection(polygon_feature("passage", "P1", "[[[0,0],[10,0],[10,4],[0,4],[0,0]]]") + ", " +
               lane_feature("L1", "[[0,1],[10,1]]") + ", " + lane_feature("L2", "[[10,3],[0,3]]"));

const std::string kGoodManifest =
    "laneplan_map: 1\nname: tiny\nsemantic: tiny.geojson\noccupancy: grid/tiny.yaml\n"
    "parameters:\n  robot_radius: 0.2\n";

// Writes a complete good map into dir/maps/ and returns the manifest path.
std::string write_good_map(const TempDir& dir) {
  dir.write("maps/tiny.geojson", kGoodSemantic);
  dir.write("maps/grid/tiny.yaml", "image: tiny.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n");
  dir.write("maps/grid/tiny.pgm", std::string("P5 2 1 255\n") + '\0' + '\xfe');
  return dir.write("maps/tiny.yaml", kGoodManifest);
}

TEST(IoLoad, LoadsACompleteMap) {
  const TempDir dir;
  const std::string manifest = write_good_map(dir);
  const MapData data = load_map(manifest);
  EXPECT_EQ(data.name, "tiny");
  EXPECT_EQ(data.manifest_file, manifest);
  EXPECT_TRUE(same_file(data.semantic_file, dir.path("maps/tiny.geojson"))) << data.semantic_file;
  EXPECT_EQ(data.parameters.robot_radius, 0.2);
  ASSERT_EQ(data.areas.size(), 1u);
  EXPECT_EQ(data.areas[0].id, "P1");
  ASSERT_EQ(data.lanes.size(), 2u);
  ASSERT_TRUE(data.occupancy.has_value());
  EXPECT_TRUE(same_file(data.occupancy->file, dir.path("maps/grid/tiny.yaml")));
  EXPECT_TRUE(same_file(data.occupancy->image_file, dir.path("maps/grid/tiny.pgm")));
  EXPECT_EQ(data.occupancy->cells, (std::vector<std::int8_t>{100, 0}));
}

TEST(IoLoad, OccupancyIsOptional) {
  const TempDir dir;
  dir.write("m/tiny.geojson", kGoodSemantic);
  const MapData data =
      load_map(dir.write("m/tiny.yaml", "laneplan_map: 1\nsemantic: tiny.geojson\n"));
  EXPECT_FALSE(data.occupancy.has_value());
  EXPECT_EQ(data.lanes.size(), 2u);
}

TEST(IoLoad, AbsoluteSemanticPathIsKept) {
  const TempDir dir;
  const std::string semantic = dir.write("elsewhere/s.geojson", kGoodSemantic);
  const MapData data =
      load_map(dir.write("m/tiny.yaml", "laneplan_map: 1\nsemantic: " + semantic + "\n"));
  EXPECT_TRUE(same_file(data.semantic_file, semantic));
}

// load_map must refuse the map with a MapError whose file and text match.
void expect_load_error(const std::string& manifest, const std::string& file, long index,
                       const std::string& fragment) {
  try {
    load_map(manifest);
    ADD_FAILURE() << "loaded a bad map, expected: " << fragment;
  } catch (const MapError& e) {
    EXPECT_TRUE(same_file(e.file(), file)) << e.what();
    EXPECT_EQ(e.feature_index(), index) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

TEST(IoLoad, MissingManifestIsAnErrorNamingIt) {
  const TempDir dir;
  const std::string manifest = dir.path("none.yaml");
  expect_load_error(manifest, manifest, -1, "cannot read file: No such file or directory");
}

TEST(IoLoad, DirectoryIsNotAFile) {
  const TempDir dir;
  fs::create_directories(dir.path("d.yaml"));
  expect_load_error(dir.path("d.yaml"), dir.path("d.yaml"), -1, "it is a directory");
}

TEST(IoLoad, MissingSemanticFileIsAnErrorNamingIt) {
  const TempDir dir;
  const std::string manifest =
      dir.write("m/map.yaml", "laneplan_map: 1\nsemantic: sub/missing.geojson\n");
  expect_load_error(manifest, dir.path("m/sub/missing.geojson"), -1, "cannot read file");
}

TEST(IoLoad, MissingOccupancyFileIsAnErrorNamingIt) {
  const TempDir dir;
  dir.write("m/tiny.geojson", kGoodSemantic);
  const std::string manifest =
      dir.write("m/map.yaml", "laneplan_map: 1\nsemantic: tiny.geojson\noccupancy: nope.yaml\n");
  expect_load_error(manifest, dir.path("m/nope.yaml"), -1, "cannot read file");
}

TEST(IoLoad, BadOccupancyImageIsAnErrorNamingTheImage) {
  const TempDir dir;
  const std::string manifest = write_good_map(dir);
  dir.write("maps/grid/tiny.pgm", "P5 2 1 255\n\x01");
  expect_load_error(manifest, dir.path("maps/grid/tiny.pgm"), -1, "truncated pixel data");
}

TEST(IoLoad, BadFeatureIsAnErrorNamingTheFeature) {
  const TempDir dir;
  const std::string semantic =
      dir.write("m/s.geojson", collection(lane_feature("L1", "[[0,0],[1,0]]") + ", " +
                                          lane_feature("L9", "[[0,0],[3e7,0]]")));
  const std::string manifest = dir.write("m/map.yaml", "laneplan_map: 1\nsemantic: s.geojson\n");
  expect_load_error(manifest, semantic, 1, "is absurd");
  try {
    load_map(manifest);
  } catch (const MapError& e) {
    EXPECT_EQ(e.feature_id(), "L9");
    EXPECT_NE(std::string(e.what()).find("feature 1 (id \"L9\")"), std::string::npos) << e.what();
  }
}

TEST(IoLoad, ReadMapCollectsProblemsOfEveryFile) {
  const TempDir dir;
  const std::string manifest = write_good_map(dir);
  dir.write("maps/tiny.yaml",
            "laneplan_map: 1\nsemantic: tiny.geojson\noccupancy: grid/tiny.yaml\nwho: me\n"
            "parameters:\n  robot_radius: 99\n");
  dir.write("maps/tiny.geojson", collection(lane_feature("L1", "[[0,0]]")));
  dir.write("maps/grid/tiny.yaml", "image: tiny.pgm\nresolution: 0.5\norigin: [0, 0, 1]\n");
  MapData data;
  const Diagnostics diagnostics = read_map(manifest, data);
  ASSERT_EQ(diagnostics.size(), 4u) << all_text(diagnostics);
  EXPECT_EQ(diagnostics[0].severity, Severity::kWarning);  // who: me
  EXPECT_NE(diagnostics[1].message.find("robot_radius = 99"), std::string::npos);
  EXPECT_EQ(diagnostics[2].feature_index, 0);
  EXPECT_EQ(diagnostics[2].feature_id, "L1");
  EXPECT_TRUE(same_file(diagnostics[3].file, dir.path("maps/grid/tiny.yaml")));
  EXPECT_NE(diagnostics[3].message.find("origin yaw 1 is not supported"), std::string::npos);
  EXPECT_TRUE(has_errors(diagnostics));
}

TEST(IoLoad, ManifestWithoutSemanticStopsThere) {
  const TempDir dir;
  MapData data;
  const Diagnostics diagnostics = read_map(dir.write("m.yaml", "laneplan_map: 1\n"), data);
  ASSERT_EQ(diagnostics.size(), 1u) << all_text(diagnostics);
  EXPECT_NE(diagnostics[0].message.find("missing required key semantic"), std::string::npos);
}

// --- geometry checks on load -----------------------------------------------------

Diagnostics read_semantic_map(const TempDir& dir, const std::string& semantic) {
  dir.write("g/s.geojson", semantic);
  MapData data;
  return read_map(dir.write("g/map.yaml", "laneplan_map: 1\nsemantic: s.geojson\n"), data);
}

void expect_single(const Diagnostics& diagnostics, Severity severity, long index,
                   const std::string& id, const std::string& fragment) {
  ASSERT_EQ(diagnostics.size(), 1u) << all_text(diagnostics);
  EXPECT_EQ(diagnostics[0].severity, severity);
  EXPECT_EQ(diagnostics[0].feature_index, index);
  EXPECT_EQ(diagnostics[0].feature_id, id);
  EXPECT_EQ(fs::path(diagnostics[0].file).filename(), "s.geojson");
  EXPECT_NE(diagnostics[0].message.find(fragment), std::string::npos) << all_text(diagnostics);
}

TEST(IoLoad, SelfCrossingPolygonIsAnError) {
  // A bow tie:  (0,2) +   + (2,2)
  //                   | X |
  //             (0,0) +   + (2,0)
  const TempDir dir;
  expect_single(
      read_semantic_map(
          dir, collection(polygon_feature("passage", "bow", "[[[0,0],[2,2],[2,0],[0,2]]]"))),
      Severity::kError, 0, "bow",
      "outer ring is not simple (it touches or crosses itself, or repeats a vertex): edge 0 "
      "(0, 0)-(2, 2) meets edge 2 (2, 0)-(0, 2)");
}

TEST(IoLoad, RingTouchingItselfIsAnError) {
  // Two squares sharing the vertex (1,1): a figure eight.
  const TempDir dir;
  expect_single(read_semantic_map(dir, collection(polygon_feature(
                                           "obstacle", "eight",
                                           "[[[0,0],[1,0],[1,1],[2,1],[2,2],[1,2],[1,1],[0,1]]]"))),
                Severity::kError, 0, "eight", "outer ring is not simple");
}

TEST(IoLoad, SpikeFoldingBackIsAnError) {
  // (0,0) -> (4,0) -> (4,4) -> (4,2): the last edge runs back along the one before.
  const TempDir dir;
  expect_single(read_semantic_map(dir, collection(polygon_feature("parking", "spike",
                                                                  "[[[0,0],[4,0],[4,4],[4,2]]]"))),
                Severity::kError, 0, "spike", "is not simple");
}

TEST(IoLoad, NonSimpleHoleIsAnError) {
  const TempDir dir;
  expect_single(
      read_semantic_map(
          dir, collection(polygon_feature(
                   "passage", "P", "[[[0,0],[9,0],[9,9],[0,9]], [[1,1],[3,3],[3,1],[1,3]]]"))),
      Severity::kError, 0, "P", "hole 0 is not simple");
}

TEST(IoLoad, HoleOutsideItsPolygonIsAnError) {
  const TempDir dir;
  expect_single(read_semantic_map(dir, collection(polygon_feature(
                                           "passage", "P",
                                           "[[[0,0],[9,0],[9,9],[0,9]], [[8,8],[12,8],[12,12]]]"))),
                Severity::kError, 0, "P",
                "hole 0 is not inside the outer ring: vertex (12, 8) lies outside it");
}

TEST(IoLoad, HoleTouchingTheOuterRingIsAccepted) {
  const TempDir dir;
  const Diagnostics diagnostics = read_semantic_map(
      dir, collection(polygon_feature("passage", "P",
                                      "[[[0,0],[9,0],[9,9],[0,9]], [[0,4],[2,3],[2,5]]]")));
  EXPECT_TRUE(diagnostics.empty()) << all_text(diagnostics);
}

TEST(IoLoad, DuplicateIdWithinAKindIsAnError) {
  const TempDir dir;
  const std::string square = "[[[0,0],[1,0],[1,1],[0,1]]]";
  // The same id on a passage and an intersection is fine; twice on lanes is not.
  expect_single(read_semantic_map(dir, collection(polygon_feature("passage", "A", square) + ", " +
                                                  polygon_feature("intersection", "A", square) +
                                                  ", " + lane_feature("A", "[[0,0],[1,0]]") + ", " +
                                                  lane_feature("A", "[[1,0],[2,0]]"))),
                Severity::kError, 3, "A", "duplicate lane id \"A\" (also feature 2)");
}

TEST(IoLoad, NearDuplicateLaneVerticesAreAWarning) {
  const TempDir dir;
  const std::string manifest = dir.write("w/map.yaml", "laneplan_map: 1\nsemantic: s.geojson\n");
  dir.write("w/s.geojson", collection(lane_feature("L1", "[[0,0],[5,0],[5.0004,0],[9,0]]")));
  MapData data;
  const Diagnostics diagnostics = read_map(manifest, data);
  ASSERT_EQ(diagnostics.size(), 1u) << all_text(diagnostics);
  EXPECT_EQ(diagnostics[0].severity, Severity::kWarning);
  EXPECT_EQ(diagnostics[0].feature_id, "L1");
  EXPECT_NE(diagnostics[0].message.find("lane vertices 1 and 2 are 0.0004 m apart (< 1 mm)"),
            std::string::npos)
      << all_text(diagnostics);
  EXPECT_NO_THROW(load_map(manifest));  // warnings do not refuse a map
}

// --- geometry checks on data built in code --------------------------------------------

TEST(IoGeometry, ChecksDataBuiltInCode) {
  MapData data;
  data.semantic_file = "code";
  AreaData area;
  area.id = "A";
  area.feature_index = 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  area.polygons.push_back({{{0, 0}, {1, 0}, {1, nan}}, {}});
  area.polygons.push_back({{{0, 0}, {1, 0}, {1, 0}, {1, 1}}, {}});  // doubled vertex
  area.polygons.push_back({{{0, 0}, {1, 0}}, {}});
  data.areas.push_back(area);
  LaneData lane;
  lane.feature_index = 1;
  lane.points = {{2, 2}, {2, 2}};
  data.lanes.push_back(lane);
  Diagnostics diagnostics;
  detail::check_geometry(data, diagnostics);
  ASSERT_EQ(diagnostics.size(), 4u) << all_text(diagnostics);
  EXPECT_EQ(diagnostics[0].message, "polygon 0, outer ring has a coordinate that is not finite");
  EXPECT_NE(diagnostics[1].message.find("polygon 1, outer ring is not simple"), std::string::npos);
  EXPECT_EQ(diagnostics[2].message,
            "polygon 2, outer ring has 2 distinct vertices; a ring needs at least 3");
  EXPECT_EQ(diagnostics[3].message, "lane has fewer than 2 distinct vertices");
  EXPECT_EQ(diagnostics[3].file, "code");
}

// --- diagnostics ------------------------------------------------------------------

TEST(IoDiagnostic, FormatsFileFeatureSeverityAndMessage) {
  EXPECT_EQ((Diagnostic{Severity::kError, "a.geojson", 12, "L3", "bad"}).format(),
            "a.geojson:12(L3):error: bad");
  EXPECT_EQ((Diagnostic{Severity::kWarning, "a.geojson", 12, "", "meh"}).format(),
            "a.geojson:12:warning: meh");
  EXPECT_EQ((Diagnostic{Severity::kError, "m.yaml", -1, "", "no"}).format(), "m.yaml:-:error: no");
  EXPECT_EQ((Diagnostic{Severity::kError, "", -1, "", "x"}).format(), "<memory>:-:error: x");
}

TEST(IoDiagnostic, ThrowsTheFirstErrorOnly) {
  Diagnostics diagnostics = {{Severity::kWarning, "a", -1, "", "first warning"}};
  EXPECT_FALSE(has_errors(diagnostics));
  EXPECT_NO_THROW(throw_first_error(diagnostics));
  diagnostics.push_back({Severity::kError, "b.geojson", 4, "P1", "first error"});
  diagnostics.push_back({Severity::kError, "c", -1, "", "second error"});
  EXPECT_TRUE(has_errors(diagnostics));
  try {
    throw_first_error(diagnostics);
    FAIL() << "did not throw";
  } catch (const MapError& e) {
    EXPECT_EQ(e.file(), "b.geojson");
    EXPECT_EQ(e.feature_index(), 4);
    EXPECT_EQ(e.feature_id(), "P1");
    EXPECT_EQ(e.message(), "first error");
    EXPECT_STREQ(e.what(), "b.geojson: feature 4 (id \"P1\"): first error");
  }
}

}  // namespace
}  // namespace laneplan::io
