#include "grid_path.hpp"

#include <cmath>
#include <limits>

#include "grid_search.hpp"

namespace laneplan::detail {

double polyline_cost(const PotentialMap& map, const std::vector<Point2>& points, double weight) {
  double sum = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
    sum += segment_cost(map, points[k - 1], points[k], weight);
  return sum;
}

std::vector<Point2> smooth_cells(const PotentialMap& map, const std::vector<std::int32_t>& cells,
                                 Point2 from, Point2 to, double weight,
                                 const std::function<bool(Point2, Point2)>& also_free) {
  std::vector<Point2> raw;
  raw.reserve(cells.size() + 2);
  raw.push_back(from);
  for (std::int32_t i : cells) raw.push_back(map.cell_centre(i % map.width, i / map.width));
  raw.push_back(to);
  // Prefix sums of the staircase's cost: prefix[j] - prefix[i] is the stretch i..j.
  std::vector<double> prefix(raw.size(), 0.0);
  for (std::size_t k = 1; k < raw.size(); ++k)
    prefix[k] = prefix[k - 1] + segment_cost(map, raw[k - 1], raw[k], weight);
  // A shortcut may cost a rounding error more than the stretch it replaces.
  constexpr double kSlack = 1e-9;
  std::vector<Point2> out;
  out.push_back(from);
  std::size_t i = 0;
  const std::size_t last = raw.size() - 1;
  while (i < last) {
    std::size_t best = i + 1;
    for (std::size_t j = i + 2; j <= last; ++j) {
      const Point2 a = raw[i], b = raw[j];
      if (!segment_passable(map, a, b) || !also_free(a, b)) break;
      if (segment_cost(map, a, b, weight) > prefix[j] - prefix[i] + kSlack) break;
      best = j;
    }
    // Drop zero-length pieces (from == first centre, to == last centre).
    const Point2 p = raw[best];
    if (p.x != out.back().x || p.y != out.back().y) out.push_back(p);
    i = best;
  }
  if (out.size() == 1) out.push_back(to);
  return out;
}

}  // namespace laneplan::detail
