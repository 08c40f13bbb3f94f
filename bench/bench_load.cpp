// Loading a semantic GeoJSON of 10^6 features (issue: "loads, or is refused,
// within seconds; no quadratic path"): io::load_map on a generated file of
// 250 000 passages and 750 000 lanes, then the same file with a grid_resolution
// whose static layer is above the cell limit, which must be refused (MapError)
// after the same reading. Numbers go in docs/performance.md.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kFeatures = 1'000'000;

/// Feature i of a 1000-wide grid of 10 m cells: every fourth a square passage,
/// the others a lane across the cell.
void write_feature(std::ofstream& out, int i) {
  const int x = (i % 1000) * 10, y = (i / 1000) * 10;
  if (i % 4 == 0) {
    out << R"({"type":"Feature","properties":{"kind":"passage","id":"P)" << i
        << R"("},"geometry":{"type":"Polygon","coordinates":[[[)" << x << ',' << y << "],[" << x + 8
        << ',' << y << "],[" << x + 8 << ',' << y + 8 << "],[" << x << ',' << y + 8 << "],[" << x
        << ',' << y << "]]]}}";
  } else {
    out << R"({"type":"Feature","properties":{"kind":"lane","id":"L)" << i
        << R"("},"geometry":{"type":"LineString","coordinates":[[)" << x << ',' << y + 0.5 << "],["
        << x + 8 << ',' << y + 0.5 << "]]}}";
  }
}

/// The folder with million.geojson and two manifests, written once per run.
fs::path million_map() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / "laneplan_bench_load";
    fs::create_directories(d);
    std::ofstream geo(d / "million.geojson");
    geo << R"({"type":"FeatureCollection","features":[)";
    for (int i = 0; i < kFeatures; ++i) {
      if (i > 0) geo << ",\n";
      write_feature(geo, i);
    }
    geo << "]}\n";
    // 10 km square: 10^8 cells at 1 m (loads), 4 * 10^10 at the default 5 cm (refused).
    std::ofstream(d / "loads.yaml")
        << "laneplan_map: 1\nsemantic: million.geojson\nparameters:\n  grid_resolution: 1\n";
    std::ofstream(d / "refused.yaml") << "laneplan_map: 1\nsemantic: million.geojson\n";
    return d;
  }();
  return dir;
}

double peak_rss_mb() {
  rusage usage{};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? static_cast<double>(usage.ru_maxrss) / 1024.0 : 0;
}

void BM_LoadMillionFeatures(benchmark::State& state) {
  const std::string manifest = (million_map() / "loads.yaml").string();
  for (auto _ : state) {
    const laneplan::MapData data = laneplan::io::load_map(manifest);
    if (data.lanes.size() + data.areas.size() != kFeatures) state.SkipWithError("lost features");
  }
  state.counters["file_MB"] =
      static_cast<double>(fs::file_size(million_map() / "million.geojson")) / 1e6;
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

void BM_RefuseMillionFeaturesAtFineResolution(benchmark::State& state) {
  const std::string manifest = (million_map() / "refused.yaml").string();
  for (auto _ : state) {
    try {
      laneplan::io::load_map(manifest);
      state.SkipWithError("loaded, but its static layer is above the cell limit");
    } catch (const laneplan::MapError&) {
    }
  }
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

}  // namespace

BENCHMARK(BM_LoadMillionFeatures)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_RefuseMillionFeaturesAtFineResolution)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3);

BENCHMARK_MAIN();
