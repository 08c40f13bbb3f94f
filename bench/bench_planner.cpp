// Case 1 query benchmarks (see bench/README.md).
//
//   BM_Case1Query/<mode>              plan() round robin over 1000 fixed random
//                                     queries; time per query = mean
//   BM_Case1QueryDistribution/<mode>  every one of the 1000 queries timed on its own;
//                                     median/p90/p99/max as counters
//   BM_Case1QueryScaling/<k>          the same on generated garages k times wider and
//                                     longer (k = 1, 2, 4)
//   BM_CombinationDistribution/<combination>/<exact|piecewise|exact/grid_only>
//                                     1000 queries with start and/or goal inside
//                                     intersections: case2,
//                                     passage_to_intersection, intersection_to_passage,
//                                     same_intersection; grids prepared beforehand
//                                     (prepare_grids(map), timed in bench_map)
//   BM_FallbackDistribution           100 passage queries on the demo garage with every
//                                     lane closed: each one planned on the whole-map grid
//
// The queries are start/goal pairs drawn with sample_free_points (passages and
// parking areas, fixed seeds), so every run and every mode plans the same queries.
// No assertion on time anywhere: the figures are for the README and for people.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_common.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/io.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

using laneplan::Map;
using laneplan::PlannerOptions;
using laneplan::PlanResult;
using laneplan::PlanStatus;
using laneplan::Pose2;
using laneplan::SearchMode;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kQueries = 1000;
constexpr std::uint64_t kStartSeed = 20240601;
constexpr std::uint64_t kGoalSeed = 20240602;
/// Timing passes of the distribution benchmarks; a query's time is its minimum.
constexpr int kPasses = 5;

using laneplan::bench::kDemoManifest;

struct Query {
  Pose2 start;
  Pose2 goal;
};

/// A built map, its fixed queries and where it came from.
struct Scene {
  std::shared_ptr<const Map> map;
  std::vector<Query> queries;
  std::string label;
};

bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

std::vector<Query> draw_queries(const Map& map) {
  laneplan::SampleOptions o;  // passages + parking areas
  o.passages = true;
  o.parkings = true;
  o.intersections = false;
  const auto starts = laneplan::sample_free_points(map, kQueries, kStartSeed, o);
  const auto goals = laneplan::sample_free_points(map, kQueries, kGoalSeed, o);
  std::vector<Query> q;
  for (std::size_t i = 0; i < std::min(starts.size(), goals.size()); ++i) {
    q.push_back({{starts[i].x, starts[i].y, 0.0}, {goals[i].x, goals[i].y, 0.0}});
  }
  return q;
}

/// The demo garage: data/garage/garage.yaml, or the generator's default garage
/// when the file is not there (the label says which).
const Scene& demo_scene() {
  static const Scene scene = [] {
    Scene s;
    laneplan::MapData data;
    if (file_exists(kDemoManifest)) {
      data = laneplan::io::load_map(kDemoManifest);
      s.label = "demo garage (data/garage/garage.yaml)";
    } else {
      data = laneplan::generate_garage(laneplan::GarageSpec{});
      s.label = "generated GarageSpec{} (data/garage/garage.yaml missing)";
    }
    s.map = Map::build(std::move(data));
    s.queries = draw_queries(*s.map);
    return s;
  }();
  return scene;
}

using laneplan::bench::scaled_spec;

const Scene& scaled_scene(int k) {
  static std::map<int, Scene> scenes;  // benchmarks run on one thread
  auto it = scenes.find(k);
  if (it == scenes.end()) {
    Scene s;
    const laneplan::GarageSpec spec = scaled_spec(k);
    s.map = Map::build(laneplan::generate_garage(spec));
    s.queries = draw_queries(*s.map);
    char buf[160];
    std::snprintf(buf, sizeof buf, "generated %gx%g m, %d long + %d cross passages", spec.width,
                  spec.length, spec.long_passages, spec.cross_passages);
    s.label = buf;
    it = scenes.emplace(k, std::move(s)).first;
  }
  return it->second;
}

/// Queries for one start/goal combination on the demo garage.
std::vector<Query> combination_queries(const Map& map, const std::string& combination) {
  laneplan::SampleOptions inter, pass;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  const bool si = combination == "case2" || combination == "intersection_to_passage" ||
                  combination == "same_intersection";
  const bool gi = combination == "case2" || combination == "passage_to_intersection" ||
                  combination == "same_intersection";
  const std::size_t n = combination == "same_intersection" ? 20 * kQueries : kQueries;
  const auto starts = laneplan::sample_free_points(map, n, kStartSeed + 7, si ? inter : pass);
  const auto goals = laneplan::sample_free_points(map, n, kGoalSeed + 7, gi ? inter : pass);
  std::vector<Query> q;
  for (std::size_t i = 0; i < std::min(starts.size(), goals.size()) && q.size() < kQueries; ++i) {
    const auto as = map.locate(starts[i]), ag = map.locate(goals[i]);
    const bool same = as && ag && as->index == ag->index;
    if (combination == "same_intersection" ? !same : (combination == "case2" && same)) continue;
    q.push_back({{starts[i].x, starts[i].y, 0.0}, {goals[i].x, goals[i].y, 0.0}});
  }
  return q;
}

