#include "map/boundary_crossings.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <CGAL/Bbox_2.h>
#include <CGAL/intersections.h>
#include <CGAL/version.h>

#include "map/cgal_types.hpp"
#include "map/lane_buckets.hpp"

namespace laneplan::detail {
namespace {

using Segment2 = Kernel::Segment_2;

/// One intersection area as CGAL geometry, with a box per edge for the prefilter.
struct AreaGeometry {
  struct Part {
    CgalPolygon outer;
    std::vector<CgalPolygon> holes;
  };
  std::vector<Part> parts;
  std::vector<Segment2> edges;  ///< every ring edge, outer and holes
  std::vector<CGAL::Bbox_2> edge_boxes;
  CGAL::Bbox_2 box;
};

CGAL::Bbox_2 grow(const CGAL::Bbox_2& b, double d) {
  return CGAL::Bbox_2(b.xmin() - d, b.ymin() - d, b.xmax() + d, b.ymax() + d);
}

/// The ring without repeated consecutive vertices (nor a repeated closing one).
CgalPolygon make_ring(const Ring& ring) {
  std::vector<CgalPoint> pts;
  for (const Point2& p : ring) {
    const CgalPoint q = to_cgal(p);
    if (pts.empty() || pts.back() != q) pts.push_back(q);
  }
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  return CgalPolygon(pts.begin(), pts.end());
}

void add_edges(const CgalPolygon& ring, AreaGeometry& g) {
  for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
    if (e->is_degenerate()) continue;
    g.edges.push_back(*e);
    g.edge_boxes.push_back(e->bbox());
    g.box += e->bbox();
  }
}

AreaGeometry make_geometry(const AreaData& a) {
  AreaGeometry g;
  for (const PolygonData& pd : a.polygons) {
    AreaGeometry::Part part;
    part.outer = make_ring(pd.outer);
    add_edges(part.outer, g);
    for (const Ring& h : pd.holes) {
      part.holes.push_back(make_ring(h));
      add_edges(part.holes.back(), g);
    }
    g.parts.push_back(std::move(part));
  }
  return g;
}

bool near_boundary(const AreaGeometry& g, const CgalPoint& p) {
  constexpr double tol2 = kBoundaryTolerance * kBoundaryTolerance;
  const CGAL::Bbox_2 pb = grow(p.bbox(), kBoundaryTolerance);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (!CGAL::do_overlap(pb, g.edge_boxes[e])) continue;
    if (CGAL::squared_distance(p, g.edges[e]) <= tol2) return true;
  }
  return false;
}

/// Inside one of the polygons, boundary (and kBoundaryTolerance) included.
bool inside(const AreaGeometry& g, const CgalPoint& p) {
  if (!CGAL::do_overlap(grow(p.bbox(), kBoundaryTolerance), g.box)) return false;
  if (near_boundary(g, p)) return true;
  for (const AreaGeometry::Part& part : g.parts) {
    if (part.outer.size() < 3 || part.outer.bounded_side(p) == CGAL::ON_UNBOUNDED_SIDE) continue;
    bool in_hole = false;
    for (const CgalPolygon& h : part.holes)
      if (h.size() >= 3 && h.bounded_side(p) == CGAL::ON_BOUNDED_SIDE) in_hole = true;
    if (!in_hole) return true;
  }
  return false;
}

/// Where one lane meets the boundary of one area: breakpoints 0 = b_0 < ... < b_n = 1
/// (the candidates plus the segment ends), which of them are candidates, and the
/// side (inside or not) of each stretch (b_k, b_k+1).
struct LaneHits {
  std::vector<double> t;
  std::vector<Point2> point;
  std::vector<bool> candidate;
  std::vector<bool> stretch_inside;  ///< size t.size() - 1
  bool any_candidate() const {
    return std::find(candidate.begin(), candidate.end(), true) != candidate.end();
  }
};

template <class Result>
void collect(const Result& res, const CgalPoint& a, const CgalPoint& b,
             std::vector<std::pair<double, Point2>>& out) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double len2 = dx * dx + dy * dy;
  auto add = [&](const CgalPoint& p) {
    const double t = ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / len2;
    out.emplace_back(std::clamp(t, 0.0, 1.0), Point2{p.x(), p.y()});
  };
  if (!res) return;
