// Map loading and building benchmarks (see bench/README.md).
//
//   BM_MapBuild            Map::build from a pre-loaded MapData (copied, untimed)
//   BM_LoadMap             io::load_map: manifest YAML + GeoJSON + occupancy YAML + PGM
//   BM_LoadAndBuild        both, what `laneplan info` / a robot does at start-up
//   BM_MapBuildScaling/<k> Map::build of a generated garage k times wider and longer
//   BM_PotentialMaps       build_potential_maps alone (the demo's <= 300 ms target)
//   BM_CrossingFields      the cost field of every boundary crossing (what the first
//                          query in each intersection builds, or prepare_grids(map))
//   BM_FallbackGrid        the whole-map fallback grid (built by the first fallback query)
//
// When data/garage/garage.yaml does not exist yet, the demo garage is generated with
// generate_garage(GarageSpec{}) and written once to a temporary folder with
// io::write_map, so the load benchmarks still read real files; the label says so.
// No assertion on time anywhere.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_common.hpp"
#include "grid/grid_cache.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "map/map_impl.hpp"
#include "map/potential_map.hpp"

namespace {

using laneplan::Map;
using laneplan::MapData;

using laneplan::bench::kDemoManifest;

struct Demo {
  std::string manifest;  ///< what the load benchmarks read
  MapData data;          ///< loaded once from it
  std::string label;
};

const Demo& demo() {
  static const Demo d = [] {
    Demo out;
    if (std::ifstream(kDemoManifest).good()) {
      out.manifest = kDemoManifest;
      out.label = "demo garage (data/garage/garage.yaml)";
    } else {
      const auto dir = std::filesystem::temp_directory_path() / "laneplan_bench_map";
      laneplan::io::write_map(laneplan::generate_garage(laneplan::GarageSpec{}), dir.string(),
                              "garage");
      out.manifest = (dir / "garage.yaml").string();
      out.label = "generated GarageSpec{} (data/garage/garage.yaml missing)";
    }
    out.data = laneplan::io::load_map(out.manifest);
    return out;
  }();
  return d;
}

using laneplan::bench::scaled_spec;

const MapData& scaled_data(int k) {
  static std::map<int, MapData> cache;  // benchmarks run on one thread
  auto it = cache.find(k);
  if (it == cache.end()) it = cache.emplace(k, laneplan::generate_garage(scaled_spec(k))).first;
  return it->second;
}

void map_counters(benchmark::State& state, const Map& map) {
  const laneplan::MapStats& s = map.stats();
  state.counters["lanes"] = static_cast<double>(s.lanes);
  state.counters["connections"] = static_cast<double>(s.connections);
  state.counters["reverse_pairs"] = static_cast<double>(s.reverse_pairs);
  state.counters["areas"] =
      static_cast<double>(s.passages + s.intersections + s.parkings + s.obstacles);
  state.counters["grid_cells"] = static_cast<double>(s.grid_width) * s.grid_height;
  state.counters["stats_build_ms"] = s.build_ms;  // Map::build's own clock, last build
}

/// Builds copies of `data`; the copy and the destruction of the map are not timed.
void build_loop(benchmark::State& state, const MapData& data) {
  std::shared_ptr<const Map> map;
  for (auto _ : state) {
    state.PauseTiming();
    map.reset();
    MapData copy = data;
    state.ResumeTiming();
    map = Map::build(std::move(copy));
    benchmark::DoNotOptimize(map.get());
  }
  if (map) map_counters(state, *map);
}

void BM_MapBuild(benchmark::State& state) {
  const Demo& d = demo();
  build_loop(state, d.data);
  state.SetLabel(d.label);
}

void BM_LoadMap(benchmark::State& state) {
  const Demo& d = demo();
  std::size_t cells = 0;
  for (auto _ : state) {
    MapData data = laneplan::io::load_map(d.manifest);
    cells = data.occupancy ? data.occupancy->cells.size() : 0;
    benchmark::DoNotOptimize(data);
    state.PauseTiming();
    { MapData gone = std::move(data); }  // freeing is not part of loading
    state.ResumeTiming();
  }
  state.counters["occupancy_cells"] = static_cast<double>(cells);
  state.SetLabel(d.label);
}

void BM_LoadAndBuild(benchmark::State& state) {
  const Demo& d = demo();
  std::shared_ptr<const Map> map;
  for (auto _ : state) {
    state.PauseTiming();
    map.reset();
    state.ResumeTiming();
    map = Map::build(laneplan::io::load_map(d.manifest));
    benchmark::DoNotOptimize(map.get());
  }
  if (map) map_counters(state, *map);
  state.SetLabel(d.label);
}

void BM_MapBuildScaling(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const MapData& data = scaled_data(k);
  build_loop(state, data);
  const laneplan::GarageSpec spec = scaled_spec(k);
  char buf[160];
  std::snprintf(buf, sizeof buf, "generated %gx%g m, %d long + %d cross passages", spec.width,
                spec.length, spec.long_passages, spec.cross_passages);
  state.SetLabel(buf);
}

/// The potential-map builder alone, on the parts of a map built once (untimed).
void BM_PotentialMaps(benchmark::State& state) {
  const Demo& d = demo();
  const std::shared_ptr<const Map> map = Map::build(d.data);
  const laneplan::detail::MapImpl& m = laneplan::detail::impl_of(*map);
  std::vector<laneplan::PotentialMap> maps;
  for (auto _ : state) {
    maps = laneplan::detail::build_potential_maps(m.data, m.options, m.static_layer, *m.semantic,
                                                  *m.network);
    benchmark::DoNotOptimize(maps.data());
  }
  std::size_t cells = 0;
  for (const laneplan::PotentialMap& p : maps) cells += p.frame().cell_count();
  state.counters["maps"] = static_cast<double>(maps.size());
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["bytes"] = static_cast<double>(cells * 3 * sizeof(std::uint16_t));
  state.SetLabel(d.label);
}

void BM_CrossingFields(benchmark::State& state) {
  const Demo& d = demo();
  const std::shared_ptr<const Map> map = Map::build(d.data);
  const laneplan::detail::MapImpl& m = laneplan::detail::impl_of(*map);
  std::size_t fields = 0, bytes = 0;
  for (auto _ : state) {
    // A fresh cache each time: fields are built once per map.
    const laneplan::detail::GridCache cache(m.intersections, m.static_layer, *m.network, m.options);
    fields = bytes = 0;
    for (std::size_t i = 0; i < m.intersections.size(); ++i) {
      for (const auto& f : cache.fields(i).fields) {
        fields += f.cost.empty() ? 0 : 1;
        bytes += f.cost.size() * sizeof(std::uint32_t);
      }
    }
  }
  state.counters["fields"] = static_cast<double>(fields);
  state.counters["bytes"] = static_cast<double>(bytes);
  state.SetLabel(d.label);
}

void BM_FallbackGrid(benchmark::State& state) {
  const Demo& d = demo();
  const std::shared_ptr<const Map> map = Map::build(d.data);
  const laneplan::detail::MapImpl& m = laneplan::detail::impl_of(*map);
  laneplan::detail::TiledGrid grid;
  for (auto _ : state) {
    grid = laneplan::detail::build_fallback_grid(m.static_layer, *m.network, m.options);
    benchmark::DoNotOptimize(grid.combined.tile_pointers());
  }
  state.counters["cells"] = static_cast<double>(grid.frame.width) * grid.frame.height;
  state.counters["bytes"] = static_cast<double>(grid.combined.bytes());
  state.SetLabel(d.label);
}

BENCHMARK(BM_MapBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadAndBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapBuildScaling)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PotentialMaps)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CrossingFields)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FallbackGrid)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
