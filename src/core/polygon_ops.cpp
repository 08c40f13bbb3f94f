#include "core/polygon_ops.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace laneplan::detail {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

// Consecutive repeats removed, so that a repeated closing vertex does not make an
// otherwise simple ring fail is_simple().
Polygon to_polygon(const Ring& ring) {
  Polygon polygon;
  for (const Point2& p : ring) {
    const Kernel::Point_2 q(p.x, p.y);
    if (polygon.is_empty() || polygon.vertex(polygon.size() - 1) != q) polygon.push_back(q);
  }
  while (polygon.size() > 1 && polygon.vertex(0) == polygon.vertex(polygon.size() - 1)) {
    polygon.erase(polygon.vertices_end() - 1);
  }
  return polygon;
}

Ring to_ring(const Polygon& polygon) {
  Ring ring;
  ring.reserve(polygon.size());
  for (auto it = polygon.vertices_begin(); it != polygon.vertices_end(); ++it) {
    ring.push_back({CGAL::to_double(it->x()), CGAL::to_double(it->y())});
  }
  return ring;
}

// The simple polygons of areas, oriented as CGAL wants them; the rest left out.
std::vector<PolygonWithHoles> to_polygons(const AreaSet& areas) {
  std::vector<PolygonWithHoles> out;
  for (const PolygonData& data : areas) {
    Polygon outer = to_polygon(data.outer);
    if (outer.size() < 3 || !outer.is_simple()) continue;
    if (outer.is_clockwise_oriented()) outer.reverse_orientation();
    PolygonWithHoles polygon(outer);
    for (const Ring& hole_ring : data.holes) {
      Polygon hole = to_polygon(hole_ring);
      if (hole.size() < 3 || !hole.is_simple()) continue;
      if (hole.is_counterclockwise_oriented()) hole.reverse_orientation();
      polygon.add_hole(hole);
    }
    out.push_back(std::move(polygon));
  }
  return out;
}

PolygonSet to_set(const AreaSet& areas) {
  const std::vector<PolygonWithHoles> polygons = to_polygons(areas);
  PolygonSet set;
  set.join(polygons.begin(), polygons.end());
  return set;
}

AreaSet to_areas(const PolygonSet& set) {
  std::vector<PolygonWithHoles> polygons;
  set.polygons_with_holes(std::back_inserter(polygons));
  AreaSet out;
  out.reserve(polygons.size());
  for (const PolygonWithHoles& polygon : polygons) {
    if (polygon.is_unbounded()) continue;
    PolygonData data;
    data.outer = to_ring(polygon.outer_boundary());
    for (auto hole = polygon.holes_begin(); hole != polygon.holes_end(); ++hole) {
      data.holes.push_back(to_ring(*hole));
    }
    out.push_back(std::move(data));
  }
  return cleaned(out);
}

PolygonSet exact_union(const std::vector<Ring>& rings, std::vector<std::size_t>* rejected) {
  std::vector<Polygon> polygons;
  polygons.reserve(rings.size());
  for (std::size_t i = 0; i < rings.size(); ++i) {
    Polygon polygon = to_polygon(rings[i]);
    if (polygon.size() < 3 || !polygon.is_simple()) {
      if (rejected != nullptr) rejected->push_back(i);
      continue;
    }
    if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
    polygons.push_back(std::move(polygon));
  }
  PolygonSet set;
  // One aggregated union (a sweep over all of them) instead of joining one by one.
  set.join(polygons.begin(), polygons.end());
  return set;
}

}  // namespace

// Drops near-repeated vertices (< 1e-7 m) and spikes (the ring turning straight
// back), until none is left.
Ring clean_ring(Ring ring) {
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const std::size_t n = ring.size();
      const Point2 a = ring[(i + n - 1) % n];
      const Point2 b = ring[i];
      const Point2 c = ring[(i + 1) % n];
      const double ab = distance(a, b);
      const double bc = distance(b, c);
      const bool repeat = ab < 1e-7;
      const bool spike = std::fabs(cross(a, b, c)) <= 1e-9 * (ab + bc) &&
                         (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) < 0.0;
      if (repeat || spike) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  if (ring.size() < 3) ring.clear();
  return ring;
}

