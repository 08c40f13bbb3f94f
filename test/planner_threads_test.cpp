// One Map and one Planner shared by several threads give the same results as a
// single thread (queries are const; search buffers are per thread).
#include <thread>

#include <gtest/gtest.h>

#include "laneplan/garage.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/sampling.hpp"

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

}  // namespace
}  // namespace laneplan
