// The bucket grid Map::build uses to find the lanes near each intersection: the
// answer always contains every lane whose bounding box meets the query box (it may
// contain more), whatever the signs and sizes involved.
#include "map/lane_buckets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace laneplan::detail {
namespace {

Lane make_lane(Point2 a, Point2 b) {
  Lane l;
  l.start = a;
  l.end = b;
  return l;
}

bool box_meets(const Lane& l, double x0, double y0, double x1, double y1) {
  return std::max(l.start.x, l.end.x) >= x0 && std::min(l.start.x, l.end.x) <= x1 &&
         std::max(l.start.y, l.end.y) >= y0 && std::min(l.start.y, l.end.y) <= y1;
}

TEST(LaneBuckets, ContainsEveryLaneWhoseBoxMeetsTheQuery) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-300, 300), len(-30, 30), size(0, 50);
  std::vector<Lane> lanes;
  for (int i = 0; i < 400; ++i) {
    const Point2 a{pos(rng), pos(rng)};
    lanes.push_back(make_lane(a, {a.x + len(rng), a.y + len(rng)}));
  }
  // Long lanes across the whole area, and one far out.
  lanes.push_back(make_lane({-1e4, -1e4}, {1e4, 1e4}));
  lanes.push_back(make_lane({-5e3, 20}, {5e3, 20}));
  lanes.push_back(make_lane({9e5, -9e5}, {9e5 + 1, -9e5}));
  const LaneBuckets buckets(lanes, 8.0);
  for (int q = 0; q < 300; ++q) {
    const double x0 = pos(rng), y0 = pos(rng), x1 = x0 + size(rng), y1 = y0 + size(rng);
    const std::vector<std::size_t> got = buckets.query(x0, y0, x1, y1);
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end());
    for (std::size_t i = 0; i < lanes.size(); ++i) {
      if (box_meets(lanes[i], x0, y0, x1, y1)) {
        EXPECT_TRUE(std::binary_search(got.begin(), got.end(), i)) << q << " lane " << i;
      }
    }
  }
  // A box far larger than the filled buckets: every lane.
  EXPECT_EQ(buckets.query(-1e6, -1e6, 1e6, 1e6).size(), lanes.size());
  // An empty box: only the lanes kept out of the buckets.
  EXPECT_LE(buckets.query(1, 1, 0, 0).size(), 2u);
}

}  // namespace
}  // namespace laneplan::detail
