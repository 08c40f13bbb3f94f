// Map manifest parsing (docs/design.md §2): one test per class of bad input, each
// checking that the diagnostic names the file, the key and what is wrong.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "io/parts.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map_options.hpp"
#include "laneplan/validate.hpp"
#include "temp_dir.hpp"
#include "test_text.hpp"

namespace laneplan::io {
namespace {

using test::all_text;

const std::string kFile = "maps/demo.yaml";

Manifest parse(const std::string& text, Diagnostics& diagnostics) {
  return parse_manifest(text, kFile, diagnostics);
}

// Exactly one error, tied to no feature, whose formatted line names the file and
// contains every expected fragment.
void expect_single_error(const Diagnostics& diagnostics,
                         std::initializer_list<std::string> fragments) {
  ASSERT_EQ(diagnostics.size(), 1u) << all_text(diagnostics);
  const Diagnostic& d = diagnostics[0];
  EXPECT_EQ(d.severity, Severity::kError);
  EXPECT_EQ(d.file, kFile);
  EXPECT_EQ(d.feature_index, -1);
  const std::string line = d.format();
  EXPECT_EQ(line.rfind(kFile + ":-:error: ", 0), 0u) << line;
  for (const auto& fragment : fragments) {
    EXPECT_NE(line.find(fragment), std::string::npos)
        << "missing \"" << fragment << "\" in " << line;
  }
}

TEST(IoManifest, ReadsEveryField) {
  Diagnostics diagnostics;
  const Manifest m = parse(
      "laneplan_map: 1\n"
      "name: demo-garage\n"
      "semantic: garage.geojson\n"
      "occupancy: garage_occupancy.yaml\n"
      "parameters:\n"
      "  connect_angle_deg: 25\n"
      "  connect_distance: 0.75\n"
      "  reverse_angle_deg: 160\n"
      "  reverse_distance: 6.5\n"
      "  robot_radius: 0.3\n"
      "  potential_sigma: 2\n"
      "  potential_max: 250\n"
      "  grid_resolution: 0.1\n",
      diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << all_text(diagnostics);
  EXPECT_EQ(m.version, 1);
  EXPECT_EQ(m.name, "demo-garage");
  EXPECT_EQ(m.semantic, "garage.geojson");
  EXPECT_EQ(m.occupancy, "garage_occupancy.yaml");
  EXPECT_EQ(m.parameters.connect_angle_deg, 25);
  EXPECT_EQ(m.parameters.connect_distance, 0.75);
  EXPECT_EQ(m.parameters.reverse_angle_deg, 160);
  EXPECT_EQ(m.parameters.reverse_distance, 6.5);
  EXPECT_EQ(m.parameters.robot_radius, 0.3);
  EXPECT_EQ(m.parameters.potential_sigma, 2);
  EXPECT_EQ(m.parameters.potential_max, 250);
  EXPECT_EQ(m.parameters.grid_resolution, 0.1);
}

TEST(IoManifest, MinimalManifestKeepsDefaults) {
  Diagnostics diagnostics;
  const Manifest m = parse("laneplan_map: 1\nsemantic: a.geojson\n", diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << all_text(diagnostics);
  EXPECT_EQ(m.semantic, "a.geojson");
  EXPECT_TRUE(m.occupancy.empty());
  EXPECT_TRUE(m.name.empty());
  const MapOptions defaults;
  for (const auto& spec : map_parameter_specs()) {
    EXPECT_EQ(m.parameters.*spec.field, defaults.*spec.field) << spec.key;
  }
}

TEST(IoManifest, EmptyOptionalKeysMeanAbsent) {
  Diagnostics diagnostics;
  const Manifest m =
      parse("laneplan_map: 1\nsemantic: a.geojson\noccupancy:\nparameters:\n", diagnostics);
  EXPECT_TRUE(diagnostics.empty()) << all_text(diagnostics);
  EXPECT_TRUE(m.occupancy.empty());
}

TEST(IoManifest, ReadsTheConnectMode) {
  for (const ConnectMode mode : {ConnectMode::kGeometry, ConnectMode::kNodes, ConnectMode::kBoth}) {
    Diagnostics diagnostics;
    const Manifest m = parse(std::string("laneplan_map: 1\nsemantic: a.geojson\nparameters:\n") +
                                 "  connect: " + to_string(mode) + "\n",
                             diagnostics);
    EXPECT_TRUE(diagnostics.empty()) << all_text(diagnostics);
    EXPECT_EQ(m.parameters.connect, mode);
    EXPECT_TRUE(parse_connect_mode(to_string(mode)) == mode);
  }
  Diagnostics diagnostics;
  EXPECT_EQ(parse("laneplan_map: 1\nsemantic: a.geojson\n", diagnostics).parameters.connect,
            ConnectMode::kGeometry);  // the default
}

TEST(IoManifest, ConnectModeOfWrongValueNamesTheKey) {
  for (const char* bad : {"lanes", "1", "[nodes]", "Nodes"}) {
    Diagnostics diagnostics;
    parse(
        std::string("laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  connect: ") + bad + "\n",
        diagnostics);
    expect_single_error(diagnostics,
                        {"line 4", "parameter connect must be geometry, nodes or both, got"});
  }
  EXPECT_FALSE(parse_connect_mode("").has_value());
}

// Under connect: nodes a lane without from or to is an error naming the semantic
// file, the feature and what is missing; read_map and validate_map list it.
TEST(IoManifest, NodesModeNeedsFromAndToOnEveryLane) {
  const test::TempDir dir("manifest_nodes");
  const std::string lanes =
      R"({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"kind": "passage", "id": "P"},
         "geometry": {"type": "Polygon", "coordinates": [[[0,0],[20,0],[20,6],[0,6],[0,0]]]}},
        {"type": "Feature", "properties": {"kind": "lane", "id": "A", "from": 1, "to": 2},
         "geometry": {"type": "LineString", "coordinates": [[2,1.5],[18,1.5]]}},
        {"type": "Feature", "properties": {"kind": "lane", "id": "B", "from": 2},
         "geometry": {"type": "LineString", "coordinates": [[18,4.5],[2,4.5]]}}]})";
  dir.write("m.geojson", lanes);
  const std::string geometry = dir.write("geometry.yaml", "laneplan_map: 1\nsemantic: m.geojson\n");
  const std::string nodes = dir.write(
      "nodes.yaml", "laneplan_map: 1\nsemantic: m.geojson\nparameters: {connect: nodes}\n");
  const auto read = [](const std::string& manifest) {
    MapData data;
    return read_map(manifest, data);
  };
  EXPECT_FALSE(has_errors(read(geometry))) << all_text(read(geometry));
  for (const Diagnostics& ds : {read(nodes), validate_map(nodes)}) {
    ASSERT_TRUE(has_errors(ds)) << all_text(ds);
    std::size_t errors = 0;
    for (const Diagnostic& d : ds) {
      if (d.severity != Severity::kError) continue;
      ++errors;
      EXPECT_NE(d.file.find("m.geojson"), std::string::npos) << d.format();
      EXPECT_EQ(d.feature_index, 2);
      EXPECT_EQ(d.feature_id, "B");
      EXPECT_NE(d.message.find("lane has no to node (properties.to)"), std::string::npos)
          << d.format();
    }
    EXPECT_EQ(errors, 1u) << all_text(ds);
  }
}

