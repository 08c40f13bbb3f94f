// Nav2 route graphs in and out: the real graphs Nav2 ships, node-to-node costs
// against a Dijkstra over the file's own edges (written here, sharing no code
// with the importer or the planner), export/import round trips, bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <vector>

#include "cli_run.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/validate.hpp"
#include "temp_dir.hpp"
#include "test_text.hpp"

namespace laneplan {
namespace {

using test::all_text;

namespace fs = std::filesystem;
using nlohmann::json;

// A file of Nav2's: the repository's copy, else the shared data folder; "" when
// neither has it.
std::string nav2_file(const std::string& name) {
  for (const char* dir : {"/data/nav2/", "/../shared/data/nav2/"}) {
    const std::string path = std::string(LANEPLAN_SOURCE_DIR) + dir + name;
    if (fs::exists(path)) return path;
  }
  return "";
}

std::size_t errors_of(const io::Diagnostics& diagnostics) {
  return static_cast<std::size_t>(
      std::count_if(diagnostics.begin(), diagnostics.end(),
                    [](const io::Diagnostic& d) { return d.severity == io::Severity::kError; }));
}

// --- the oracle: the route graph as the file states it ------------------------------

struct FileGraph {
  std::map<std::uint32_t, Point2> nodes;
  std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, double>>> out;
};

// The file's edges, without the ids in `blocked` (edges the map's static layer
// blocks: they pass within robot_radius of an occupied cell).
FileGraph read_graph(const std::string& path, const std::set<std::uint32_t>& blocked = {}) {
  const json root = json::parse(test::slurp(path));
  FileGraph g;
  for (const json& f : root["features"]) {
    if (f["geometry"]["type"] == "Point") {
      g.nodes[f["properties"]["id"].get<std::uint32_t>()] = {
          f["geometry"]["coordinates"][0].get<double>(),
          f["geometry"]["coordinates"][1].get<double>()};
    }
  }
  for (const json& f : root["features"]) {
    if (f["geometry"]["type"] == "Point") continue;
    const json& p = f["properties"];
    if (blocked.count(p["id"].get<std::uint32_t>()) > 0) continue;
    const auto a = p["startid"].get<std::uint32_t>();
    const auto b = p["endid"].get<std::uint32_t>();
    const Point2 pa = g.nodes.at(a), pb = g.nodes.at(b);
    const double cost =
        p.contains("cost") ? p["cost"].get<double>() : std::hypot(pa.x - pb.x, pa.y - pb.y);
    g.out[a].emplace_back(b, cost);
  }
  return g;
}

std::map<std::uint32_t, double> dijkstra(const FileGraph& g, std::uint32_t source) {
  std::map<std::uint32_t, double> dist{{source, 0.0}};
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    const auto it = g.out.find(u);
    if (it == g.out.end()) continue;
    for (const auto& [v, w] : it->second) {
      const auto known = dist.find(v);
      if (known == dist.end() || d + w < known->second) {
        dist[v] = d + w;
        open.push({d + w, v});
      }
    }
  }
  return dist;
}

// The nodes that have an edge, in id order.
std::vector<std::uint32_t> connected_nodes(const FileGraph& g) {
  std::map<std::uint32_t, bool> used;
  for (const auto& [a, edges] : g.out) {
    used[a] = true;
    for (const auto& e : edges) used[e.first] = true;
  }
  std::vector<std::uint32_t> out;
  for (const auto& [id, yes] : used) out.push_back(id);
  return out;
}

// A fixed sample of ordered node pairs (all of them when there are few).
std::vector<std::pair<std::uint32_t, std::uint32_t>> node_pairs(
    const std::vector<std::uint32_t>& nodes, std::size_t wanted) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> all;
  for (std::uint32_t a : nodes) {
    for (std::uint32_t b : nodes) {
      if (a != b) all.emplace_back(a, b);
    }
  }
  if (all.size() <= wanted) return all;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  const std::size_t step = all.size() / wanted;
  for (std::size_t i = 0; i < all.size() && out.size() < wanted; i += step) out.push_back(all[i]);
  return out;
}

// The length of path pieces off every lane (cuts, gaps, grid polylines).
double off_lane_length(const PlanResult& r) {
  double total = 0.0;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    if (r.path[i].lane == kNoLane || r.path[i - 1].lane == kNoLane) {
      total += std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y);
    }
  }
  return total;
}

