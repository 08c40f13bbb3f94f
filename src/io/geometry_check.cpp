// Exact geometric checks of loaded map data (CGAL Epick: exact predicates, so a
// polygon touching itself at one point is caught, not rounded away).
#include "io/geometry_check.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace laneplan::detail {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using CgalSegment = Kernel::Segment_2;
using CgalPolygon = CGAL::Polygon_2<Kernel>;

// Consecutive lane vertices closer than this are merged by Map::build.
constexpr double kNearDuplicate = 1e-3;
// Locating the crossing edges of a non-simple ring is quadratic; beyond this many
// vertices the message just says the ring is not simple.
constexpr std::size_t kMaxRingForCrossingSearch = 2000;

std::string point_text(const Point2& p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

struct Reporter {
  const std::string& file;
  io::Diagnostics& diagnostics;

  void add(io::Severity severity, long index, const std::string& id,
           const std::string& message) const {
    diagnostics.push_back({severity, file, index, id, message});
  }
};

bool all_finite(const Ring& ring) {
  return std::all_of(ring.begin(), ring.end(),
                     [](const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); });
}

std::size_t distinct_count(Ring points) {
  std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  return static_cast<std::size_t>(std::unique(points.begin(), points.end()) - points.begin());
}

CgalPolygon to_cgal(const Ring& ring) {
  CgalPolygon polygon;
  for (const Point2& p : ring) polygon.push_back(CgalPoint(p.x, p.y));
  return polygon;
}

// Two edges of a ring that meet where they should not; assumes >= 3 vertices.
// Adjacent edges may only share their common vertex (no fold-back spike).
bool edges_conflict(const CgalPolygon& ring, std::size_t i, std::size_t j) {
  const std::size_t n = ring.size();
  const CgalSegment a = ring.edge(i);
  const CgalSegment b = ring.edge(j);
  const bool j_follows_i = (i + 1) % n == j;
  const bool i_follows_j = (j + 1) % n == i;
  if (j_follows_i || i_follows_j) {
    const CgalSegment& first = j_follows_i ? a : b;
    const CgalSegment& second = j_follows_i ? b : a;
    // first = (p, q), second = (q, r): they overlap only when r folds back onto pq
    // or p lies on qr.
    return CGAL::collinear(first.source(), first.target(), second.target()) &&
           (first.has_on(second.target()) || second.has_on(first.source()));
  }
  return CGAL::do_intersect(a, b);
}

std::string crossing_text(const CgalPolygon& ring) {
  const std::size_t n = ring.size();
  if (n > kMaxRingForCrossingSearch) return "";
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!edges_conflict(ring, i, j)) continue;
      const auto vertex = [&](std::size_t k) { return point_text({ring[k].x(), ring[k].y()}); };
      return ": edge " + std::to_string(i) + " " + vertex(i) + "-" + vertex((i + 1) % n) +
             " meets edge " + std::to_string(j) + " " + vertex(j) + "-" + vertex((j + 1) % n);
    }
  }
  return "";
}

// Checks one ring; returns it as a CGAL polygon when it is usable.
bool check_ring(const Ring& ring, const std::string& name, const AreaData& area,
                const Reporter& report, CgalPolygon& polygon) {
  const auto error = [&](const std::string& message) {
    report.add(io::Severity::kError, area.feature_index, area.id, name + " " + message);
  };
  if (!all_finite(ring)) {
    error("has a coordinate that is not finite");
    return false;
  }
  const std::size_t distinct = distinct_count(ring);
  if (distinct < 3) {
    error("has " + std::to_string(distinct) + " distinct vertices; a ring needs at least 3");
    return false;
  }
  polygon = to_cgal(ring);
  if (!polygon.is_simple()) {
    error("is not simple (it touches or crosses itself, or repeats a vertex)" +
          crossing_text(polygon));
    return false;
  }
  return true;
}

void check_hole_inside(const CgalPolygon& outer, const CgalPolygon& hole, const std::string& name,
                       const AreaData& area, const Reporter& report) {
  for (auto v = hole.vertices_begin(); v != hole.vertices_end(); ++v) {
    if (outer.bounded_side(*v) == CGAL::ON_UNBOUNDED_SIDE) {
      report.add(io::Severity::kError, area.feature_index, area.id,
                 name + " is not inside the outer ring: vertex " + point_text({v->x(), v->y()}) +
                     " lies outside it");
      return;
    }
  }
}

void check_area(const AreaData& area, const Reporter& report) {
  for (std::size_t p = 0; p < area.polygons.size(); ++p) {
    const PolygonData& polygon = area.polygons[p];
    const std::string prefix =
        area.polygons.size() > 1 ? "polygon " + std::to_string(p) + ", " : "";
    CgalPolygon outer;
    const bool outer_ok = check_ring(polygon.outer, prefix + "outer ring", area, report, outer);
    for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
      const std::string name = prefix + "hole " + std::to_string(h);
      CgalPolygon hole;
      if (check_ring(polygon.holes[h], name, area, report, hole) && outer_ok) {
        check_hole_inside(outer, hole, name, area, report);
      }
    }
  }
}

void check_lane(const LaneData& lane, const Reporter& report) {
  if (!all_finite(lane.points)) {
    report.add(io::Severity::kError, lane.feature_index, lane.id,
               "lane has a coordinate that is not finite");
    return;
  }
  if (distinct_count(lane.points) < 2) {
    report.add(io::Severity::kError, lane.feature_index, lane.id,
               "lane has fewer than 2 distinct vertices");
    return;
  }
  for (std::size_t i = 1; i < lane.points.size(); ++i) {
    const Point2& a = lane.points[i - 1];
    const Point2& b = lane.points[i];
    const double gap = std::hypot(b.x - a.x, b.y - a.y);
    if (gap < kNearDuplicate) {
      std::ostringstream message;
      message << "lane vertices " << i - 1 << " and " << i << " are " << gap
              << " m apart (< 1 mm); vertex " << i << " " << point_text(b)
              << " is dropped on build";
      report.add(io::Severity::kWarning, lane.feature_index, lane.id, message.str());
    }
  }
}

// Ids must be unique per kind so that messages and outputs name one feature.
// A hash map keyed "kind\0id": one lookup per feature, however many there are.
void check_unique_id(const std::string& kind, const std::string& id, long index,
                     std::unordered_map<std::string, long>& seen, const Reporter& report) {
  if (id.empty()) return;
  std::string key = kind;
  key += '\0';
  key += id;
  const auto [it, inserted] = seen.emplace(std::move(key), index);
  if (!inserted) {
    report.add(io::Severity::kError, index, id,
               "duplicate " + kind + " id \"" + id + "\" (also feature " +
                   std::to_string(it->second) + ")");
  }
}

}  // namespace

void check_geometry(const MapData& data, io::Diagnostics& diagnostics) {
  const Reporter report{data.semantic_file, diagnostics};
  std::unordered_map<std::string, long> seen;
  seen.reserve(data.areas.size() + data.lanes.size());
  for (const AreaData& area : data.areas) {
    check_area(area, report);
    check_unique_id(to_string(area.kind), area.id, area.feature_index, seen, report);
  }
  for (const LaneData& lane : data.lanes) {
    check_lane(lane, report);
    check_unique_id("lane", lane.id, lane.feature_index, seen, report);
  }
}

}  // namespace laneplan::detail