// A ring that passes a vertex twice, split there into loops.
namespace {

// True when some vertex appears twice (a sort, not a pairwise scan: rings of
// unions run to thousands of vertices).
bool has_repeated_vertex(const Ring& ring) {
  Ring sorted = ring;
  std::sort(sorted.begin(), sorted.end(),
            [](Point2 a, Point2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

}  // namespace

std::vector<Ring> split_pinches(const Ring& ring) {
  if (ring.size() < 3) return {};
  if (!has_repeated_vertex(ring)) return {ring};
  for (std::size_t i = 0; i < ring.size(); ++i) {
    for (std::size_t j = i + 1; j < ring.size(); ++j) {
      if (ring[i] != ring[j]) continue;
      Ring first(ring.begin() + static_cast<std::ptrdiff_t>(i),
                 ring.begin() + static_cast<std::ptrdiff_t>(j));
      Ring second(ring.begin() + static_cast<std::ptrdiff_t>(j), ring.end());
      second.insert(second.end(), ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(i));
      std::vector<Ring> result = split_pinches(clean_ring(first));
      for (Ring& r : split_pinches(clean_ring(second))) result.push_back(std::move(r));
      return result;
    }
  }
  return {ring};
}

Point2 centroid(const Ring& ring) {
  double a = 0.0;
  double x = 0.0;
  double y = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 p = ring[i];
    const Point2 q = ring[(i + 1) % ring.size()];
    const double w = p.x * q.y - q.x * p.y;
    a += w;
    x += (p.x + q.x) * w;
    y += (p.y + q.y) * w;
  }
  if (a == 0.0) return ring.front();
  return {x / (3.0 * a), y / (3.0 * a)};
}

AreaSet cleaned(const AreaSet& set) {
  AreaSet result;
  for (const PolygonData& polygon : set) {
    std::vector<Ring> holes;
    for (const Ring& hole : polygon.holes) {
      for (Ring& part : split_pinches(clean_ring(hole))) {
        if (is_simple(part)) holes.push_back(std::move(part));
      }
    }
    for (Ring& outer : split_pinches(clean_ring(polygon.outer))) {
      if (!is_simple(outer)) continue;
      PolygonData data;
      data.outer = std::move(outer);
      for (const Ring& hole : holes) {
        if (inside(data.outer, centroid(hole))) data.holes.push_back(hole);
      }
      result.push_back(std::move(data));
    }
  }
  return result;
}

AreaSet union_of(const std::vector<Ring>& rings, std::vector<std::size_t>* rejected) {
  return to_areas(exact_union(rings, rejected));
}

AreaSet union_minus(const std::vector<Ring>& a, const std::vector<Ring>& b) {
  PolygonSet set = exact_union(a, nullptr);
  set.difference(exact_union(b, nullptr));
  return to_areas(set);
}

AreaSet union_of_sets(const std::vector<AreaSet>& sets) {
  std::vector<PolygonWithHoles> polygons;
  for (const AreaSet& set : sets) {
    for (PolygonWithHoles& p : to_polygons(set)) polygons.push_back(std::move(p));
  }
  PolygonSet set;
  set.join(polygons.begin(), polygons.end());
  return to_areas(set);
}

bool is_simple(const Ring& ring) {
  const Polygon polygon = to_polygon(ring);
  return polygon.size() >= 3 && polygon.is_simple();
}

AreaSet difference(const AreaSet& a, const AreaSet& b) {
  PolygonSet set = to_set(a);
  set.difference(to_set(b));
  return to_areas(set);
}

AreaSet intersection(const AreaSet& a, const AreaSet& b) {
  PolygonSet set = to_set(a);
  set.intersection(to_set(b));
  return to_areas(set);
}

AreaSet join(const AreaSet& a, const AreaSet& b) {
  PolygonSet set = to_set(a);
  set.join(to_set(b));
  return to_areas(set);
}

double area_of(const AreaSet& set) {
  double total = 0.0;
  for (const PolygonData& polygon : set) {
    total += std::abs(CGAL::to_double(to_polygon(polygon.outer).area()));
    for (const Ring& hole : polygon.holes) {
      total -= std::abs(CGAL::to_double(to_polygon(hole).area()));
    }
  }
  return total;
}

Ring disc_ring(Point2 centre, double radius, int sides) {
  // Circumradius so that the edges, not the vertices, touch the circle.
  const double r = radius / std::cos(kPi / sides);
  Ring ring;
  ring.reserve(static_cast<std::size_t>(sides));
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * kPi * (i + 0.5) / sides;
    ring.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  return ring;
}

Ring corridor_ring(Point2 a, Point2 b, double width) {
  const double len = distance(a, b);
  const double nx = -(b.y - a.y) / len * width / 2.0, ny = (b.x - a.x) / len * width / 2.0;
  return {{a.x - nx, a.y - ny}, {b.x - nx, b.y - ny}, {b.x + nx, b.y + ny}, {a.x + nx, a.y + ny}};
}

}  // namespace laneplan::detail