#if CGAL_VERSION_MAJOR >= 6
  if (const CgalPoint* p = std::get_if<CgalPoint>(&*res)) {
    add(*p);
  } else if (const Segment2* s = std::get_if<Segment2>(&*res)) {
    add(s->source());
    add(s->target());
  }
#else
  if (const CgalPoint* p = boost::get<CgalPoint>(&*res)) {
    add(*p);
  } else if (const Segment2* s = boost::get<Segment2>(&*res)) {
    add(s->source());
    add(s->target());
  }
#endif
}

/// The side of each stretch, from its midpoint.
void fill_sides(const AreaGeometry& g, const Lane& lane, LaneHits& h) {
  if (!h.stretch_inside.empty() || h.t.empty()) return;
  const CgalPoint a = to_cgal(lane.start), b = to_cgal(lane.end);
  for (std::size_t k = 0; k + 1 < h.t.size(); ++k) {
    const double m = 0.5 * (h.t[k] + h.t[k + 1]);
    h.stretch_inside.push_back(
        inside(g, CgalPoint(a.x() + m * (b.x() - a.x()), a.y() + m * (b.y() - a.y()))));
  }
}

LaneHits lane_hits(const AreaGeometry& g, const Lane& lane) {
  LaneHits h;
  const CgalPoint a = to_cgal(lane.start), b = to_cgal(lane.end);
  const Segment2 seg(a, b);
  const CGAL::Bbox_2 lb = grow(seg.bbox(), kBoundaryTolerance);
  if (!CGAL::do_overlap(lb, g.box) || a == b) return h;
  const double len = lane.length > 0 ? lane.length : std::sqrt(seg.squared_length());
  const double tol_t = kMergeTolerance / len;

  // Candidates strictly inside the segment from the edges; the end points only
  // when they lie on the boundary (so both pieces at a polyline vertex agree).
  std::vector<std::pair<double, Point2>> raw;
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (!CGAL::do_overlap(lb, g.edge_boxes[e])) continue;
    if (!CGAL::do_intersect(seg, g.edges[e])) continue;
    collect(CGAL::intersection(seg, g.edges[e]), a, b, raw);
  }
  std::sort(raw.begin(), raw.end(), [](const auto& x, const auto& y) { return x.first < y.first; });

  h.t.push_back(0.0);
  h.point.push_back(lane.start);
  h.candidate.push_back(near_boundary(g, a));
  for (const auto& [t, p] : raw) {
    if (t <= tol_t || t >= 1.0 - tol_t) continue;
    if (t - h.t.back() <= tol_t) continue;  // same point (e.g. a polygon vertex)
    h.t.push_back(t);
    h.point.push_back(p);
    h.candidate.push_back(true);
  }
  h.t.push_back(1.0);
  h.point.push_back(lane.end);
  h.candidate.push_back(near_boundary(g, b));
  if (!h.any_candidate()) return h;

  fill_sides(g, lane, h);
  return h;
}

/// Lane i + 1 is the next piece of lane i's polyline.
bool continues(const std::vector<Lane>& lanes, std::size_t i) {
  return i + 1 < lanes.size() && lanes[i + 1].source == lanes[i].source &&
         lanes[i + 1].piece == lanes[i].piece + 1 && lanes[i + 1].start == lanes[i].end;
}

constexpr std::size_t kNoPiece = static_cast<std::size_t>(-1);

/// The piece travelled after lane i: the next piece, or the first piece of a
/// closed polyline (last vertex = first vertex) after its last one. kNoPiece if none.
std::size_t next_piece(const std::vector<Lane>& lanes, std::size_t i) {
  if (continues(lanes, i)) return i + 1;
  const std::size_t first = i - static_cast<std::size_t>(lanes[i].piece);
  if (lanes[i].piece > 0 && lanes[first].source == lanes[i].source &&
      lanes[first].start == lanes[i].end)
    return first;
  return kNoPiece;
}

/// The piece travelled before lane i (see next_piece). kNoPiece if none.
std::size_t prev_piece(const std::vector<Lane>& lanes, std::size_t i) {
  if (i > 0 && continues(lanes, i - 1)) return i - 1;
  if (lanes[i].piece != 0) return kNoPiece;
  std::size_t last = i;
  while (continues(lanes, last)) ++last;
  if (last != i && lanes[last].end == lanes[i].start) return last;
  return kNoPiece;
}