struct RealGraph {
  const char* graph;
  const char* occupancy;  // "" for none
};

class Nav2RealGraphs : public ::testing::TestWithParam<RealGraph> {};

// Import, write, validate (0 errors), then plan node to node and compare with
// the Dijkstra of the file: equal, or lower by a cut; never higher.
TEST_P(Nav2RealGraphs, ImportValidateAndPlanNodeToNode) {
  const std::string graph_file = nav2_file(GetParam().graph);
  if (graph_file.empty()) GTEST_SKIP() << GetParam().graph << " not found (../shared absent)";
  import::Nav2Options options;
  if (*GetParam().occupancy != '\0') options.occupancy = nav2_file(GetParam().occupancy);
  MapData data;
  const io::Diagnostics read = import::import_nav2(graph_file, options, data);
  ASSERT_EQ(errors_of(read), 0u) << all_text(read);
  const test::TempDir dir("nav2");
  const std::string stem = fs::path(graph_file).stem().string();
  if (options.occupancy.empty()) {
    io::write_map(data, dir.root().string(), stem);
  } else {
    io::write_map_copying_occupancy(data, dir.root().string(), stem, options.occupancy);
  }
  const std::string manifest = (dir.root() / (stem + ".yaml")).string();
  const io::Diagnostics checked = validate_map(manifest);
  EXPECT_EQ(errors_of(checked), 0u) << all_text(checked);

  const auto map = Map::build(io::load_map(manifest));
  const Planner planner(map);
  std::set<std::uint32_t> blocked;
  for (const Lane& lane : map->lanes()) {
    if (lane.blocked) blocked.insert(static_cast<std::uint32_t>(std::stoul(lane.name)));
  }
  const FileGraph g = read_graph(graph_file, blocked);
  std::size_t equal = 0, lower = 0, unreachable = 0;
  for (const auto& [a, b] : node_pairs(connected_nodes(g), 60)) {
    const Point2 pa = g.nodes.at(a), pb = g.nodes.at(b);
    const PlanResult r = planner.plan({pa.x, pa.y, 0.0}, {pb.x, pb.y, 0.0});
    const auto dist = dijkstra(g, a);
    const auto reach = dist.find(b);
    if (reach == dist.end()) {
      ++unreachable;
      EXPECT_TRUE(!r.ok() || r.plan_case == PlanCase::kFallback)
          << a << " -> " << b << ": the file has no route, the plan " << r.cost;
      continue;
    }
    ASSERT_TRUE(r.ok()) << a << " -> " << b << ": " << to_string(r.status) << " " << r.message;
    EXPECT_LE(r.cost, reach->second + 1e-6)
        << a << " -> " << b << " (" << to_string(r.plan_case) << ")";
    if (r.cost < reach->second - 1e-6) {
      ++lower;
      EXPECT_GT(off_lane_length(r), 0.0) << a << " -> " << b << ": lower without a cut";
    } else {
      ++equal;
    }
  }
  std::cout << GetParam().graph << ": " << data.lanes.size() << " lanes, " << data.areas.size()
            << " areas; node pairs: " << equal << " equal, " << lower << " lower by a cut, "
            << unreachable << " without a route in the file; " << blocked.size()
            << " edges blocked by the occupancy map\n";
}

INSTANTIATE_TEST_SUITE_P(Nav2, Nav2RealGraphs,
                         ::testing::Values(RealGraph{"sample_graph.geojson", ""},
                                           RealGraph{"warehouse_graph.geojson", "warehouse.yaml"},
                                           RealGraph{"depot_graph.geojson", "depot.yaml"},
                                           RealGraph{"warehouse_graph.geojson", ""},
                                           RealGraph{"error_codes.geojson", ""}),
                         [](const ::testing::TestParamInfo<RealGraph>& param_info) {
                           // "warehouse_graph.geojson" + "warehouse.yaml" ->
                           // warehouse_graph_with_map
                           std::string name = fs::path(param_info.param.graph).stem().string();
                           if (*param_info.param.occupancy != '\0') name += "_with_map";
                           return name;
                         });

