// Route requests on the demo garage (docs/performance.md, "Requests"):
//
//   BM_Request/open      1000 fixed Case 1 queries, plan(request) without limits
//   BM_Request/closures  the same queries, each closing the lane features of three
//                        lanes of its own open route (so most are rerouted)
//   BM_Request/via       the same queries with two via-points each (three legs)
//   BM_IntersectionBlock 200 queries starting inside an intersection with a 0.4 m
//                        square blocked on the start's open grid path: the
//                        intersection's grid is copied, the blocked cells marked
//                        and one cost field run from the start for every query
//
// Every query is timed on its own, five passes, its time the minimum; the
// counters give the median, p90 and max. Grids are prepared beforehand
// (prepare_grids(map)). No assertion on time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

using laneplan::Map;
using laneplan::Planner;
using laneplan::PlanRequest;
using laneplan::Pose2;
using Clock = std::chrono::steady_clock;

constexpr int kPasses = 5;

const std::shared_ptr<const Map>& demo() { return laneplan::bench::demo_map(); }

std::string feature_of(const Map& map, laneplan::LaneIndex i) {
  const laneplan::LaneData& f = map.data().lanes[map.lane(i).source];
  return f.id.empty() ? "#" + std::to_string(f.feature_index) : f.id;
}

std::vector<Pose2> poses(const Map& map, std::size_t n, std::uint64_t seed,
                         laneplan::SampleOptions o = {}) {
  std::vector<Pose2> out;
  for (const laneplan::Point2& p : laneplan::sample_free_points(map, n, seed, o))
    out.push_back({p.x, p.y, 0});
  return out;
}

/// 1000 open queries, or with closures (three lanes of the open route) or two
/// via-points each.
std::vector<PlanRequest> requests(const std::string& kind) {
  const Map& map = *demo();
  const Planner planner(demo());
  const auto s = poses(map, 1000, 20261215), g = poses(map, 1000, 20261216);
  const auto v = poses(map, 2000, 20261217);
  std::vector<PlanRequest> out;
  for (std::size_t i = 0; i < s.size() && i < g.size(); ++i) {
    PlanRequest r;
    r.start = s[i];
    r.goal = g[i];
    if (kind == "closures") {
      const laneplan::PlanResult open = planner.plan(r.start, r.goal);
      for (std::size_t k = 1; k <= 3 && !open.lanes.empty(); ++k)
        r.closed_lanes.push_back(feature_of(map, open.lanes[open.lanes.size() * k / 4]));
    } else if (kind == "via") {
      r.via = {v[2 * i], v[2 * i + 1]};
    }
    out.push_back(r);
  }
  return out;
}

double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * sorted.size()))];
}

/// Each request's minimum over kPasses passes, microseconds.
std::vector<double> time_each(const Planner& planner, const std::vector<PlanRequest>& reqs,
                              std::size_t* ok) {
  std::vector<double> best(reqs.size(), 1e300);
  *ok = 0;
  for (int pass = 0; pass < kPasses; ++pass) {
    for (std::size_t i = 0; i < reqs.size(); ++i) {
      const auto t0 = Clock::now();
      const laneplan::PlanResult r = planner.plan(reqs[i]);
      const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      best[i] = std::min(best[i], us);
      if (pass == 0 && r.ok()) ++*ok;
      benchmark::DoNotOptimize(r.cost);
    }
  }
  std::sort(best.begin(), best.end());
  return best;
}

void report(benchmark::State& state, const std::vector<double>& sorted, std::size_t ok) {
  state.counters["median_us"] = quantile(sorted, 0.5);
  state.counters["p90_us"] = quantile(sorted, 0.9);
  state.counters["max_us"] = sorted.empty() ? 0.0 : sorted.back();
  state.counters["queries"] = static_cast<double>(sorted.size());
  state.counters["ok_share"] = sorted.empty() ? 0.0 : static_cast<double>(ok) / sorted.size();
}

void BM_Request(benchmark::State& state, const std::string& kind) {
  const std::vector<PlanRequest> reqs = requests(kind);
  const Planner planner(demo());
  std::vector<double> sorted;
  std::size_t ok = 0;
  for (auto _ : state) sorted = time_each(planner, reqs, &ok);
  report(state, sorted, ok);
}
BENCHMARK_CAPTURE(BM_Request, open, std::string("open"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Request, closures, std::string("closures"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Request, via, std::string("via"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

/// Starts inside intersections, each with a 0.4 m square on its open grid path
/// (0.9 m out of the start), so the blocked grid really is searched.
std::vector<PlanRequest> blocked_requests() {
  const Map& map = *demo();
  laneplan::SampleOptions inside;
  inside.passages = inside.parkings = false;
  inside.intersections = true;
  const auto s = poses(map, 400, 20261218, inside), g = poses(map, 400, 20261219);
  const Planner planner(demo());
  std::vector<PlanRequest> out;
  for (std::size_t i = 0; i < s.size() && i < g.size() && out.size() < 200; ++i) {
    const laneplan::PlanResult open = planner.plan(s[i], g[i]);
    if (!open.ok() || open.start_cut.size() < 2) continue;
    const laneplan::Point2 n = open.start_cut[1];
    const double d = std::hypot(n.x - s[i].x, n.y - s[i].y);
    if (d < 1.2) continue;
    const laneplan::Point2 c{s[i].x + (n.x - s[i].x) * 0.9 / d, s[i].y + (n.y - s[i].y) * 0.9 / d};
    PlanRequest r;
    r.start = s[i];
    r.goal = g[i];
    r.blocked = {{{c.x - 0.2, c.y - 0.2},
                  {c.x + 0.2, c.y - 0.2},
                  {c.x + 0.2, c.y + 0.2},
                  {c.x - 0.2, c.y + 0.2}}};
    out.push_back(r);
  }
  return out;
}

void BM_IntersectionBlock(benchmark::State& state) {
  const std::vector<PlanRequest> reqs = blocked_requests();
  const Planner planner(demo());
  std::vector<double> sorted;
  std::size_t ok = 0;
  for (auto _ : state) sorted = time_each(planner, reqs, &ok);
  report(state, sorted, ok);
}
BENCHMARK(BM_IntersectionBlock)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
