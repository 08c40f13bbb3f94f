// Tests of whole-map validation: each network warning on a tiny hand-drawn map,
// and validate_map on files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/validate.hpp"
#include "test_maps.hpp"

namespace laneplan {
namespace {

using test::lane;

using io::Diagnostic;
using io::Diagnostics;
using io::Severity;

using test::area;
using test::rect;

// A one-way loop in a 20 m x 20 m passage. The polyline starts and ends at
// (10, 2) heading +x, so its last piece connects to its first (Eq. 2) and the
// five pieces form one strongly connected loop.
//
//  y 20 +----------------------+
//       |  (2,18) <---- (18,18)|
//       |    |             ^   |
//       |    v             |   |
//       |  (2,2) -> (10,2) -> (18,2)
//     0 +----------------------+
//       0                     20  x
MapData loop_map() {
  MapData d;
  d.name = "loop";
  d.semantic_file = "loop.geojson";
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 20)));
  d.lanes.push_back(lane("L", 1, {{10, 2}, {18, 2}, {18, 18}, {2, 18}, {2, 2}, {10, 2}}));
  return d;
}

std::vector<const Diagnostic*> matching(const Diagnostics& ds, const std::string& lane_or_area,
                                        const std::string& text) {
  std::vector<const Diagnostic*> out;
  for (const Diagnostic& d : ds) {
    if (d.message.find(lane_or_area) != std::string::npos &&
        d.message.find(text) != std::string::npos) {
      out.push_back(&d);
    }
  }
  return out;
}

std::string all(const Diagnostics& ds) {
  std::string out;
  for (const Diagnostic& d : ds)
    out += d.file + ":" + std::to_string(d.feature_index) + ": " + d.message + "\n";
  return out;
}

TEST(ValidateNetwork, CleanLoopHasNoWarning) {
  const auto map = Map::build(loop_map());
  ASSERT_EQ(map->lane_count(), 5u);
  const Diagnostics ds = network_diagnostics(*map);
  EXPECT_TRUE(ds.empty()) << all(ds);
}

TEST(ValidateNetwork, DeadEndsHaveNoSuccessorOrNoPredecessor) {
  // Two opposite lanes that never meet: each has a start no lane leads onto and
  // an end that leads nowhere.
  //
  //  y 6 +--------------------------------------+
  //      |   B:1 <--------- B:0 <---------      |
  //      |   ---------> A:0 ---------> A:1      |
  //    0 +--------------------------------------+ x 0..20
  MapData d;
  d.semantic_file = "two.geojson";
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 6)));
  d.lanes.push_back(lane("A", 1, {{2, 1.5}, {10, 1.5}, {18, 1.5}}));
  d.lanes.push_back(lane("B", 2, {{18, 4.5}, {10, 4.5}, {2, 4.5}}));
  const auto map = Map::build(d);
  const Diagnostics ds = network_diagnostics(*map);

  const auto a1_dead = matching(ds, "lane A:1 ", "no successor");
  ASSERT_EQ(a1_dead.size(), 1u) << all(ds);
  EXPECT_EQ(a1_dead[0]->severity, Severity::kWarning);
  EXPECT_EQ(a1_dead[0]->file, "two.geojson");
  EXPECT_EQ(a1_dead[0]->feature_index, 1);
  EXPECT_EQ(a1_dead[0]->feature_id, "A");
  EXPECT_EQ(matching(ds, "lane A:0 ", "no predecessor").size(), 1u) << all(ds);
  EXPECT_EQ(matching(ds, "lane B:1 ", "no successor").size(), 1u) << all(ds);
  EXPECT_EQ(matching(ds, "lane B:0 ", "no predecessor").size(), 1u) << all(ds);
  // The inner ends are linked (consecutive pieces of one polyline).
  EXPECT_TRUE(matching(ds, "lane A:0 ", "no successor").empty()) << all(ds);
  EXPECT_TRUE(matching(ds, "lane A:1 ", "no predecessor").empty()) << all(ds);
  for (const Diagnostic& diag : ds) EXPECT_EQ(diag.severity, Severity::kWarning);
}

TEST(ValidateNetwork, LanesOutsideTheLargestStrongComponent) {
  //  y 20 +----------------------------+
  //       |              T ^           |  T: (18,18) -> (18,19.5), leaves the loop: a trap
  //       |  +-------------+           |
  //       |  |   C ---->   |           |  C: (5,10) -> (15,10), cut off from everything
  //       |  +--E->--------+           |  E: (8,2.3) -> (9.9,2.3), feeds the loop only
  //     0 +----------------------------+
  MapData d = loop_map();
  d.lanes.push_back(lane("C", 2, {{5, 10}, {15, 10}}));
  d.lanes.push_back(lane("T", 3, {{18, 18}, {18, 19.5}}));
  d.lanes.push_back(lane("E", 4, {{8, 2.3}, {9.9, 2.3}}));
  const auto map = Map::build(d);
  const Diagnostics ds = network_diagnostics(*map);

  const auto cut_off = matching(ds, "lane C:0 ", "cut off from the main network");
  ASSERT_EQ(cut_off.size(), 1u) << all(ds);
  EXPECT_EQ(cut_off[0]->feature_index, 2);
  EXPECT_NE(cut_off[0]->message.find("5 of 8 lanes"), std::string::npos) << cut_off[0]->message;
  EXPECT_EQ(matching(ds, "lane T:0 ", "cannot be reached from it").size(), 1u) << all(ds);
  EXPECT_EQ(matching(ds, "lane E:0 ", "unreachable from the main network").size(), 1u) << all(ds);
  // The loop itself is the main network.
  EXPECT_TRUE(matching(ds, "lane L:", "main network").empty()) << all(ds);
}

