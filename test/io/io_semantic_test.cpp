// Semantic GeoJSON parsing (docs/design.md §2): good features in every form the format
// allows, and one test per class of bad input, each checking that the error
// names the file, the feature index and id, and what is wrong.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "io/parts.hpp"
#include "laneplan/io.hpp"
#include "test_text.hpp"

namespace laneplan::io {
namespace {

using test::all_text;

const std::string kFile = "maps/demo.geojson";

std::string collection(const std::vector<std::string>& features) {
  std::string out = R"({"type": "FeatureCollection", "features": [)";
  for (std::size_t i = 0; i < features.size(); ++i) out += (i ? ", " : "") + features[i];
  return out + "]}";
}

std::string feature(const std::string& properties, const std::string& geometry) {
  return R"({"type": "Feature", "properties": )" + properties + R"(, "geometry": )" + geometry +
         "}";
}

// A unit square, x right, y up:   (0,1) +--+ (1,1)
//                                 (0,0) +--+ (1,0)
const std::string kSquare =
    R"({"type": "Polygon", "coordinates": [[[0,0],[1,0],[1,1],[0,1],[0,0]]]})";
const std::string kLane = R"({"type": "LineString", "coordinates": [[0,0],[5,0]]})";

struct Parsed {
  MapData data;
  Diagnostics diagnostics;
};

Parsed parse(const std::string& text) {
  Parsed p;
  parse_semantic(text, kFile, p.data, p.diagnostics);
  return p;
}

// The single error of a one-feature collection: tied to feature `index` with
// `id`, formatted as "file:index(id):error: ...", containing every fragment. The
// bad feature must not be loaded.
void expect_feature_error(const Parsed& p, long index, const std::string& id,
                          std::initializer_list<std::string> fragments) {
  ASSERT_EQ(p.diagnostics.size(), 1u) << all_text(p.diagnostics);
  const Diagnostic& d = p.diagnostics[0];
  EXPECT_EQ(d.severity, Severity::kError);
  EXPECT_EQ(d.file, kFile);
  EXPECT_EQ(d.feature_index, index);
  EXPECT_EQ(d.feature_id, id);
  const std::string prefix =
      kFile + ":" + std::to_string(index) + (id.empty() ? "" : "(" + id + ")") + ":error: ";
  const std::string line = d.format();
  EXPECT_EQ(line.rfind(prefix, 0), 0u) << line;
  for (const auto& fragment : fragments) {
    EXPECT_NE(line.find(fragment), std::string::npos)
        << "missing \"" << fragment << "\" in " << line;
  }
  EXPECT_TRUE(p.data.areas.empty());
  EXPECT_TRUE(p.data.lanes.empty());
}

// Not tied to a feature: "file:-:error: ...".
void expect_file_error(const Parsed& p, const std::string& fragment) {
  ASSERT_EQ(p.diagnostics.size(), 1u) << all_text(p.diagnostics);
  const std::string line = p.diagnostics[0].format();
  EXPECT_EQ(line.rfind(kFile + ":-:error: ", 0), 0u) << line;
  EXPECT_NE(line.find(fragment), std::string::npos) << line;
}

TEST(IoSemantic, ReadsEveryKindAndProperty) {
  const Parsed p = parse(R"({
    "type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}},
    "features": [
      {"type": "Feature", "properties": {"kind": "passage", "id": "P1", "colour": "grey"},
       "geometry": {"type": "Polygon", "coordinates": [[[0,0],[10,0],[10,4],[0,4],[0,0]]]}},
      {"type": "Feature", "properties": {"kind": "intersection", "id": 7},
       "geometry": {"type": "Polygon", "coordinates": [[[10,0],[14,0],[14,4],[10,4]]]}},
      {"type": "Feature", "properties": {"kind": "parking"},
       "geometry": {"type": "MultiPolygon", "coordinates": [
         [[[0,5],[4,5],[4,9],[0,9],[0,5]], [[1,6],[2,6],[2,7],[1,6]]],
         [[[5,5],[9,5],[9,9],[5,9],[5,5]]]]}},
      {"type": "Feature", "properties": {"kind": "obstacle", "id": "pillar"},
       "geometry": {"type": "Polygon", "coordinates": [[[2,2,0],[3,2,0],[3,3,0],[2,2,0]]]}},
      {"type": "Feature", "properties": {"kind": "lane", "id": "L1", "closed": true,
                                         "speed_limit": 1.5, "note": [1, 2]},
       "geometry": {"type": "LineString", "coordinates": [[0,1],[5,1,0.3],[10,1]]}},
      {"type": "Feature", "properties": {"kind": "lane", "id": -3},
       "geometry": {"type": "LineString", "coordinates": [[10,3],[0,3]]}}
    ]})");
  ASSERT_TRUE(p.diagnostics.empty()) << all_text(p.diagnostics);
  ASSERT_EQ(p.data.areas.size(), 4u);
  ASSERT_EQ(p.data.lanes.size(), 2u);

