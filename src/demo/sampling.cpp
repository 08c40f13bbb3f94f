#include "laneplan/demo/sampling.hpp"

#include <random>

namespace laneplan {

std::vector<Point2> sample_free_points(const Map& map, std::size_t n, std::uint64_t seed,
                                       const SampleOptions& o) {
  auto wanted = [&](AreaKind k) {
    return (k == AreaKind::kPassage && o.passages) || (k == AreaKind::kParking && o.parkings) ||
           (k == AreaKind::kIntersection && o.intersections);
  };
  // Areas weighted by bounding-box size, so the draw is uniform over their union.
  std::vector<Bounds2> boxes;
  std::vector<double> weights;
  for (const AreaData& a : map.data().areas) {
    if (!wanted(a.kind)) continue;
    for (const PolygonData& p : a.polygons) {
      Bounds2 b;
      for (const Point2& q : p.outer) b.extend(q);
      boxes.push_back(b);
      weights.push_back((b.max_x - b.min_x) * (b.max_y - b.min_y));
    }
  }
  std::vector<Point2> out;
  if (boxes.empty()) return out;
  std::mt19937_64 rng(seed);
  std::discrete_distribution<std::size_t> pick(weights.begin(), weights.end());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    bool found = false;
    for (int t = 0; t < o.max_tries && !found; ++t) {
      const Bounds2& b = boxes[pick(rng)];
      const Point2 p{b.min_x + unit(rng) * (b.max_x - b.min_x),
                     b.min_y + unit(rng) * (b.max_y - b.min_y)};
      if (map.static_cell(p) != StaticCell::kFree) continue;
      const auto area = map.locate(p);
      if (!area || !wanted(area->kind)) continue;
      out.push_back(p);
      found = true;
    }
    if (!found) break;
  }
  return out;
}

}  // namespace laneplan