TEST(IoManifest, AcceptsEveryParameterAtItsInclusiveBounds) {
  for (const auto& spec : map_parameter_specs()) {
    if (!spec.max_inclusive) continue;
    Diagnostics diagnostics;
    std::ostringstream text;
    text.precision(17);
    text << "laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  " << spec.key << ": " << spec.max
         << "\n";
    const Manifest m = parse(text.str(), diagnostics);
    EXPECT_TRUE(diagnostics.empty()) << all_text(diagnostics);
    EXPECT_EQ(m.parameters.*spec.field, spec.max) << spec.key;
  }
}

TEST(IoManifest, MissingVersionIsAnError) {
  Diagnostics diagnostics;
  parse("semantic: a.geojson\n", diagnostics);
  expect_single_error(diagnostics, {"missing required key laneplan_map"});
}

TEST(IoManifest, OtherVersionIsAnErrorNamingIt) {
  Diagnostics diagnostics;
  const Manifest m = parse("laneplan_map: 2\nsemantic: a.geojson\n", diagnostics);
  expect_single_error(diagnostics, {"line 1", "unsupported map format version 2", "version 1"});
  EXPECT_EQ(m.version, 2);
}

TEST(IoManifest, NonIntegerVersionIsAnError) {
  Diagnostics diagnostics;
  parse("laneplan_map: one\nsemantic: a.geojson\n", diagnostics);
  expect_single_error(diagnostics, {"laneplan_map must be the integer format version", "\"one\""});
}

TEST(IoManifest, MissingSemanticIsAnError) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nname: x\n", diagnostics);
  expect_single_error(diagnostics, {"missing required key semantic"});
}

TEST(IoManifest, SemanticOfWrongTypeIsAnError) {
  Diagnostics diagnostics;
  const Manifest m = parse("laneplan_map: 1\nsemantic: [a.geojson, b.geojson]\n", diagnostics);
  expect_single_error(diagnostics, {"line 2", "semantic must be a string", "a list"});
  EXPECT_TRUE(m.semantic.empty());
}