/// Side of lane i at its start / end when no candidate of it says so: outside
/// when the lane does not come near the area at all.
bool side_at_end(const LaneHits& h) { return !h.stretch_inside.empty() && h.stretch_inside.back(); }
bool side_at_start(const LaneHits& h) {
  return !h.stretch_inside.empty() && h.stretch_inside.front();
}

}  // namespace

std::vector<IntersectionCrossings> build_boundary_crossings(const MapData& data,
                                                            const std::vector<Lane>& lanes) {
  std::vector<IntersectionCrossings> result;
  // Only lanes whose box meets the intersection's can have hits; the others keep
  // an empty LaneHits (what lane_hits gives them). hits is shared by all areas and
  // reset after each, so the work per area is that of its nearby lanes.
  const LaneBuckets buckets(lanes, 8.0);
  std::vector<LaneHits> hits(lanes.size());
  for (std::size_t ai = 0; ai < data.areas.size(); ++ai) {
    const AreaData& area = data.areas[ai];
    if (area.kind != AreaKind::kIntersection) continue;
    IntersectionCrossings ic;
    ic.area = ai;
    ic.id = area.id;
    const AreaGeometry g = make_geometry(area);
    const double tol = 2 * kBoundaryTolerance;
    const std::vector<std::size_t> near = buckets.query(g.box.xmin() - tol, g.box.ymin() - tol,
                                                        g.box.xmax() + tol, g.box.ymax() + tol);
    // Their polyline neighbours too: a candidate's side may be read on them.
    std::vector<std::size_t> touched = near;
    for (std::size_t i : near) {
      if (prev_piece(lanes, i) != kNoPiece) touched.push_back(prev_piece(lanes, i));
      if (next_piece(lanes, i) != kNoPiece) touched.push_back(next_piece(lanes, i));
    }
    for (std::size_t i : touched) hits[i] = lane_hits(g, lanes[i]);
    // A lane without candidates has its sides unset; a neighbour may need them.
    auto ensure_sides = [&](std::size_t i) { fill_sides(g, lanes[i], hits[i]); };
    for (std::size_t i : near) {
      const LaneHits& h = hits[i];
      if (h.t.empty() || !h.any_candidate()) continue;
      const std::size_t prev = prev_piece(lanes, i), next = next_piece(lanes, i);
      const bool has_prev = prev != kNoPiece, has_next = next != kNoPiece;
      if (has_prev) ensure_sides(prev);
      if (has_next) ensure_sides(next);
      const std::size_t n = h.t.size();
      for (std::size_t k = 0; k < n; ++k) {
        if (!h.candidate[k]) continue;
        bool before = true, after = true;  // clamped: the point itself is on the boundary
        if (k > 0)
          before = h.stretch_inside[k - 1];
        else if (has_prev)
          before = side_at_end(hits[prev]);
        if (k + 1 < n)
          after = h.stretch_inside[k];
        else if (has_next)
          after = side_at_start(hits[next]);
        if (before == after) continue;  // tangent touch, or along the boundary
        const CrossingKind kind = before ? CrossingKind::kExit : CrossingKind::kEntry;
        // A polyline vertex on the boundary: the entry belongs to the arriving
        // piece (t = 1), the exit to the leaving one (t = 0).
        if (k == 0 && has_prev && kind == CrossingKind::kEntry) continue;
        if (k + 1 == n && has_next && kind == CrossingKind::kExit) continue;
        BoundaryCrossing c;
        c.lane = lanes[i].index;
        c.t = h.t[k];
        c.point = h.point[k];
        c.kind = kind;
        c.usable = lanes[i].usable();
        ic.crossings.push_back(c);
      }
    }
    for (std::size_t i : touched) hits[i] = LaneHits{};
    std::sort(ic.crossings.begin(), ic.crossings.end(),
              [](const BoundaryCrossing& x, const BoundaryCrossing& y) {
                return x.lane != y.lane ? x.lane < y.lane : x.t < y.t;
              });
    result.push_back(std::move(ic));
  }
  return result;
}

}  // namespace laneplan::detail