  const AreaData& passage = p.data.areas[0];
  EXPECT_EQ(passage.kind, AreaKind::kPassage);
  EXPECT_EQ(passage.id, "P1");
  EXPECT_EQ(passage.feature_index, 0);
  ASSERT_EQ(passage.polygons.size(), 1u);
  // The repeated closing vertex is dropped; order is kept.
  const Ring expected = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  EXPECT_EQ(passage.polygons[0].outer, expected);
  EXPECT_TRUE(passage.polygons[0].holes.empty());

  const AreaData& intersection = p.data.areas[1];
  EXPECT_EQ(intersection.kind, AreaKind::kIntersection);
  EXPECT_EQ(intersection.id, "7");
  EXPECT_EQ(intersection.polygons[0].outer.size(), 4u);  // written without closing vertex

  const AreaData& parking = p.data.areas[2];
  EXPECT_EQ(parking.kind, AreaKind::kParking);
  EXPECT_EQ(parking.id, "");
  ASSERT_EQ(parking.polygons.size(), 2u);
  ASSERT_EQ(parking.polygons[0].holes.size(), 1u);
  EXPECT_EQ(parking.polygons[0].holes[0].size(), 3u);
  EXPECT_TRUE(parking.polygons[1].holes.empty());

  const AreaData& obstacle = p.data.areas[3];
  EXPECT_EQ(obstacle.kind, AreaKind::kObstacle);
  EXPECT_EQ(obstacle.feature_index, 3);
  EXPECT_EQ(obstacle.polygons[0].outer.size(), 3u);  // z ignored

  const LaneData& lane = p.data.lanes[0];
  EXPECT_EQ(lane.id, "L1");
  EXPECT_EQ(lane.feature_index, 4);
  EXPECT_TRUE(lane.closed);
  ASSERT_TRUE(lane.speed_limit.has_value());
  EXPECT_EQ(*lane.speed_limit, 1.5);
  const std::vector<Point2> points = {{0, 1}, {5, 1}, {10, 1}};
  EXPECT_EQ(lane.points, points);

