// Tests of io::write_map and io::semantic_to_geojson, and the guard that keeps
// data/garage/ equal to what the generator writes now.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "laneplan/demo/garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace laneplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(fs::temp_directory_path() /
              ("laneplan_iowrite_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

//  +-----------+        "hall": one square with a square hole (a ring road),
//  |  +-----+  |        "two": a MultiPolygon of two unit squares,
//  |  | hole|  |        one lane from left to right with closed and speed_limit,
//  |  +-----+  |        one lane without an id.
//  +-----------+
MapData small_map() {
  MapData map;
  map.name = "small map";
  AreaData hall;
  hall.kind = AreaKind::kPassage;
  hall.id = "hall";
  hall.polygons.push_back(
      {{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{3, 3}, {3, 7}, {7, 7}, {7, 3}}}});
  AreaData two;
  two.kind = AreaKind::kObstacle;
  two.id = "two";
  two.polygons.push_back({{{20, 0}, {21, 0}, {21, 1}, {20, 1}}, {}});
  two.polygons.push_back({{{22, 0}, {23, 0}, {23, 1}, {22, 1}}, {}});
  map.areas = {hall, two};
  LaneData lane;
  lane.id = "L-1";
  lane.points = {{0.1, 1.5}, {1.0 / 3.0, 1.5}, {9.9, 1.5}};
  lane.closed = true;
  lane.speed_limit = 0.8;
  LaneData anonymous;
  anonymous.points = {{9.9, 8.5}, {0.1, 8.5}};
  map.lanes = {lane, anonymous};
  return map;
}

OccupancyData grid_3x2(std::vector<std::int8_t> cells) {
  OccupancyData occ;
  occ.frame.width = 3;
  occ.frame.height = 2;
  occ.frame.resolution = 0.5;
  occ.frame.origin = {-1.25, 2.0};
  occ.cells = std::move(cells);
  return occ;
}

TEST(IoWriteTest, GeoJsonHasClosedRingsHolesMultiPolygonsAndLaneProperties) {
  const json doc = json::parse(io::semantic_to_geojson(small_map()));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  const json& f = doc["features"];
  ASSERT_EQ(f.size(), 4u);
  // Areas first, then lanes, in MapData order.
  EXPECT_EQ(f[0]["properties"]["kind"], "passage");
  EXPECT_EQ(f[0]["properties"]["id"], "hall");
  EXPECT_EQ(f[0]["geometry"]["type"], "Polygon");
  const json& rings = f[0]["geometry"]["coordinates"];
  ASSERT_EQ(rings.size(), 2u);
  ASSERT_EQ(rings[0].size(), 5u);
  EXPECT_EQ(rings[0].front(), rings[0].back());
  EXPECT_EQ(rings[1][1], json::array({3.0, 7.0}));
  EXPECT_EQ(f[1]["geometry"]["type"], "MultiPolygon");
  EXPECT_EQ(f[1]["properties"]["kind"], "obstacle");
  EXPECT_EQ(f[1]["geometry"]["coordinates"].size(), 2u);
  EXPECT_EQ(f[2]["geometry"]["type"], "LineString");
  EXPECT_EQ(f[2]["properties"]["kind"], "lane");
  EXPECT_EQ(f[2]["properties"]["closed"], true);
  EXPECT_EQ(f[2]["properties"]["speed_limit"], 0.8);
  EXPECT_FALSE(f[3]["properties"].contains("id"));
  EXPECT_FALSE(f[3]["properties"].contains("closed"));
  EXPECT_FALSE(f[3]["properties"].contains("speed_limit"));
}

TEST(IoWriteTest, CoordinatesRoundTripBitForBit) {
  MapData map;
  LaneData lane;
  lane.points = {{1.0 / 3.0, -123456.789}, {0.1 + 0.2, 1e-7}, {8.3, 5e-324}, {-0.0, 999999.9999}};
  map.lanes = {lane};
  const std::string text = io::semantic_to_geojson(map);
  const json doc = json::parse(text);
  const json& c = doc["features"][0]["geometry"]["coordinates"];
  ASSERT_EQ(c.size(), lane.points.size());
  for (std::size_t k = 0; k < lane.points.size(); ++k) {
    EXPECT_EQ(c[k][0].get<double>(), lane.points[k].x);
    EXPECT_EQ(c[k][1].get<double>(), lane.points[k].y);
  }
  EXPECT_NE(text.find("[8.3,"), std::string::npos) << "shortest form expected:\n" << text;
}