// import(export(M)) plans the same costs as M on random queries.
TEST(Nav2Export, ImportOfExportPlansTheSameCosts) {
  const std::string graph_file = nav2_file("warehouse_graph.geojson");
  if (graph_file.empty()) GTEST_SKIP() << "warehouse_graph.geojson not found (../shared absent)";
  import::Nav2Options options;
  options.occupancy = nav2_file("warehouse.yaml");
  MapData first;
  ASSERT_EQ(errors_of(import::import_nav2(graph_file, options, first)), 0u);
  const auto m1 = Map::build(first);
  const std::string exported = import::export_nav2(*m1);
  MapData second;
  const io::Diagnostics again =
      import::import_nav2_text(exported, "exported.geojson", options, second);
  ASSERT_EQ(errors_of(again), 0u) << all_text(again);
  const auto m2 = Map::build(second);
  ASSERT_EQ(m1->lane_count(), m2->lane_count());
  const Planner p1(m1), p2(m2);
  const std::vector<Point2> points = sample_free_points(*m1, 120, 7);
  ASSERT_EQ(points.size(), 120u);
  for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
    const Pose2 a{points[i].x, points[i].y, 0.0}, b{points[i + 1].x, points[i + 1].y, 0.0};
    const PlanResult r1 = p1.plan(a, b), r2 = p2.plan(a, b);
    ASSERT_EQ(r1.status, r2.status) << i;
    EXPECT_NEAR(r1.cost, r2.cost, 1e-9 * std::max(1.0, r1.cost)) << i;
  }
}

// The sample graph's costs, ids, metadata and operations survive export.
TEST(Nav2Export, KeepsCostsIdsAndMetadata) {
  const std::string graph_file = nav2_file("sample_graph.geojson");
  ASSERT_FALSE(graph_file.empty()) << "data/nav2/sample_graph.geojson is part of the repository";
  MapData data;
  ASSERT_EQ(errors_of(import::import_nav2(graph_file, {}, data)), 0u);
  const json out = json::parse(import::export_nav2(*Map::build(data)));
  const json in = json::parse(test::slurp(graph_file));
  std::map<std::uint32_t, json> edges_in;
  std::size_t nodes_in = 0;
  for (const json& f : in["features"]) {
    if (f["geometry"]["type"] == "Point")
      ++nodes_in;
    else
      edges_in[f["properties"]["id"].get<std::uint32_t>()] = f["properties"];
  }
  std::size_t nodes_out = 0, edges_out = 0;
  for (const json& f : out["features"]) {
    const json& p = f["properties"];
    if (f["geometry"]["type"] == "Point") {
      ++nodes_out;
      continue;
    }
    ++edges_out;
    ASSERT_EQ(edges_in.count(p["id"].get<std::uint32_t>()), 1u) << p.dump();
    const json& original = edges_in[p["id"].get<std::uint32_t>()];
    if (original.contains("cost")) {
      EXPECT_DOUBLE_EQ(p.value("cost", -1.0), original["cost"].get<double>()) << p.dump();
    }
    EXPECT_EQ(p.value("metadata", json()), original.value("metadata", json())) << p.dump();
    EXPECT_EQ(p.value("operations", json()), original.value("operations", json())) << p.dump();
  }
  EXPECT_EQ(nodes_out, nodes_in);
  EXPECT_EQ(edges_out, edges_in.size());
}

// --- bad input ------------------------------------------------------------------------

std::string graph(const std::string& features, const std::string& crs = "") {
  return "{\"type\":\"FeatureCollection\"," + crs + "\"features\":[" + features + "]}";
}
std::string node(int id, double x, double y) {
  return "{\"type\":\"Feature\",\"properties\":{\"id\":" + std::to_string(id) +
         "},\"geometry\":{\"type\":\"Point\",\"coordinates\":[" + std::to_string(x) + "," +
         std::to_string(y) + "]}}";
}
std::string edge(int id, int a, int b, const std::string& more = "") {
  return "{\"type\":\"Feature\",\"properties\":{\"id\":" + std::to_string(id) +
         ",\"startid\":" + std::to_string(a) + ",\"endid\":" + std::to_string(b) + more +
         "},\"geometry\":{\"type\":\"LineString\",\"coordinates\":[[0,0],[1,0]]}}";
}

io::Diagnostics import_text(const std::string& text, MapData& out,
                            const import::Nav2Options& options = {}) {
  return import::import_nav2_text(text, "g.geojson", options, out);
}