/// Quantile q in [0, 1] of sorted values, linear between closest ranks.
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

/// Per-query minimum time over kPasses passes, and the statuses of one pass.
struct Distribution {
  std::vector<double> us;  ///< per query, microseconds
  std::vector<PlanStatus> status;
  std::vector<double> length;                         ///< metres, 0 unless ok
  double mapping_us = 0, search_us = 0, path_us = 0;  ///< medians of plan()'s own timing
};

Distribution measure(const laneplan::Planner& planner, const std::vector<Query>& queries) {
  Distribution d;
  const std::size_t n = queries.size();
  d.us.assign(n, 1e300);
  d.status.resize(n);
  d.length.assign(n, 0.0);
  std::vector<double> mapping(n), search(n), path(n);
  // One untimed pass first: thread-local buffers, caches.
  for (const Query& q : queries) benchmark::DoNotOptimize(planner.plan(q.start, q.goal));
  for (int pass = 0; pass < kPasses; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto t0 = Clock::now();
      PlanResult r = planner.plan(queries[i].start, queries[i].goal);
      const auto t1 = Clock::now();
      benchmark::DoNotOptimize(r);
      const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
      if (us < d.us[i]) {
        d.us[i] = us;
        mapping[i] = r.timing.mapping_us;
        search[i] = r.timing.search_us;
        path[i] = r.timing.path_us;
      }
      d.status[i] = r.status;
      d.length[i] = r.ok() ? r.length : 0.0;
    }
  }
  for (auto* v : {&mapping, &search, &path}) std::sort(v->begin(), v->end());
  d.mapping_us = quantile(mapping, 0.5);
  d.search_us = quantile(search, 0.5);
  d.path_us = quantile(path, 0.5);
  return d;
}

/// Counters and manual time of a distribution benchmark. The iteration time is
/// the median query time, so the Time column reads as "median per query".
void report(benchmark::State& state, const Distribution& d, const Map& map) {
  std::vector<double> sorted = d.us;
  std::sort(sorted.begin(), sorted.end());
  const double median = quantile(sorted, 0.5);
  state.SetIterationTime(median * 1e-6);
  state.counters["median_us"] = median;
  state.counters["p90_us"] = quantile(sorted, 0.9);
  state.counters["p99_us"] = quantile(sorted, 0.99);
  state.counters["max_us"] = sorted.empty() ? 0.0 : sorted.back();
  double sum = 0;
  for (double v : sorted) sum += v;
  state.counters["mean_us"] = sorted.empty() ? 0.0 : sum / static_cast<double>(sorted.size());
  state.counters["mapping_med_us"] = d.mapping_us;
  state.counters["search_med_us"] = d.search_us;
  state.counters["path_med_us"] = d.path_us;
  state.counters["queries"] = static_cast<double>(d.us.size());
  state.counters["lanes"] = static_cast<double>(map.lane_count());
  std::map<std::string, int> by_status;
  for (PlanStatus s : d.status) ++by_status[laneplan::to_string(s)];
  const double n = std::max<std::size_t>(1, d.status.size());
  state.counters["ok_share"] = by_status["ok"] / n;
  // Mean length of the ok paths: the same in every mode (all three are exact).
  double length = 0;
  for (double l : d.length) length += l;
  state.counters["mean_length_m"] = by_status["ok"] > 0 ? length / by_status["ok"] : 0.0;
  // The other statuses, as counts (only those that occur).
  for (const auto& [name, count] : by_status) {
    if (name != "ok" && count > 0) state.counters["n_" + name] = count;
  }
}