TEST(ValidateNetwork, LongLoopDoesNotRecurse) {
  // One polyline of 200000 one-metre pieces out along y = 1 and back along
  // y = 3, closed like loop_map(): one strongly connected component that a
  // depth-first search walks 200000 lanes deep. A recursive SCC would overflow
  // an 8 MB stack; the iterative one must not. Lane "short" is cut off.
  MapData d;
  d.parameters.grid_resolution = 1.0;  // keep the static layer small
  d.parameters.robot_radius = 0.0;
  constexpr int kLength = 100000;
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, kLength + 2, 4)));
  std::vector<Point2> pts;
  for (int x = 2; x <= kLength + 1; ++x) pts.push_back({double(x), 1.0});
  pts.push_back({kLength + 1.0, 3.0});
  for (int x = kLength; x >= 1; --x) pts.push_back({double(x), 3.0});
  pts.push_back({1.0, 1.0});
  pts.push_back({2.0, 1.0});
  d.lanes.push_back(lane("loop", 1, pts));
  d.lanes.push_back(lane("short", 2, {{10, 2}, {12, 2}}));
  const auto map = Map::build(d);
  const std::size_t loop_lanes = pts.size() - 1;
  ASSERT_EQ(map->lane_count(), loop_lanes + 1);
  const Diagnostics ds = network_diagnostics(*map);
  const auto cut_off = matching(ds, "main network", "");
  ASSERT_EQ(cut_off.size(), 1u) << all(ds).substr(0, 2000);
  EXPECT_NE(cut_off[0]->message.find("lane short:0 "), std::string::npos) << cut_off[0]->message;
  EXPECT_NE(cut_off[0]->message.find(std::to_string(loop_lanes) + " of " +
                                     std::to_string(loop_lanes + 1) + " lanes"),
            std::string::npos)
      << cut_off[0]->message;
}

TEST(ValidateNetwork, NetworkWithoutCyclesHasNoComponentWarnings) {
  // Two one-way chains: every lane is its own component, so only the dead ends
  // are reported, not a "main network" of one lane.
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 6)));
  d.lanes.push_back(lane("A", 1, {{2, 1.5}, {10, 1.5}, {18, 1.5}}));
  d.lanes.push_back(lane("B", 2, {{18, 4.5}, {10, 4.5}, {2, 4.5}}));
  const auto map = Map::build(d);
  const Diagnostics ds = network_diagnostics(*map);
  EXPECT_TRUE(matching(ds, "main network", "").empty()) << all(ds);
  EXPECT_EQ(ds.size(), 4u) << all(ds);
}

TEST(ValidateNetwork, IntersectionThatNoLaneEnters) {
  //  y 6 +------------+====+--------+   +----+
  //      |            | I1 |        |   | I2 |  I1 (8..12) is crossed by lane A, which has
  //      |   A -------|----|------> |   |    |  no vertex inside it; I2 (24..28) by none.
  //    0 +------------+====+--------+   +----+
  //      0            8   12       20  24   28
  MapData d;
  d.semantic_file = "i.geojson";
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 6)));
  d.areas.push_back(area(AreaKind::kIntersection, "I1", 1, rect(8, 0, 12, 6)));
  d.areas.push_back(area(AreaKind::kIntersection, "I2", 2, rect(24, 0, 28, 6)));
  d.lanes.push_back(lane("A", 3, {{2, 1.5}, {18, 1.5}}));
  const auto map = Map::build(d);
  const Diagnostics ds = network_diagnostics(*map);
  const auto lonely = matching(ds, "intersection", "no lane entering it");
  ASSERT_EQ(lonely.size(), 1u) << all(ds);
  EXPECT_EQ(lonely[0]->feature_index, 2);
  EXPECT_EQ(lonely[0]->feature_id, "I2");
  EXPECT_EQ(lonely[0]->file, "i.geojson");
}

TEST(ValidateNetwork, LaneThatEndsOnAnIntersectionEntersIt) {
  // The boundary counts: lane A stops exactly on I's edge.
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 6)));
  d.areas.push_back(area(AreaKind::kIntersection, "I", 1, rect(16, 0, 22, 6)));
  d.lanes.push_back(lane("A", 2, {{2, 1.5}, {16, 1.5}}));
  const auto map = Map::build(d);
  const Diagnostics ds = network_diagnostics(*map);
  EXPECT_TRUE(matching(ds, "intersection", "no lane entering").empty()) << all(ds);
}

