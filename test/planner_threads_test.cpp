// One Map and one Planner shared by several threads give the same results as a
// single thread (queries are const; search buffers are per thread).
#include <algorithm>
#include <thread>

#include <gtest/gtest.h>

#include "laneplan/demo/garage.hpp"
#include "laneplan/demo/sampling.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

TEST(PlannerThreads, ConcurrentQueriesMatchSequential) {
  GarageSpec spec;
  spec.width = 40;
  spec.length = 60;
  spec.long_passages = 2;
  spec.cross_passages = 2;
  spec.occupancy_resolution = 0.1;
  const auto map = Map::build(generate_garage(spec));
  const Planner planner(map);
  const auto pts = sample_free_points(*map, 400, 11);
  ASSERT_EQ(pts.size(), 400u);
  std::vector<PlanResult> expected;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2)
    expected.push_back(planner.plan({pts[i].x, pts[i].y, 0}, {pts[i + 1].x, pts[i + 1].y, 0}));

  constexpr int kThreads = 4;
  const std::size_t strides[kThreads] = {1, 3, 7, 9};  // coprime to 200 queries
  std::vector<std::vector<PlanResult>> got(kThreads, std::vector<PlanResult>(expected.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      // Each thread walks the queries in a different order.
      for (std::size_t k = 0; k < expected.size(); ++k) {
        const std::size_t q = (k * strides[t] + t) % expected.size();
        got[t][q] =
            planner.plan({pts[2 * q].x, pts[2 * q].y, 0}, {pts[2 * q + 1].x, pts[2 * q + 1].y, 0});
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(got[t].size(), expected.size());
    for (std::size_t q = 0; q < expected.size(); ++q) {
      EXPECT_EQ(got[t][q].status, expected[q].status);
      EXPECT_EQ(got[t][q].length, expected[q].length);
      ASSERT_EQ(got[t][q].path.size(), expected[q].path.size());
      for (std::size_t i = 0; i < expected[q].path.size(); ++i) {
        EXPECT_EQ(got[t][q].path[i].x, expected[q].path[i].x);
        EXPECT_EQ(got[t][q].path[i].y, expected[q].path[i].y);
      }
    }
  }
}

// Intersection queries and fallbacks on a map nobody has queried yet: the
// threads race to build the crossing fields and the fallback grid (built once,
// under std::call_once) and still get the single-thread answers.
TEST(PlannerThreads, LazyGridsBuiltOnceUnderConcurrentFirstUse) {
  GarageSpec spec;
  spec.width = 40;
  spec.length = 50;
  spec.long_passages = 2;
  spec.cross_passages = 2;
  spec.occupancy_resolution = 0.1;
  const MapData data = generate_garage(spec);
  MapData closed = data;
  for (std::size_t i = 0; i < closed.lanes.size(); ++i) closed.lanes[i].closed = i % 3 != 0;
  SampleOptions inter;
  inter.passages = inter.parkings = false;
  inter.intersections = true;
  for (const MapData* d : {&data, static_cast<const MapData*>(&closed)}) {
    const auto reference = Map::build(*d);
    const auto pts = sample_free_points(*reference, 60, 5, inter);
    ASSERT_EQ(pts.size(), 60u);
    std::vector<PlanResult> expected;
    for (std::size_t i = 0; i + 1 < pts.size(); i += 2)
      expected.push_back(
          Planner(reference).plan({pts[i].x, pts[i].y, 0}, {pts[i + 1].x, pts[i + 1].y, 0}));
    if (d == &closed) {
      const auto fallbacks =
          std::count_if(expected.begin(), expected.end(),
                        [](const PlanResult& r) { return r.plan_case == PlanCase::kFallback; });
      EXPECT_GT(fallbacks, 0);  // so the fallback grid's first use races too
    }
    const auto fresh = Map::build(*d);  // nothing built on first use yet
    const Planner planner(fresh);
    constexpr int kThreads = 4;
    std::vector<std::vector<PlanResult>> got(kThreads, std::vector<PlanResult>(expected.size()));
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&, t] {
        for (std::size_t k = 0; k < expected.size(); ++k) {
          const std::size_t q = (k + 7 * t) % expected.size();
          got[t][q] = planner.plan({pts[2 * q].x, pts[2 * q].y, 0},
                                   {pts[2 * q + 1].x, pts[2 * q + 1].y, 0});
        }
      });
    }
    for (auto& th : threads) th.join();
    for (int t = 0; t < kThreads; ++t) {
      for (std::size_t q = 0; q < expected.size(); ++q) {
        EXPECT_EQ(got[t][q].status, expected[q].status);
        EXPECT_EQ(got[t][q].plan_case, expected[q].plan_case);
        EXPECT_EQ(got[t][q].cost, expected[q].cost);
        EXPECT_EQ(got[t][q].path.size(), expected[q].path.size());
      }
    }
  }
}

}  // namespace
}  // namespace laneplan