TEST(IoWriteTest, RefusesNonFiniteCoordinates) {
  MapData map = small_map();
  map.lanes[0].points[1].y = NAN;
  try {
    io::semantic_to_geojson(map);
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("L-1"), std::string::npos) << e.what();
  }
}

TEST(IoWriteTest, WritesManifestAndSemanticWithoutOccupancy) {
  TempDir dir("plain");
  MapData map = small_map();
  map.parameters.connect_distance = 0.75;
  io::write_map(map, dir.path().string(), "small");
  EXPECT_TRUE(fs::exists(dir.path() / "small.geojson"));
  EXPECT_FALSE(fs::exists(dir.path() / "small_occupancy.yaml"));
  EXPECT_EQ(slurp(dir.path() / "small.geojson"), io::semantic_to_geojson(map));
  const std::string manifest = slurp(dir.path() / "small.yaml");
  EXPECT_NE(manifest.find("laneplan_map: 1\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("name: \"small map\"\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("semantic: small.geojson\n"), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find("occupancy:"), std::string::npos) << manifest;
  for (const MapParameterSpec& spec : map_parameter_specs()) {
    EXPECT_NE(manifest.find(std::string("  ") + spec.key + ": "), std::string::npos) << spec.key;
  }
  EXPECT_NE(manifest.find("  connect_distance: 0.75  #"), std::string::npos) << manifest;
}

TEST(IoWriteTest, OccupancyIsAMapServerPairTopRowFirst) {
  TempDir dir("grid");
  MapData map = small_map();
  // Bottom row: free, occupied, unknown; top row: 50 (unknown band), 10 (free), 90 (occupied).
  map.occupancy = grid_3x2({0, 100, -1, 50, 10, 90});
  io::write_map(map, dir.path().string(), "m");
  const std::string pgm = slurp(dir.path() / "m_occupancy.pgm");
  const std::string header = "P5\n3 2\n255\n";
  ASSERT_EQ(pgm.size(), header.size() + 6);
  EXPECT_EQ(pgm.substr(0, header.size()), header);
  const std::vector<int> expected = {205, 254, 0, 254, 0, 205};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + k]), expected[k]) << "pixel " << k;
  }
  EXPECT_EQ(slurp(dir.path() / "m_occupancy.yaml"),
            "image: m_occupancy.pgm\nmode: trinary\nresolution: 0.5\norigin: [-1.25, 2.0, 0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_NE(slurp(dir.path() / "m.yaml").find("occupancy: m_occupancy.yaml\n"), std::string::npos);
}

TEST(IoWriteTest, GreysReadBackAsTheirClassUnderMapServerRules) {
  // map_server trinary, negate 0: occ = (255 - grey) / 255; > occupied_thresh is
  // occupied, < free_thresh free, else unknown. Check every input value.
  TempDir dir("greys");
  MapData map;
  OccupancyData occ;
  occ.frame.width = 102;
  occ.frame.height = 1;
  for (int v = -1; v <= 100; ++v) occ.cells.push_back(static_cast<std::int8_t>(v));
  map.occupancy = occ;
  io::write_map(map, dir.path().string(), "g");
  const std::string pgm = slurp(dir.path() / "g_occupancy.pgm");
  const std::string pixels = pgm.substr(pgm.size() - 102);
  for (int v = -1; v <= 100; ++v) {
    const double read = (255.0 - static_cast<unsigned char>(pixels[v + 1])) / 255.0;
    const int cls = read > 0.65 ? 100 : read < 0.196 ? 0 : -1;
    const int want = v == -1 ? -1 : v / 100.0 > 0.65 ? 100 : v / 100.0 < 0.196 ? 0 : -1;
    EXPECT_EQ(cls, want) << "value " << v;
  }
}

TEST(IoWriteTest, RefusesBadOccupancyGrids) {
  TempDir dir("badgrid");
  MapData map = small_map();
  map.occupancy = grid_3x2({0, 0, 0});  // too few values
  EXPECT_THROW(io::write_map(map, dir.path().string(), "m"), Error);
  map.occupancy = grid_3x2({0, 0, 0, 0, 0, 101});
  EXPECT_THROW(io::write_map(map, dir.path().string(), "m"), Error);
  EXPECT_FALSE(fs::exists(dir.path() / "m.yaml"));  // nothing half-written
}

