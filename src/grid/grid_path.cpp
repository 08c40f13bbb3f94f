#include "grid/grid_path.hpp"

#include <cmath>
#include <limits>

#include "core/geometry.hpp"
#include "grid/grid_search.hpp"

namespace laneplan::detail {

double polyline_cost(const PotentialMap& map, const std::vector<Point2>& points, double weight) {
  double sum = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k)
    sum += segment_cost(map, points[k - 1], points[k], weight);
  return sum;
}

namespace {

template <typename Map>
std::vector<Point2> staircase_on(const Map& map, const std::vector<std::int32_t>& cells,
                                 Point2 from, Point2 to) {
  std::vector<Point2> raw;
  raw.reserve(cells.size() + 2);
  raw.push_back(from);
  const GridFrame& f = frame_of(map);
  for (std::int32_t i : cells) raw.push_back(f.cell_centre(i % f.width, i / f.width));
  raw.push_back(to);
  return raw;
}

template <typename Map>
std::vector<Point2> smooth_on(const Map& map, const std::vector<std::int32_t>& cells, Point2 from,
                              Point2 to, double weight,
                              const std::function<bool(Point2, Point2)>& also_free) {
  const std::vector<Point2> raw = staircase_on(map, cells, from, to);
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

}  // namespace

std::vector<Point2> staircase(const PotentialMap& map, const std::vector<std::int32_t>& cells,
                              Point2 from, Point2 to) {
  return staircase_on(map, cells, from, to);
}

std::vector<Point2> smooth_cells(const PotentialMap& map, const std::vector<std::int32_t>& cells,
                                 Point2 from, Point2 to, double weight,
                                 const std::function<bool(Point2, Point2)>& also_free) {
  return smooth_on(map, cells, from, to, weight, also_free);
}

std::vector<Point2> smooth_cells(const TiledGrid& map, const std::vector<std::int32_t>& cells,
                                 Point2 from, Point2 to, double weight,
                                 const std::function<bool(Point2, Point2)>& also_free) {
  return smooth_on(map, cells, from, to, weight, also_free);
}

std::vector<Point2> blend_into(const PotentialMap& map, const std::vector<Point2>& poly, Point2 dir,
                               double weight, double budget,
                               const std::function<bool(Point2, Point2)>& also_free,
                               double max_blend, double step) {
  if (poly.size() < 2) return poly;
  const Point2 c = poly.back();
  // The last non-zero piece decides the arrival direction.
  std::size_t k = poly.size() - 1;
  while (k > 0 && distance(poly[k - 1], c) == 0.0) --k;
  if (k == 0) return poly;
  const Point2 last = poly[k - 1];
  const double arrive = std::atan2(c.y - last.y, c.x - last.x);
  const double want = std::atan2(dir.y, dir.x);
  double turn = std::fabs(arrive - want);
  if (turn > M_PI) turn = 2 * M_PI - turn;
  if (turn < 1e-3) return poly;
  double total = 0.0;
  for (std::size_t i = 1; i < poly.size(); ++i) total += distance(poly[i - 1], poly[i]);
  for (double len = std::min(max_blend, 0.5 * total); len >= 4 * step; len *= 0.5) {
    // B: the point at arc length `len` before C, and the polyline up to it.
    std::vector<Point2> head;
    double left = len;
    std::size_t i = poly.size() - 1;
    Point2 b = c, tangent{0, 0};
    while (i > 0) {
      const double d = distance(poly[i - 1], poly[i]);
      if (d >= left && d > 0) {
        const double f = left / d;
        b = {poly[i].x + f * (poly[i - 1].x - poly[i].x),
             poly[i].y + f * (poly[i - 1].y - poly[i].y)};
        tangent = {(poly[i].x - poly[i - 1].x) / d, (poly[i].y - poly[i - 1].y) / d};
        break;
      }
      left -= d;
      --i;
    }
    if (i == 0) continue;
    head.assign(poly.begin(), poly.begin() + static_cast<std::ptrdiff_t>(i));
    if (distance(head.back(), b) > 0) head.push_back(b);
    // Cubic Bezier B -> C: control points a third of the chord along each tangent.
    const double h = distance(b, c) / 3.0;
    const Point2 p1{b.x + h * tangent.x, b.y + h * tangent.y};
    const Point2 p2{c.x - h * dir.x, c.y - h * dir.y};
    const int n = std::max(4, static_cast<int>(std::ceil(len / step)));
    std::vector<Point2> out = head;
    bool ok = true;
    for (int s = 1; s <= n && ok; ++s) {
      const double t = static_cast<double>(s) / n, u = 1 - t;
      const Point2 q = s == n ? c
                              : Point2{u * u * u * b.x + 3 * u * u * t * p1.x +
                                           3 * u * t * t * p2.x + t * t * t * c.x,
                                       u * u * u * b.y + 3 * u * u * t * p1.y +
                                           3 * u * t * t * p2.y + t * t * t * c.y};
      ok = segment_passable(map, out.back(), q) && also_free(out.back(), q);
      out.push_back(q);
    }
    if (ok && polyline_cost(map, out, weight) <= budget) return out;
  }
  return poly;
}

}  // namespace laneplan::detail