  EXPECT_EQ(p.data.lanes[1].id, "-3");
  EXPECT_FALSE(p.data.lanes[1].closed);
  EXPECT_FALSE(p.data.lanes[1].speed_limit.has_value());
}

TEST(IoSemantic, EmptyCollectionIsValid) {
  const Parsed p = parse(collection({}));
  EXPECT_TRUE(p.diagnostics.empty()) << all_text(p.diagnostics);
}

TEST(IoSemantic, DropsDoubledVerticesOfRings) {
  const Parsed p = parse(collection({feature(
      R"({"kind": "passage"})",
      R"({"type": "Polygon", "coordinates": [[[0,0],[0,0],[4,0],[4,4],[4,4],[0,4],[0,0],[0,0]]]})")}));
  ASSERT_TRUE(p.diagnostics.empty()) << all_text(p.diagnostics);
  const Ring expected = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_EQ(p.data.areas[0].polygons[0].outer, expected);
}

TEST(IoSemantic, InvalidJsonNamesLineAndColumn) {
  const Parsed p = parse("{\"type\": \"FeatureCollection\",\n \"features\": [,]}");
  expect_file_error(p, "invalid JSON: parse error at line 2, column");
}

TEST(IoSemantic, RootThatIsNotAFeatureCollectionIsAnError) {
  expect_file_error(parse("[1, 2]"), "must be a GeoJSON FeatureCollection object, got an array");
  expect_file_error(parse(R"({"type": "Feature"})"),
                    "must be a GeoJSON FeatureCollection; its type is the string \"Feature\"");
}

TEST(IoSemantic, MissingFeaturesArrayIsAnError) {
  expect_file_error(parse(R"({"type": "FeatureCollection", "features": {}})"),
                    "must have a features array");
}

TEST(IoSemantic, FeatureThatIsNotAFeatureIsAnError) {
  expect_feature_error(parse(collection({"42"})), 0, "", {"must be a GeoJSON Feature object"});
  expect_feature_error(parse(collection({R"({"type": "Point"})"})), 0, "",
                       {"feature type must be \"Feature\""});
}

TEST(IoSemantic, MissingKindIsAnError) {
  expect_feature_error(parse(collection({feature(R"({"id": "A"})", kSquare)})), 0, "A",
                       {"properties.kind is missing", "passage, intersection"});
  expect_feature_error(parse(collection({feature("null", kSquare)})), 0, "",
                       {"properties.kind is missing"});
}

TEST(IoSemantic, UnknownKindIsAnError) {
  const Parsed p = parse(collection({feature(R"({"kind": "lane", "id": "L0"})", kLane),
                                     feature(R"({"kind": "road", "id": "R1"})", kSquare)}));
  ASSERT_EQ(p.data.lanes.size(), 1u);  // the good feature is still read
  ASSERT_EQ(p.diagnostics.size(), 1u) << all_text(p.diagnostics);
  EXPECT_EQ(p.diagnostics[0].format(),
            kFile +
                ":1(R1):error: unknown kind \"road\" (expected passage, intersection, "
                "parking, obstacle or lane)");
}

TEST(IoSemantic, GeometryNotMatchingKindIsAnError) {
  expect_feature_error(parse(collection({feature(R"({"kind": "lane", "id": "L1"})", kSquare)})), 0,
                       "L1", {"geometry type Polygon does not fit kind lane", "LineString"});
  expect_feature_error(parse(collection({feature(R"({"kind": "parking", "id": 4})", kLane)})), 0,
                       "4", {"geometry type LineString does not fit kind parking", "Polygon"});
}

TEST(IoSemantic, NullGeometryIsAnError) {
  expect_feature_error(parse(collection({feature(R"({"kind": "obstacle", "id": "X"})", "null")})),
                       0, "X", {"geometry is null", "obstacle needs a Polygon or MultiPolygon"});
}

TEST(IoSemantic, NonNumericCoordinateIsAnError) {
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane", "id": "L2"})",
                                R"({"type": "LineString", "coordinates": [[0,0],[1,"2"]]})")})),
      0, "L2", {"vertex 1 coordinate y must be a number", "the string \"2\""});
}

TEST(IoSemantic, NonFiniteCoordinateIsAnError) {
  // JSON has no NaN or infinity literal; a number that overflows is the only way
  // in, and the JSON parser refuses it before features exist, so the error names
  // the place in the text instead of the feature.
  const Parsed p = parse(
      collection({feature(R"({"kind": "lane", "id": "L3"})",
                          "{\"type\": \"LineString\",\n \"coordinates\": [[0,0],[1e999,2]]}")}));
  expect_file_error(p, "invalid JSON: at line 2, column 25: number overflow parsing '1e999'");
  EXPECT_TRUE(p.data.lanes.empty());
}

TEST(IoSemantic, AbsurdCoordinateIsAnError) {
  expect_feature_error(
      parse(collection({feature(
          R"({"kind": "passage", "id": "P"})",
          R"({"type": "Polygon", "coordinates": [[[0,0],[1,0],[1,25000000.5],[0,1]]]})")})),
      0, "P", {"outer ring, vertex 2 coordinate y = 2.5e+07 is absurd (|c| > 2.1e7 m)"});
}