TEST(IoManifest, EmptySemanticIsAnError) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: ''\n", diagnostics);
  expect_single_error(diagnostics, {"semantic must name the GeoJSON file"});
}

TEST(IoManifest, OccupancyOfWrongTypeIsAnError) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\noccupancy: {image: a.pgm}\n", diagnostics);
  expect_single_error(diagnostics, {"line 3", "occupancy must be a string", "a mapping"});
}

TEST(IoManifest, ParameterOutOfRangeNamesKeyValueAndRange) {
  Diagnostics diagnostics;
  const Manifest m = parse(
      "laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  connect_angle_deg: 270\n", diagnostics);
  expect_single_error(diagnostics,
                      {"line 4", "connect_angle_deg", "270", "out of range", "(0, 180] deg"});
  EXPECT_EQ(m.parameters.connect_angle_deg, MapOptions{}.connect_angle_deg);
}

TEST(IoManifest, ParameterAtExclusiveBoundIsOutOfRange) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  connect_distance: 0\n", diagnostics);
  expect_single_error(diagnostics, {"connect_distance = 0", "(0, 100] m"});
}

TEST(IoManifest, NonFiniteParameterIsOutOfRange) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  robot_radius: .nan\n", diagnostics);
  expect_single_error(diagnostics, {"robot_radius", ".nan", "[0, 10] m"});
}

TEST(IoManifest, UnknownParameterListsTheKnownKeys) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  robot_radus: 0.3\n", diagnostics);
  std::string known;
  for (const auto& spec : map_parameter_specs())
    known += std::string(known.empty() ? "" : ", ") + spec.key;
  expect_single_error(diagnostics, {"unknown parameter robot_radus", known});
}

TEST(IoManifest, ParameterOfWrongTypeNamesTheKey) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  robot_radius: [0.3, 0.4]\n",
        diagnostics);
  expect_single_error(diagnostics, {"line 4", "parameter robot_radius must be a number", "a list"});
}

TEST(IoManifest, ParameterThatIsNotANumberNamesTheKey) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\nparameters:\n  potential_max: high\n", diagnostics);
  expect_single_error(diagnostics, {"parameter potential_max must be a number", "\"high\""});
}

TEST(IoManifest, ParametersThatAreNotAMappingAreAnError) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\nparameters: [1, 2]\n", diagnostics);
  expect_single_error(diagnostics, {"line 3", "parameters must be a mapping", "a list"});
}

TEST(IoManifest, DuplicateKeyIsAnError) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: a.geojson\nsemantic: b.geojson\n", diagnostics);
  expect_single_error(diagnostics, {"line 3", "key semantic appears more than once"});
}

TEST(IoManifest, UnknownTopLevelKeyIsAWarning) {
  Diagnostics diagnostics;
  const Manifest m = parse("laneplan_map: 1\nsemantic: a.geojson\nauthor: me\n", diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u) << all_text(diagnostics);
  EXPECT_EQ(diagnostics[0].severity, Severity::kWarning);
  EXPECT_FALSE(has_errors(diagnostics));
  const std::string line = diagnostics[0].format();
  EXPECT_EQ(line.rfind(kFile + ":-:warning: line 3: unknown key author", 0), 0u) << line;
  EXPECT_EQ(m.semantic, "a.geojson");
}

TEST(IoManifest, SyntaxErrorNamesLineAndColumn) {
  Diagnostics diagnostics;
  parse("laneplan_map: 1\nsemantic: [a.geojson\nname: x\n", diagnostics);
  ASSERT_FALSE(diagnostics.empty());
  expect_single_error(diagnostics, {"YAML syntax error at line ", ", column "});
}

TEST(IoManifest, RootThatIsNotAMappingIsAnError) {
  for (const char* text : {"", "- a\n- b\n", "just text\n"}) {
    Diagnostics diagnostics;
    parse(text, diagnostics);
    expect_single_error(diagnostics, {"a map manifest must be a YAML mapping"});
  }
}

TEST(IoManifest, CollectsEveryProblem) {
  Diagnostics diagnostics;
  parse(
      "laneplan_map: 3\nsemantic: a.geojson\nextra: 1\nparameters:\n  robot_radius: -1\n"
      "  nope: 2\n",
      diagnostics);
  ASSERT_EQ(diagnostics.size(), 4u) << all_text(diagnostics);
  EXPECT_NE(diagnostics[0].message.find("version 3"), std::string::npos);
  EXPECT_EQ(diagnostics[1].severity, Severity::kWarning);
  EXPECT_NE(diagnostics[2].message.find("robot_radius = -1"), std::string::npos);
  EXPECT_NE(diagnostics[3].message.find("unknown parameter nope"), std::string::npos);
}

}  // namespace
}  // namespace laneplan::io
