// Coverage on the demo garage (docs/performance.md, "Coverage"):
//
//   BM_LaneTour/passages   the tour of every passage lane (plan_lane_tour)
//   BM_LaneTour/all        the tour of every lane
//   BM_LaneTourTurned/0,1  the passage tour of generated garages turned by 30
//                          degrees: 3 x 4 blocks (188 required), 11 x 6 (1028)
//   BM_LaneTourFromStart   the passage tour from (8.3, 20), legs included
//   BM_Mission/parking     every parking area (40) swept at W = 0.7 m, auto angle,
//                          as one mission from (8.3, 20) and back (order by
//                          insertion moves: beyond the exact limit of 12)
//   BM_Mission/twelve      the first 12 parking areas, order exact (DP)
//
// Grids are prepared beforehand (prepare_grids(map)). Counters: the tour's
// length, bound and gap; the mission's coverage and transit. No assertion on time.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_common.hpp"
#include "laneplan/coverage.hpp"
#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/transform.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace {

using laneplan::Map;
using laneplan::Planner;

const std::shared_ptr<const Map>& demo() { return laneplan::bench::demo_map(); }

void tour(benchmark::State& state, laneplan::LaneTourOptions o) {
  const Planner planner(demo());
  laneplan::LaneTour t;
  for (auto _ : state) {
    t = laneplan::plan_lane_tour(planner, o);
    benchmark::DoNotOptimize(t.path.data());
  }
  state.counters["length_m"] = t.length;
  state.counters["bound"] = t.bound;
  state.counters["balance_bound"] = t.balance_bound;
  state.counters["gap"] = t.gap;
  state.counters["parts"] = static_cast<double>(t.parts);
  state.counters["required"] = static_cast<double>(t.required);
}

void BM_LaneTour(benchmark::State& state) {
  laneplan::LaneTourOptions o;
  o.lanes = state.range(0) == 0 ? laneplan::TourLanes::kPassages : laneplan::TourLanes::kAll;
  state.SetLabel(laneplan::to_string(o.lanes));
  tour(state, o);
}
BENCHMARK(BM_LaneTour)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// Generated garages turned by 30 degrees (no occupancy image, which cannot be
/// turned): 3 x 4 blocks (188 required lanes) and 11 x 6 blocks (1028).
std::shared_ptr<const Map> turned_garage(int size) {
  laneplan::GarageSpec spec;
  spec.occupancy_resolution = 0;
  if (size == 0) {
    spec.long_passages = 4, spec.cross_passages = 5, spec.length = 170;
  } else {
    spec.long_passages = 12, spec.cross_passages = 7, spec.width = 225, spec.length = 300;
  }
  laneplan::RigidMotion turn;
  turn.angle = 30.0 * 3.14159265358979323846 / 180.0;
  return Map::build(laneplan::transformed(laneplan::generate_garage(spec), turn));
}

void BM_LaneTourTurned(benchmark::State& state) {
  const Planner planner(turned_garage(static_cast<int>(state.range(0))));
  laneplan::LaneTour t;
  for (auto _ : state) {
    t = laneplan::plan_lane_tour(planner, laneplan::LaneTourOptions{});
    benchmark::DoNotOptimize(t.path.data());
  }
  state.counters["tour_cost"] = t.tour_cost;
  state.counters["bound"] = t.bound;
  state.counters["balance_bound"] = t.balance_bound;
  state.counters["parts"] = static_cast<double>(t.parts);
  state.counters["required"] = static_cast<double>(t.required);
}
BENCHMARK(BM_LaneTourTurned)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_LaneTourFromStart(benchmark::State& state) {
  laneplan::LaneTourOptions o;
  o.start = laneplan::Pose2{8.3, 20.0, 0};
  tour(state, o);
}
BENCHMARK(BM_LaneTourFromStart)->Unit(benchmark::kMillisecond);

void BM_Mission(benchmark::State& state) {
  const Planner planner(demo());
  laneplan::MissionOptions o;
  for (const laneplan::AreaData& a : demo()->data().areas)
    if (a.kind == laneplan::AreaKind::kParking) o.areas.push_back(a.id);
  if (state.range(0) > 0) o.areas.resize(static_cast<std::size_t>(state.range(0)));
  o.start = laneplan::Pose2{8.3, 20.0, 0};
  state.SetLabel(std::to_string(o.areas.size()) + " areas");
  laneplan::Mission m;
  for (auto _ : state) {
    m = laneplan::plan_mission(planner, o);
    benchmark::DoNotOptimize(m.path.data());
  }
  state.counters["coverage"] = m.coverage;
  state.counters["sweep_m"] = m.sweep_length;
  state.counters["transit_m"] = m.transit_length;
  state.counters["turns"] = m.turns;
}
BENCHMARK(BM_Mission)->Arg(0)->Arg(12)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