TEST(Nav2Import, ASmallGraphBecomesLanesAreasAndAJunction) {
  const std::string text =
      graph(node(1, 0, 0) + "," + node(2, 10, 0) + "," + node(3, 0, 10) + "," + node(4, -10, 0) +
            "," + edge(10, 1, 2) + "," + edge(11, 2, 1, ",\"cost\":30") + "," + edge(12, 1, 3) +
            "," + edge(13, 4, 1));
  MapData data;
  const io::Diagnostics d = import_text(text, data);
  ASSERT_EQ(errors_of(d), 0u) << all_text(d);
  ASSERT_EQ(data.lanes.size(), 4u);
  EXPECT_EQ(data.lanes[1].id, "11");
  EXPECT_EQ(data.lanes[1].from, "2");
  EXPECT_EQ(data.lanes[1].to, "1");
  EXPECT_EQ(data.lanes[1].cost, 30.0);
  EXPECT_EQ(data.parameters.connect, ConnectMode::kNodes);
  std::size_t junctions = 0;
  for (const AreaData& a : data.areas) junctions += a.kind == AreaKind::kIntersection ? 1 : 0;
  EXPECT_EQ(junctions, 1u);  // node 1 has 3 distinct neighbours
  const auto map = Map::build(data);
  // 4 -> 1 -> 2 follows the nodes; 2 -> 1 costs its 30, so 2 -> 3 goes 2 -> 1 -> 3.
  const PlanResult r = Planner(map).plan({-10, 0, 0}, {10, 0, 0});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.cost, 20.0, 1e-6);
}

TEST(Nav2Import, ParamsAreCheckedAndWritten) {
  const std::string text = graph(node(1, 0, 0) + "," + node(2, 10, 0) + "," + edge(10, 1, 2));
  MapData data;
  import::Nav2Options options;
  options.parameters = {{"robot_radius", "0.2"}};
  ASSERT_EQ(errors_of(import_text(text, data, options)), 0u);
  EXPECT_DOUBLE_EQ(data.parameters.robot_radius, 0.2);
  options.parameters = {{"robot_radius", "20"}, {"no_such_key", "1"}};
  const io::Diagnostics d = import_text(text, data, options);
  EXPECT_EQ(errors_of(d), 2u) << all_text(d);
  EXPECT_NE(all_text(d).find("robot_radius=20"), std::string::npos) << all_text(d);
  EXPECT_NE(all_text(d).find("unknown parameter no_such_key"), std::string::npos) << all_text(d);
  EXPECT_TRUE(data.lanes.empty());
}

struct BadGraph {
  const char* what;
  std::string text;
  const char* expected;  // in the diagnostics
};

TEST(Nav2Import, EveryProblemIsNamed) {
  const std::string ok2 = node(1, 0, 0) + "," + node(2, 10, 0);
  const std::vector<BadGraph> cases = {
      {"missing node", graph(ok2 + "," + edge(10, 1, 7)),
       "g.geojson:2(10):error: endid 7 names no node"},
      {"self edge", graph(ok2 + "," + edge(10, 1, 1)), "edge from node 1 to itself"},
      {"duplicate node", graph(ok2 + "," + node(1, 5, 5) + "," + edge(10, 1, 2)),
       "g.geojson:2(1):error: duplicate node id 1 (first used by feature 0)"},
      {"no coordinates",
       graph(
           ok2 +
           ",{\"type\":\"Feature\",\"properties\":{\"id\":3},\"geometry\":{\"type\":\"Point\"}}," +
           edge(10, 1, 2)),
       "g.geojson:2(3):error: a node needs coordinates"},
      {"bad id",
       graph(ok2 + ",{\"type\":\"Feature\",\"properties\":{\"id\":-4,\"startid\":1,\"endid\":2},"
                   "\"geometry\":{\"type\":\"LineString\",\"coordinates\":[]}}"),
       "properties.id must be an integer in [0, 4294967295]"},
      {"edge without endid, named by its id",
       graph(ok2 + ",{\"type\":\"Feature\",\"properties\":{\"id\":11,\"startid\":1},"
                   "\"geometry\":{\"type\":\"LineString\",\"coordinates\":[[0,0],[1,0]]}}"),
       "g.geojson:2(11):error: properties.endid is missing"},
      {"bad cost", graph(ok2 + "," + edge(10, 1, 2, ",\"cost\":0")),
       "properties.cost must be a finite number > 0"},
      {"lon/lat crs",
       graph(ok2 + "," + edge(10, 1, 2),
             "\"crs\":{\"type\":\"name\",\"properties\":{\"name\":\"urn:ogc:def:crs:OGC:1.3:"
             "CRS84\"}},"),
       "crs \"urn:ogc:def:crs:OGC:1.3:CRS84\" is not supported"},
      {"not JSON", "{\"features\": [", "invalid JSON: parse error at line 1"},
      {"no edges", graph(ok2), "it needs both"},
      {"nodes at one place", graph(node(1, 0, 0) + "," + node(2, 0, 0) + "," + edge(10, 1, 2)),
       "less than 1 mm apart"},
  };
  for (const BadGraph& c : cases) {
    MapData data;
    const io::Diagnostics d = import_text(c.text, data);
    EXPECT_GT(errors_of(d), 0u) << c.what;
    EXPECT_NE(all_text(d).find(c.expected), std::string::npos) << c.what << ":\n" << all_text(d);
    EXPECT_TRUE(data.lanes.empty() && data.areas.empty()) << c.what;
  }
}

