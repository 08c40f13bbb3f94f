// Importing real maps (the targets: mapping_example.osm <= 200 ms, the
// Nav2 warehouse graph with its map_server map <= 100 ms) and a Case 1 query on
// each imported map (<= 50 us median). Numbers go in docs/performance.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "laneplan/demo/sampling.hpp"
#include "laneplan/import.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

// The repository's copy, else the shared data folder beside the clone.
std::string data_file(const std::string& sub) {
  for (const char* dir : {"/data/", "/../shared/data/"}) {
    const std::string path = std::string(LANEPLAN_SOURCE_DIR) + dir + sub;
    if (std::filesystem::exists(path)) return path;
  }
  return "";
}

laneplan::import::Lanelet2Options lanelet2_options() {
  laneplan::import::Lanelet2Options o;
  o.origin_lat = 49.0;
  o.origin_lon = 8.4;
  return o;
}

laneplan::import::Nav2Options warehouse_options() {
  laneplan::import::Nav2Options o;
  o.occupancy = data_file("nav2/warehouse.yaml");
  return o;
}

void BM_ImportLanelet2Example(benchmark::State& state) {
  const std::string osm = data_file("lanelet2/mapping_example.osm");
  if (osm.empty()) return state.SkipWithError("mapping_example.osm not found");
  for (auto _ : state) {
    laneplan::MapData data;
    benchmark::DoNotOptimize(laneplan::import::import_lanelet2(osm, lanelet2_options(), data));
  }
}

void BM_ImportNav2Warehouse(benchmark::State& state) {
  const std::string graph = data_file("nav2/warehouse_graph.geojson");
  if (graph.empty() || warehouse_options().occupancy.empty())
    return state.SkipWithError("the Nav2 warehouse files are not found (../shared absent)");
  for (auto _ : state) {
    laneplan::MapData data;
    benchmark::DoNotOptimize(laneplan::import::import_nav2(graph, warehouse_options(), data));
  }
}

// Case 1 queries between random passage points that the road network connects
// (found once, with the fallback off), cycled. A real map has parts that no
// lane route joins; a route query is between places that one does.
void run_case1(benchmark::State& state, laneplan::MapData data) {
  const auto map = laneplan::Map::build(std::move(data));
  laneplan::PlannerOptions options;
  options.fallback = false;
  const laneplan::Planner planner(map, options);
  laneplan::SampleOptions only_passages;
  only_passages.parkings = false;
  const std::vector<laneplan::Point2> points =
      laneplan::sample_free_points(*map, 2000, 42, only_passages);
  std::vector<std::pair<laneplan::Pose2, laneplan::Pose2>> queries;
  for (std::size_t i = 0; i + 1 < points.size() && queries.size() < 200; i += 2) {
    const laneplan::Pose2 a{points[i].x, points[i].y, 0.0};
    const laneplan::Pose2 b{points[i + 1].x, points[i + 1].y, 0.0};
    const laneplan::PlanResult r = planner.plan(a, b);
    if (r.ok() && r.plan_case == laneplan::PlanCase::kCase1) queries.emplace_back(a, b);
  }
  if (queries.empty()) return state.SkipWithError("no connected Case 1 query found");
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = queries[i++ % queries.size()];
    benchmark::DoNotOptimize(planner.plan(a, b));
  }
  state.counters["queries"] = static_cast<double>(queries.size());
  state.counters["of_pairs_tried"] = static_cast<double>(points.size() / 2);
}

void BM_Case1OnImportedLanelet2(benchmark::State& state) {
  const std::string osm = data_file("lanelet2/mapping_example.osm");
  if (osm.empty()) return state.SkipWithError("mapping_example.osm not found");
  laneplan::MapData data;
  laneplan::import::import_lanelet2(osm, lanelet2_options(), data);
  run_case1(state, std::move(data));
}

void BM_Case1OnImportedNav2Warehouse(benchmark::State& state) {
  const std::string graph = data_file("nav2/warehouse_graph.geojson");
  if (graph.empty() || warehouse_options().occupancy.empty())
    return state.SkipWithError("the Nav2 warehouse files are not found (../shared absent)");
  laneplan::MapData data;
  laneplan::import::import_nav2(graph, warehouse_options(), data);
  run_case1(state, std::move(data));
}

}  // namespace

BENCHMARK(BM_ImportLanelet2Example)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImportNav2Warehouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Case1OnImportedLanelet2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Case1OnImportedNav2Warehouse)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