TEST(IoSemantic, PositionWithTooFewOrTooManyNumbersIsAnError) {
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane"})",
                                R"({"type": "LineString", "coordinates": [[0,0],[1]]})")})),
      0, "", {"vertex 1 has 1 numbers; a position is [x, y] or [x, y, z]"});
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane"})",
                                R"({"type": "LineString", "coordinates": [[0,0],[1,2,3,4]]})")})),
      0, "", {"vertex 1 has 4 numbers"});
}

TEST(IoSemantic, RingWithFewerThanThreeDistinctVerticesIsAnError) {
  expect_feature_error(parse(collection({feature(
                           R"({"kind": "intersection", "id": "I9"})",
                           R"({"type": "Polygon", "coordinates": [[[0,0],[1,1],[0,0],[1,1]]]})")})),
                       0, "I9", {"outer ring has 2 distinct vertices; a ring needs at least 3"});
}

TEST(IoSemantic, BadHoleNamesTheHole) {
  expect_feature_error(
      parse(collection({feature(
          R"({"kind": "passage", "id": "P2"})",
          R"({"type": "MultiPolygon", "coordinates": [[[[0,0],[9,0],[9,9]]], [[[0,0],[9,0],[9,9]], [[1,1],[2,2]]]]})")})),
      0, "P2", {"polygon 1, hole 0 has 2 distinct vertices"});
}

TEST(IoSemantic, EmptyPolygonIsAnError) {
  expect_feature_error(parse(collection({feature(R"({"kind": "passage"})",
                                                 R"({"type": "Polygon", "coordinates": []})")})),
                       0, "", {"Polygon coordinates are empty"});
  expect_feature_error(
      parse(collection(
          {feature(R"({"kind": "passage"})", R"({"type": "MultiPolygon", "coordinates": []})")})),
      0, "", {"MultiPolygon has no polygons"});
}

TEST(IoSemantic, LaneWithFewerThanTwoDistinctVerticesIsAnError) {
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane", "id": "L4"})",
                                R"({"type": "LineString", "coordinates": [[3,3],[3,3],[3,3]]})")})),
      0, "L4", {"lane has 1 distinct vertices; a lane needs at least 2"});
}

TEST(IoSemantic, IdOfWrongTypeIsAnError) {
  expect_feature_error(parse(collection({feature(R"({"kind": "lane", "id": 1.5})", kLane)})), 0, "",
                       {"properties.id must be a string or an integer, got the number 1.5"});
  expect_feature_error(parse(collection({feature(R"({"kind": "lane", "id": [1]})", kLane)})), 0, "",
                       {"properties.id must be a string or an integer, got an array"});
}

TEST(IoSemantic, ClosedThatIsNotABoolIsAnError) {
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane", "id": "L5", "closed": "yes"})", kLane)})), 0,
      "L5", {"properties.closed must be true or false, got the string \"yes\""});
}

TEST(IoSemantic, SpeedLimitThatIsNotPositiveIsAnError) {
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane", "id": "L6", "speed_limit": 0})", kLane)})), 0,
      "L6", {"properties.speed_limit must be a positive number (m/s), got the number 0"});
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane", "id": "L6", "speed_limit": "fast"})", kLane)})),
      0, "L6", {"speed_limit must be a positive number"});
}