TEST(Nav2Import, RepeatedEdgeIdsAreKeptWithAWarning) {
  const std::string text =
      graph(node(1, 0, 0) + "," + node(2, 10, 0) + "," + edge(10, 1, 2) + "," + edge(10, 2, 1));
  MapData data;
  const io::Diagnostics d = import_text(text, data);
  EXPECT_EQ(errors_of(d), 0u) << all_text(d);
  ASSERT_EQ(data.lanes.size(), 2u);
  EXPECT_EQ(data.lanes[1].id, "10#3");
  EXPECT_NE(all_text(d).find("warning: edge id 10 repeats feature 2's"), std::string::npos);
}

// The CLI: exit 2 with every problem and nothing written; 0 and a valid map otherwise.
TEST(Nav2Cli, ImportExportAndBadInput) {
  const test::TempDir dir("nav2cli");
  const std::string bad =
      dir.write("bad.geojson", graph(node(1, 0, 0) + "," + edge(10, 1, 7) + "," + edge(11, 1, 1)));
  const std::string out = dir.path("out.yaml");
  test::CliRun r = test::laneplan("import nav2 " + test::q(bad) + " -o " + test::q(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("endid 7 names no node"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("edge from node 1 to itself"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = test::laneplan("import nav2 " + test::q(bad) + " --param robot_radius -o " + test::q(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("expected KEY=VALUE"), std::string::npos) << r.err;

  const std::string sample = nav2_file("sample_graph.geojson");
  r = test::laneplan("import nav2 " + test::q(sample) + " --param robot_radius=0.2 -o " +
                     test::q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  r = test::laneplan("validate " + test::q(out));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  r = test::laneplan("plan " + test::q(out) + " --start 0,0 --goal 2,1");
  EXPECT_EQ(r.code, 0) << r.err;
  const std::string exported = dir.path("again.geojson");
  r = test::laneplan("export nav2 " + test::q(out) + " -o " + test::q(exported));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(exported));
}

// `laneplan import lanelet2`: a bad origin or projector is exit 2 with the reason
// and nothing written; the bundled example imports, validates and plans.
TEST(Lanelet2Cli, ImportAndBadArguments) {
  const std::string osm = std::string(LANEPLAN_SOURCE_DIR) + "/data/lanelet2/mapping_example.osm";
  const test::TempDir dir("l2cli");
  const std::string out = dir.path("l2.yaml");
  test::CliRun r =
      test::laneplan("import lanelet2 " + test::q(osm) + " --origin 49 -o " + test::q(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("expected LAT,LON"), std::string::npos) << r.err;
  r = test::laneplan("import lanelet2 " + test::q(osm) + " --origin 95,8.4 -o " + test::q(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("origin"), std::string::npos) << r.err;
  r = test::laneplan("import lanelet2 " + test::q(osm) +
                     " --origin 49,8.4 --projector mercator -o " + test::q(out));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("mercator"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = test::laneplan("import lanelet2 " + test::q(osm) + " --origin 49,8.4 -o " + test::q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  r = test::laneplan("validate " + test::q(out));
  EXPECT_EQ(r.code, 0) << r.err;
  // The route ci/demo draws (two lanelet centre points joined by the lanes).
  r = test::laneplan("plan " + test::q(out) +
                     " --no-fallback --start 1711.65,1142.06 --goal 1924.56,1007.31");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
}

}  // namespace
}  // namespace laneplan