TEST(ValidateNetwork, LaneOutsideEveryArea) {
  //  +--------------------+
  //  |  A ------------->  |        F ----->     F lies beyond the passage's end
  //  +--------------------+
  //  0                   20       30    35
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 6)));
  d.lanes.push_back(lane("A", 1, {{2, 1.5}, {18, 1.5}}));
  d.lanes.push_back(lane("F", 2, {{30, 3}, {35, 3}}));
  const auto map = Map::build(d);
  const Diagnostics ds = network_diagnostics(*map);
  const auto outside = matching(ds, "lane F:0 ", "outside every");
  ASSERT_EQ(outside.size(), 1u) << all(ds);
  EXPECT_EQ(outside[0]->feature_index, 2);
  EXPECT_TRUE(matching(ds, "lane A:0 ", "outside every").empty()) << all(ds);
}

TEST(ValidateNetwork, LaneBlockedByAnObstacle) {
  //  +----------[##]------+
  //  |  A -------##-----> |   a pillar (9..11 x 1..2) across lane A
  //  +--------------------+
  MapData d;
  d.areas.push_back(area(AreaKind::kPassage, "P", 0, rect(0, 0, 20, 6)));
  d.areas.push_back(area(AreaKind::kObstacle, "pillar", 1, rect(9, 1, 11, 2)));
  d.lanes.push_back(lane("A", 2, {{2, 1.5}, {18, 1.5}}));
  d.lanes.push_back(lane("B", 3, {{18, 4.5}, {2, 4.5}}));
  const auto map = Map::build(d);
  ASSERT_TRUE(map->lane(0).blocked);
  ASSERT_FALSE(map->lane(1).blocked);
  const Diagnostics ds = network_diagnostics(*map);
  EXPECT_EQ(matching(ds, "lane A:0 ", "blocked").size(), 1u) << all(ds);
  EXPECT_TRUE(matching(ds, "lane B:0 ", "blocked").empty()) << all(ds);
}

// --- validate_map on files --------------------------------------------------------------

std::string temp_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) / ("validate_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

constexpr const char* kManifest = "laneplan_map: 1\nname: tiny\nsemantic: tiny.geojson\n";

// Passage 0..20 x 0..6 with lane A (dead end both ways) and, when `bad`, a
// feature of an unknown kind at index 2.
std::string tiny_geojson(bool bad) {
  std::string features =
      R"({"type": "Feature", "properties": {"kind": "passage", "id": "P"},
          "geometry": {"type": "Polygon", "coordinates": [[[0,0],[20,0],[20,6],[0,6],[0,0]]]}},
         {"type": "Feature", "properties": {"kind": "lane", "id": "A"},
          "geometry": {"type": "LineString", "coordinates": [[2,1.5],[18,1.5]]}})";
  if (bad) {
    features += R"(, {"type": "Feature", "properties": {"kind": "road", "id": "R"},
          "geometry": {"type": "LineString", "coordinates": [[2,3],[18,3]]}})";
  }
  return R"({"type": "FeatureCollection", "features": [)" + features + "]}";
}

TEST(ValidateMap, GoodFilesGiveNetworkWarningsOnTheSemanticFile) {
  const std::string dir = temp_dir("good");
  write(dir + "/tiny.yaml", kManifest);
  write(dir + "/tiny.geojson", tiny_geojson(false));
  const Diagnostics ds = validate_map(dir + "/tiny.yaml");
  EXPECT_FALSE(io::has_errors(ds)) << all(ds);
  const auto dead = matching(ds, "lane A:0 ", "no successor");
  ASSERT_EQ(dead.size(), 1u) << all(ds);
  EXPECT_NE(dead[0]->file.find("tiny.geojson"), std::string::npos);
  EXPECT_EQ(dead[0]->feature_index, 1);
}

TEST(ValidateMap, BadFeatureIsAnErrorAndStopsBeforeTheNetwork) {
  const std::string dir = temp_dir("bad");
  write(dir + "/tiny.yaml", kManifest);
  write(dir + "/tiny.geojson", tiny_geojson(true));
  const Diagnostics ds = validate_map(dir + "/tiny.yaml");
  ASSERT_TRUE(io::has_errors(ds)) << all(ds);
  bool named = false;
  for (const Diagnostic& d : ds) {
    if (d.severity == Severity::kError && d.feature_index == 2) named = true;
  }
  EXPECT_TRUE(named) << all(ds);
  EXPECT_TRUE(matching(ds, "lane A:0 ", "no successor").empty()) << all(ds);
}

TEST(ValidateMap, MissingManifestIsAnErrorNotAnException) {
  const std::string path = temp_dir("missing") + "/nothing.yaml";
  Diagnostics ds;
  ASSERT_NO_THROW(ds = validate_map(path));
  ASSERT_TRUE(io::has_errors(ds));
  EXPECT_NE(ds.front().format().find("nothing.yaml"), std::string::npos) << all(ds);
}

}  // namespace
}  // namespace laneplan