TEST(IoSemantic, ReadsNodesAndCost) {
  const Parsed p = parse(collection(
      {feature(R"({"kind": "lane", "id": "L1", "from": "n1", "to": 42, "cost": 12.5})", kLane),
       feature(R"({"kind": "lane", "id": "L2", "from": -7, "to": null, "cost": null})", kLane),
       feature(R"({"kind": "lane", "id": "L3"})", kLane)}));
  ASSERT_TRUE(p.diagnostics.empty()) << all_text(p.diagnostics);
  ASSERT_EQ(p.data.lanes.size(), 3u);
  EXPECT_EQ(p.data.lanes[0].from, "n1");
  EXPECT_EQ(p.data.lanes[0].to, "42");  // integers as JSON wrote them, like ids
  ASSERT_TRUE(p.data.lanes[0].cost.has_value());
  EXPECT_EQ(*p.data.lanes[0].cost, 12.5);
  EXPECT_EQ(p.data.lanes[1].from, "-7");
  EXPECT_EQ(p.data.lanes[1].to, "");  // null: absent
  EXPECT_FALSE(p.data.lanes[1].cost.has_value());
  EXPECT_TRUE(p.data.lanes[2].from.empty());
  EXPECT_TRUE(p.data.lanes[2].to.empty());
  EXPECT_FALSE(p.data.lanes[2].cost.has_value());
}

TEST(IoSemantic, NodeThatIsNotAStringOrIntegerIsAnError) {
  const std::pair<const char*, const char*> bad[] = {
      {R"("from": 1.5)",
       "properties.from must be a node id (a non-empty string or an integer), "
       "got the number 1.5"},
      {R"("to": true)",
       "properties.to must be a node id (a non-empty string or an integer), "
       "got true"},
      {R"("from": "")", "properties.from must be a node id"},
      {R"("to": ["a"])",
       "properties.to must be a node id (a non-empty string or an integer), "
       "got an array"},
      {R"("from": {"id": 1})", "got an object"},
  };
  for (const auto& [property, message] : bad) {
    expect_feature_error(
        parse(collection(
            {feature(std::string(R"({"kind": "lane", "id": "L8", )") + property + "}", kLane)})),
        0, "L8", {message});
  }
}

TEST(IoSemantic, CostThatIsNotAFinitePositiveNumberIsAnError) {
  const std::pair<const char*, const char*> bad[] = {
      {"0", "got the number 0"},
      {"-2.5", "got the number -2.5"},
      {R"("cheap")", "got the string \"cheap\""},
      {R"("NaN")", "got the string \"NaN\""},
      {"true", "got true"},
  };
  for (const auto& [value, message] : bad) {
    expect_feature_error(
        parse(collection(
            {feature(std::string(R"({"kind": "lane", "id": 9, "cost": )") + value + "}", kLane)})),
        0, "9", {"properties.cost must be a finite number > 0", message});
  }
  // A number too large for a double is not finite: refused by the JSON reader.
  const Parsed huge =
      parse(collection({feature(R"({"kind": "lane", "id": 9, "cost": 1e999})", kLane)}));
  ASSERT_FALSE(huge.diagnostics.empty());
  EXPECT_TRUE(huge.data.lanes.empty());
}

TEST(IoSemantic, MissingCoordinatesIsAnError) {
  expect_feature_error(
      parse(collection({feature(R"({"kind": "lane", "id": "L7"})", R"({"type": "LineString"})")})),
      0, "L7", {"LineString geometry has no coordinates"});
}

TEST(IoSemantic, CollectsErrorsOfEveryFeatureAndLoadsOnlyGoodOnes) {
  const Parsed p = parse(collection({
      feature(R"({"kind": "passage", "id": "P1"})", kSquare),
      feature(R"({"kind": "lane", "id": "bad1", "closed": 1})", kLane),
      feature(R"({"kind": "lane", "id": "L2"})", kLane),
      feature(R"({"kind": "obstacle", "id": "bad2"})", "null"),
  }));
  ASSERT_EQ(p.diagnostics.size(), 2u) << all_text(p.diagnostics);
  EXPECT_EQ(p.diagnostics[0].feature_index, 1);
  EXPECT_EQ(p.diagnostics[0].feature_id, "bad1");
  EXPECT_EQ(p.diagnostics[1].feature_index, 3);
  EXPECT_EQ(p.diagnostics[1].feature_id, "bad2");
  ASSERT_EQ(p.data.areas.size(), 1u);
  EXPECT_EQ(p.data.areas[0].id, "P1");
  ASSERT_EQ(p.data.lanes.size(), 1u);
  EXPECT_EQ(p.data.lanes[0].id, "L2");
}

}  // namespace
}  // namespace laneplan::io