void BM_Case1Query(benchmark::State& state, SearchMode mode) {
  const Scene& scene = demo_scene();
  if (scene.queries.empty()) {
    state.SkipWithError("no free points to draw queries from");
    return;
  }
  PlannerOptions options;
  options.mode = mode;
  const laneplan::Planner planner(scene.map, options);
  std::size_t next = 0, ok = 0, planned = 0;
  for (auto _ : state) {
    const Query& q = scene.queries[next];
    PlanResult r = planner.plan(q.start, q.goal);
    benchmark::DoNotOptimize(r);
    if (r.ok()) ++ok;
    ++planned;
    if (++next == scene.queries.size()) next = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetLabel(scene.label);
  state.counters["ok_share"] = planned ? static_cast<double>(ok) / planned : 0.0;
  state.counters["lanes"] = static_cast<double>(scene.map->lane_count());
  state.counters["queries"] = static_cast<double>(scene.queries.size());
}

void BM_Case1QueryDistribution(benchmark::State& state, SearchMode mode) {
  const Scene& scene = demo_scene();
  if (scene.queries.empty()) {
    state.SkipWithError("no free points to draw queries from");
    return;
  }
  PlannerOptions options;
  options.mode = mode;
  const laneplan::Planner planner(scene.map, options);
  Distribution d;
  for (auto _ : state) d = measure(planner, scene.queries);
  report(state, d, *scene.map);
  state.SetLabel(scene.label);
}

void BM_Case1QueryScaling(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const Scene& scene = scaled_scene(k);
  if (scene.queries.empty()) {
    state.SkipWithError("no free points to draw queries from");
    return;
  }
  const laneplan::Planner planner(scene.map);
  Distribution d;
  for (auto _ : state) d = measure(planner, scene.queries);
  report(state, d, *scene.map);
  state.SetLabel(scene.label);
}

void BM_CombinationDistribution(benchmark::State& state, std::string combination,
                                laneplan::IntersectionMode mode, bool line_of_sight) {
  const Scene& scene = demo_scene();
  laneplan::prepare_grids(*scene.map);
  static std::map<std::string, std::vector<Query>> cache;
  auto it = cache.find(combination);
  if (it == cache.end())
    it = cache.emplace(combination, combination_queries(*scene.map, combination)).first;
  if (it->second.empty()) {
    state.SkipWithError("no queries for this combination");
    return;
  }
  PlannerOptions options;
  options.intersection_mode = mode;
  options.line_of_sight = line_of_sight;
  const laneplan::Planner planner(scene.map, options);
  Distribution d;
  for (auto _ : state) d = measure(planner, it->second);
  report(state, d, *scene.map);
  double cost = 0;
  int ok = 0;
  for (const Query& q : it->second) {
    const PlanResult r = planner.plan(q.start, q.goal);
    if (r.ok()) {
      cost += r.cost;
      ++ok;
    }
  }
  state.counters["mean_cost"] = ok ? cost / ok : 0.0;
  state.SetLabel(scene.label);
}

void BM_FallbackDistribution(benchmark::State& state) {
  static const Scene scene = [] {
    Scene s;
    laneplan::MapData data = file_exists(kDemoManifest)
                                 ? laneplan::io::load_map(kDemoManifest)
                                 : laneplan::generate_garage(laneplan::GarageSpec{});
    for (laneplan::LaneData& l : data.lanes) l.closed = true;
    s.map = Map::build(std::move(data));
    laneplan::prepare_grids(*s.map);
    s.queries = draw_queries(*s.map);
    s.queries.resize(std::min<std::size_t>(s.queries.size(), 100));
    s.label = "demo garage, every lane closed";
    return s;
  }();
  const laneplan::Planner planner(scene.map);
  Distribution d;
  for (auto _ : state) d = measure(planner, scene.queries);
  report(state, d, *scene.map);
  state.SetLabel(scene.label);
}

const int registered = [] {
  for (const char* c :
       {"case2", "passage_to_intersection", "intersection_to_passage", "same_intersection"}) {
    for (laneplan::IntersectionMode m :
         {laneplan::IntersectionMode::kExact, laneplan::IntersectionMode::kPiecewise}) {
      benchmark::RegisterBenchmark(
          (std::string("BM_CombinationDistribution/") + c + "/" + laneplan::to_string(m)).c_str(),
          BM_CombinationDistribution, std::string(c), m, true)
          ->Unit(benchmark::kMicrosecond)
          ->UseManualTime()
          ->Iterations(1);
    }
    // The grid paths alone (PlannerOptions::line_of_sight off), for the ratio.
    benchmark::RegisterBenchmark(
        (std::string("BM_CombinationDistribution/") + c + "/exact/grid_only").c_str(),
        BM_CombinationDistribution, std::string(c), laneplan::IntersectionMode::kExact, false)
        ->Unit(benchmark::kMicrosecond)
        ->UseManualTime()
        ->Iterations(1);
  }
  benchmark::RegisterBenchmark("BM_FallbackDistribution", BM_FallbackDistribution)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime()
      ->Iterations(1);
  for (SearchMode m : {SearchMode::kHierarchy, SearchMode::kMultiSource,
                       SearchMode::kBranchAndBound, SearchMode::kBruteForce}) {
    benchmark::RegisterBenchmark((std::string("BM_Case1Query/") + laneplan::to_string(m)).c_str(),
                                 BM_Case1Query, m)
        ->Unit(benchmark::kMicrosecond);
  }
  for (SearchMode m : {SearchMode::kHierarchy, SearchMode::kMultiSource,
                       SearchMode::kBranchAndBound, SearchMode::kBruteForce}) {
    benchmark::RegisterBenchmark(
        (std::string("BM_Case1QueryDistribution/") + laneplan::to_string(m)).c_str(),
        BM_Case1QueryDistribution, m)
        ->Unit(benchmark::kMicrosecond)
        ->UseManualTime()
        ->Iterations(1);
  }
  benchmark::RegisterBenchmark("BM_Case1QueryScaling", BM_Case1QueryScaling)
      ->Arg(1)
      ->Arg(2)
      ->Arg(4)
      ->Unit(benchmark::kMicrosecond)
      ->UseManualTime()
      ->Iterations(1);
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
