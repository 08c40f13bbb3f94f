// The contraction hierarchy on imported real maps (the repository's Nav2
// warehouse and depot graphs and the Lanelet2 example): on random points of every kind (Case 1,
// Case 2 and the mixed cases) it gives the cost of the plain multi-source search and of brute
// force, which do not use it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "laneplan/import.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {
namespace {

std::shared_ptr<const Map> imported(const std::string& which) {
  MapData data;
  io::Diagnostics d;
  if (which != "lanelet2") {
    d = import::import_nav2(std::string(LANEPLAN_SOURCE_DIR "/data/nav2/") + which + ".geojson", {},
                            data);
  } else {
    import::Lanelet2Options o;
    o.origin_lat = 49.0;  // the example's origin (data/lanelet2/README.md)
    o.origin_lon = 8.4;
    d = import::import_lanelet2(LANEPLAN_SOURCE_DIR "/data/lanelet2/mapping_example.osm", o, data);
  }
  for (const auto& x : d) EXPECT_NE(x.severity, io::Severity::kError) << x.message;
  return Map::build(std::move(data));
}

PlanResult plan(const std::shared_ptr<const Map>& map, SearchMode mode, Point2 s, Point2 g) {
  PlannerOptions o;
  o.mode = mode;
  o.fallback = false;  // the network's answer, not the grid's
  return Planner(map, o).plan({s.x, s.y, 0}, {g.x, g.y, 0});
}

class HierarchyOnRealMaps : public ::testing::TestWithParam<const char*> {};

TEST_P(HierarchyOnRealMaps, EveryCaseCostsWhatThePlainSearchesCost) {
  const auto map = imported(GetParam());
  // Points on random lanes (the lanes are where a route graph's robots are):
  // on passages and inside intersections alike.
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> lane(0, map->lane_count() - 1);
  std::uniform_real_distribution<double> t(0.0, 1.0);
  auto on_lane = [&] {
    const Lane& l = map->lane(static_cast<LaneIndex>(lane(rng)));
    const double u = t(rng);
    return Point2{l.start.x + u * (l.end.x - l.start.x), l.start.y + u * (l.end.y - l.start.y)};
  };
  std::vector<Point2> a, b;
  for (int i = 0; i < 300; ++i) {
    a.push_back(on_lane());
    b.push_back(on_lane());
  }
  std::map<PlanCase, int> cases;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const PlanResult h = plan(map, SearchMode::kHierarchy, a[i], b[i]);
    for (SearchMode m : {SearchMode::kMultiSource, SearchMode::kBruteForce}) {
      const PlanResult p = plan(map, m, a[i], b[i]);
      ASSERT_EQ(h.status, p.status) << i << " " << to_string(m) << ": " << h.message;
      if (!h.ok()) continue;
      EXPECT_NEAR(h.cost, p.cost, 1e-9 * std::max(1.0, p.cost)) << i << " " << to_string(m);
      EXPECT_EQ(h.plan_case, p.plan_case);
    }
    if (h.ok()) ++cases[h.plan_case];
  }
  for (const auto& [c, n] : cases)
    std::cout << GetParam() << " " << to_string(c) << ": " << n << "\n";
  // Teeth: every case that searches the lane graph was planned.
  for (PlanCase c : {PlanCase::kCase1, PlanCase::kCase2, PlanCase::kPassageToIntersection,
                     PlanCase::kIntersectionToPassage})
    EXPECT_GT(cases[c], 0) << to_string(c);
}

INSTANTIATE_TEST_SUITE_P(Imported, HierarchyOnRealMaps,
                         ::testing::Values("warehouse_graph", "depot_graph", "lanelet2"));

}  // namespace
}  // namespace laneplan