TEST(IoWriteTest, NamesTheFileItCannotWrite) {
  TempDir dir("blocked");
  const fs::path file = dir.path() / "not_a_dir";
  std::ofstream(file) << "x";
  try {
    io::write_map(small_map(), (file / "sub").string(), "m");
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not_a_dir"), std::string::npos) << e.what();
  }
  // A folder where the manifest should go.
  fs::create_directories(dir.path() / "m.yaml");
  try {
    io::write_map(small_map(), dir.path().string(), "m");
    FAIL() << "no Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::write_map(small_map(), dir.path().string(), "a/b"), Error);
}

void expect_same_map(const MapData& written, const MapData& loaded) {
  EXPECT_EQ(loaded.name, written.name);
  for (const MapParameterSpec& spec : map_parameter_specs()) {
    EXPECT_EQ(loaded.parameters.*spec.field, written.parameters.*spec.field) << spec.key;
  }
  ASSERT_EQ(loaded.areas.size(), written.areas.size());
  for (std::size_t k = 0; k < written.areas.size(); ++k) {
    const AreaData &a = written.areas[k], &b = loaded.areas[k];
    EXPECT_EQ(b.kind, a.kind) << a.id;
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.feature_index, a.feature_index) << a.id;
    ASSERT_EQ(b.polygons.size(), a.polygons.size()) << a.id;
    for (std::size_t p = 0; p < a.polygons.size(); ++p) {
      EXPECT_TRUE(b.polygons[p].outer == a.polygons[p].outer) << a.id;
      EXPECT_TRUE(b.polygons[p].holes == a.polygons[p].holes) << a.id;
    }
  }
  ASSERT_EQ(loaded.lanes.size(), written.lanes.size());
  for (std::size_t k = 0; k < written.lanes.size(); ++k) {
    const LaneData &a = written.lanes[k], &b = loaded.lanes[k];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.feature_index, a.feature_index) << a.id;
    EXPECT_TRUE(b.points == a.points) << a.id;
    EXPECT_EQ(b.closed, a.closed) << a.id;
    EXPECT_EQ(b.speed_limit, a.speed_limit) << a.id;
  }
  ASSERT_EQ(loaded.occupancy.has_value(), written.occupancy.has_value());
  if (written.occupancy) {
    const OccupancyData &a = *written.occupancy, &b = *loaded.occupancy;
    EXPECT_EQ(b.frame.width, a.frame.width);
    EXPECT_EQ(b.frame.height, a.frame.height);
    EXPECT_EQ(b.frame.resolution, a.frame.resolution);
    EXPECT_EQ(b.frame.origin, a.frame.origin);
    EXPECT_TRUE(b.cells == a.cells);
  }
}

TEST(IoWriteTest, GarageRoundTripsThroughTheLoader) {
  TempDir dir("roundtrip");
  GarageSpec spec;
  spec.seed = 5;  // closed lanes too
  spec.occupancy_resolution = 0.1;
  const MapData written = generate_garage(spec);
  io::write_map(written, dir.path().string(), "garage");
  const MapData loaded = io::load_map((dir.path() / "garage.yaml").string());
  expect_same_map(written, loaded);
}

TEST(IoWriteTest, SmallMapRoundTripsThroughTheLoader) {
  TempDir dir("roundtrip_small");
  MapData written = small_map();
  written.areas[1].kind = AreaKind::kParking;  // the loader may refuse lanes in obstacles
  written.parameters.reverse_distance = 6.5;
  for (std::size_t k = 0; k < written.areas.size(); ++k) written.areas[k].feature_index = k;
  for (std::size_t k = 0; k < written.lanes.size(); ++k) {
    written.lanes[k].feature_index = written.areas.size() + k;
  }
  io::write_map(written, dir.path().string(), "small");
  const MapData loaded = io::load_map((dir.path() / "small.yaml").string());
  expect_same_map(written, loaded);
}

// data/garage/ is what a user would write; it must always equal what the
// generator writes now (regenerate with the command in data/garage/README.md).
TEST(GarageDataTest, CommittedFilesMatchTheGenerator) {
  TempDir dir("data");
  io::write_map(generate_garage(GarageSpec{}), dir.path().string(), "garage");
  const fs::path data = fs::path(LANEPLAN_SOURCE_DIR) / "data" / "garage";
  for (const char* name :
       {"garage.yaml", "garage.geojson", "garage_occupancy.yaml", "garage_occupancy.pgm"}) {
    ASSERT_TRUE(fs::exists(data / name)) << (data / name);
    EXPECT_TRUE(slurp(data / name) == slurp(dir.path() / name))
        << (data / name) << " is stale: regenerate it (see data/garage/README.md)";
  }
}

}  // namespace
}  // namespace laneplan
