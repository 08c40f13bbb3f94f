#include "cover/area_sweep.hpp"

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arr_vertical_decomposition_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <queue>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "core/geometry.hpp"
#include "core/polygon_ops.hpp"
#include "laneplan/error.hpp"

// The algorithm, per area:
//  1. Free region. The static layer is the inflated obstacle map, so its free
//     cells are the ground truth: the boundary of the free cells in the area's
//     box is traced along cell edges (cells touching only at a corner kept apart,
//     as Map::segment_free does), every edge moved kMargin into the free side, and
//     the rings intersected exactly (Epeck, Polygon_set_2) with the area polygon,
//     less the obstacle polygons grown by robot_radius (the raster stops up to half
//     a cell short of a polygon, and its cells do not turn with the map).
//     For swath directions off the axes, a copy has its staircases straightened
//     (chords through the reflex corners, free on the grid).
//  2. Cells. Rotated so that the swath direction is +y, the region's edges go into
//     an arrangement; CGAL::decompose gives what every vertex sees straight above
//     and below, and walls to those features inside the region are inserted: the
//     bounded faces inside the region are trapezoids. Neighbouring trapezoids merge
//     across a wall where each is the other's only neighbour on that side (no
//     split or merge of the region's vertical slices there): boustrophedon cells,
//     each between a bottom and a top chain.
//  3. Swaths. In a cell of x-extent L, ceil(L / W) + 1 swaths evenly spaced, the
//     first and last on the cell's ends, joined up-step-down along the chain each
//     ends on; where the chain on the other side strays more than W/2 from both
//     swaths (a boundary steep to the swaths), a spur runs along it and back.
//  4. Order. Greedy nearest over (cell, one of four ways through it), from the
//     start giving the least sum of straight moves; each move between cells is a
//     straight segment when free, else an A* path over the free cells, shortened.
//  5. Check. Every point and segment of the path is checked on the static layer;
//     what fails is replaced by a grid move or dropped (counted in `repairs`).
//  Auto angle: 0, pi/2 and the directions of the region's longest edges, the one
//  with the fewest turns, then the shortest path.

namespace laneplan::detail {
namespace {

using detail::cross;
using detail::distance;
using detail::kPi;

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using EPoint = Kernel::Point_2;

// Curve data: +1 free region above the segment, -1 below, 2 a vertical boundary
// edge, 0 a wall of the decomposition. Absolute, so splitting keeps it right.
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_curve_data_traits_2<SegmentTraits, int>;
using Curve = Traits::X_monotone_curve_2;
using Dcel = CGAL::Arr_face_extended_dcel<Traits, int>;  // face data: trapezoid index or -1
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using Feature = boost::variant<Arrangement::Vertex_const_handle, Arrangement::Halfedge_const_handle,
                               Arrangement::Face_const_handle>;
using DecompEntry = std::pair<Arrangement::Vertex_const_handle,
                              std::pair<boost::optional<Feature>, boost::optional<Feature>>>;

constexpr int kAbove = 1, kBelow = -1, kVerticalEdge = 2, kWall = 0;

/// Shrink of the free region away from lethal cells, so that no point on its
/// boundary lies on a lethal cell's edge. Unit: metres.
constexpr double kMargin = 0.003;
/// Longest run of ring vertices one straightening chord may skip.
constexpr std::size_t kMaxShortcut = 160;
/// Most candidate directions tried by the auto angle (the longest edges' directions),
/// and the least length of edges in a direction, as a share of the longest's.
constexpr std::size_t kMaxCandidates = 12;
constexpr double kMinCandidateShare = 0.1;

double signed_area(const Ring& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 p = ring[i], q = ring[(i + 1) % ring.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

bool in_ring(const Ring& ring, Point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

bool in_polygons(const std::vector<PolygonData>& polygons, Point2 p) {
  for (const PolygonData& poly : polygons) {
    if (!in_ring(poly.outer, p)) continue;
    bool in_hole = false;
    for (const Ring& hole : poly.holes) in_hole = in_hole || in_ring(hole, p);
    if (!in_hole) return true;
  }
  return false;
}

std::string area_name(const MapData& data, std::size_t index) {
  if (index >= data.areas.size()) return "area index " + std::to_string(index);
  const AreaData& a = data.areas[index];
  return a.id.empty() ? "area #" + std::to_string(a.feature_index) : "area \"" + a.id + "\"";
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Bounds2 bounds_of(const std::vector<PolygonData>& polygons) {
  Bounds2 b;
  for (const PolygonData& poly : polygons)
    for (const Point2& p : poly.outer) b.extend(p);
  return b;
}

// --- the grid ---------------------------------------------------------------

/// Cells [c0, c1) x [r0, r1) of the static layer.
struct Window {
  int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
  int width() const { return c1 - c0; }
  int height() const { return r1 - r0; }
};

Window window_of(const GridView& g, const Bounds2& b, double pad) {
  const GridFrame& f = g.frame();
  Window w;
  if (b.empty() || f.width <= 0 || f.height <= 0) return w;
  const auto col = [&](double x) {
    return static_cast<int>(std::floor((x - f.origin.x) / f.resolution));
  };
  const auto row = [&](double y) {
    return static_cast<int>(std::floor((y - f.origin.y) / f.resolution));
  };
  w.c0 = std::clamp(col(b.min_x - pad), 0, f.width);
  w.r0 = std::clamp(row(b.min_y - pad), 0, f.height);
  w.c1 = std::clamp(col(b.max_x + pad) + 1, 0, f.width);
  w.r1 = std::clamp(row(b.max_y + pad) + 1, 0, f.height);
  return w;
}

Window whole(const GridView& g) { return {0, 0, g.frame().width, g.frame().height}; }

/// The rings around the free cells of the window, free side on the left (outer
/// rings counter-clockwise, holes clockwise), every edge moved `margin` into the
/// free side. Free cells touching only at a corner are kept apart (the rule of
/// Map::segment_free: a corner crossing touches both other cells).
std::vector<Ring> trace_free(const GridView& g, const Window& w, double margin) {
  const GridFrame& f = g.frame();
  const int nw = w.width(), nh = w.height();
  if (nw <= 0 || nh <= 0) return {};
  std::vector<std::uint8_t> free(static_cast<std::size_t>(nw) * nh);
  for (int r = 0; r < nh; ++r)
    for (int c = 0; c < nw; ++c)
      free[static_cast<std::size_t>(r) * nw + c] = g.at(w.c0 + c, w.r0 + r) == StaticCell::kFree;
  const auto is_free = [&](int c, int r) {
    return c >= 0 && r >= 0 && c < nw && r < nh && free[static_cast<std::size_t>(r) * nw + c];
  };
  // Directed boundary edges by start vertex: bit d for direction d (E, N, W, S).
  const int vw = nw + 1;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(vw) * (nh + 1), 0);
  const auto vid = [&](int i, int j) { return static_cast<std::size_t>(j) * vw + i; };
  for (int r = 0; r < nh; ++r) {
    for (int c = 0; c < nw; ++c) {
      if (!is_free(c, r)) continue;
      if (!is_free(c, r - 1)) out[vid(c, r)] |= 1;          // bottom, going E
      if (!is_free(c + 1, r)) out[vid(c + 1, r)] |= 2;      // right, going N
      if (!is_free(c, r + 1)) out[vid(c + 1, r + 1)] |= 4;  // top, going W
      if (!is_free(c - 1, r)) out[vid(c, r + 1)] |= 8;      // left, going S
    }
  }
  const std::vector<std::uint8_t> exists = out;
  constexpr int kDx[4] = {1, 0, -1, 0}, kDy[4] = {0, 1, 0, -1};
  // At a pinch vertex, turning left keeps to the cell the ring came along.
  const auto next_dir = [&](std::size_t v, int d) {
    for (int turn : {1, 0, 3})
      if (exists[v] & (1 << ((d + turn) % 4))) return (d + turn) % 4;
    return -1;
  };
  std::vector<Ring> rings;
  for (int j = 0; j <= nh; ++j) {
    for (int i = 0; i <= nw; ++i) {
      while (out[vid(i, j)] != 0) {
        int d0 = 0;
        while (!(out[vid(i, j)] & (1 << d0))) ++d0;
        out[vid(i, j)] &= static_cast<std::uint8_t>(~(1 << d0));
        Ring ring;
        int ci = i, cj = j, d = d0;
        for (;;) {
          const int ni = ci + kDx[d], nj = cj + kDy[d];
          const int nd = next_dir(vid(ni, nj), d);
          if (nd < 0) break;  // cannot happen on a closed boundary
          if (nd != d) {
            // Each edge moves margin along its left normal (direction + 90 deg).
            const double ox = kDx[(d + 1) % 4] + kDx[(nd + 1) % 4];
            const double oy = kDy[(d + 1) % 4] + kDy[(nd + 1) % 4];
            ring.push_back({f.origin.x + (w.c0 + ni) * f.resolution + margin * ox,
                            f.origin.y + (w.r0 + nj) * f.resolution + margin * oy});
          }
          if (ni == i && nj == j && nd == d0) break;
          out[vid(ni, nj)] &= static_cast<std::uint8_t>(~(1 << nd));
          ci = ni, cj = nj, d = nd;
        }
        if (ring.size() >= 4) rings.push_back(std::move(ring));
      }
    }
  }
  return rings;
}

/// Outer rings with the holes each one immediately contains.
std::vector<PolygonData> nest(const std::vector<Ring>& rings) {
  std::vector<PolygonData> polygons;
  std::vector<double> areas;
  std::vector<const Ring*> holes;
  for (const Ring& ring : rings) {
    const double a = signed_area(ring);
    if (a > 0) {
      polygons.push_back({ring, {}});
      areas.push_back(a);
    } else {
      holes.push_back(&ring);
    }
  }
  for (const Ring* hole : holes) {
    std::size_t best = polygons.size();
    for (std::size_t k = 0; k < polygons.size(); ++k) {
      if (!in_ring(polygons[k].outer, hole->front())) continue;
      if (best == polygons.size() || areas[k] < areas[best]) best = k;
    }
    if (best < polygons.size()) polygons[best].holes.push_back(*hole);
  }
  return polygons;
}

// --- CGAL polygons ----------------------------------------------------------

/// Sides of the polygon that stands for the robot's disc: circumscribed, so that
/// an edge grown by it covers the disc (its radius r / cos(pi / n), 2 % more).
constexpr int kDiscSides = 16;

/// Convex hull of points (Andrew's monotone chain), counter-clockwise.
std::vector<Point2> convex_hull(std::vector<Point2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](Point2 a, Point2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  std::vector<Point2> hull(2 * pts.size());
  std::size_t k = 0;
  for (const Point2& p : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

/// The obstacle polygons near the box grown by the robot's disc: each polygon
/// (holes kept: a wall around the map has the map as its hole) and every edge's capsule (the edge's
/// ends with the disc's vertices, hulled). The sweep's region leaves their union out, so that no
/// swath comes within robot_radius of a polygon by exact distance, whatever the raster's cells say
/// (design.md §3.15).
std::vector<PolygonData> grown_obstacles(const MapData& data, const Bounds2& box, double radius) {
  std::vector<PolygonData> out;
  if (!(radius > 0)) return out;
  const double rr = radius / std::cos(kPi / kDiscSides);  // the disc polygon's reach
  const Ring disc = detail::disc_ring({0.0, 0.0}, radius, kDiscSides);
  const auto near = [&](const Ring& ring) {
    const Bounds2 b = bounds_of({PolygonData{ring, {}}});
    return b.max_x >= box.min_x - rr && b.min_x <= box.max_x + rr && b.max_y >= box.min_y - rr &&
           b.min_y <= box.max_y + rr;
  };
  const auto add_edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      std::vector<Point2> pts;
      for (const Point2 end : {ring[i], ring[(i + 1) % ring.size()]})
        for (const Point2& d : disc) pts.push_back({end.x + d.x, end.y + d.y});
      out.push_back({convex_hull(std::move(pts)), {}});
    }
  };
  for (const AreaData& a : data.areas) {
    if (a.kind != AreaKind::kObstacle) continue;
    for (const PolygonData& p : a.polygons) {
      if (!near(p.outer)) continue;
      out.push_back(p);
      add_edges(p.outer);
      for (const Ring& h : p.holes) add_edges(h);
    }
  }
  return out;
}

/// area ∩ free − the grown obstacles, by the floor's exact Boolean operations
/// (core/polygon_ops.hpp): outer rings counter-clockwise, holes clockwise.
std::vector<PolygonData> free_region(const std::vector<PolygonData>& area,
                                     const std::vector<PolygonData>& free,
                                     const std::vector<PolygonData>& grown) {
  std::vector<PolygonData> region = detail::intersection(area, free);
  if (!grown.empty()) region = detail::difference(region, detail::union_of_sets({grown}));
  return region;
}

/// The ring with its staircases straightened: from each kept vertex (starting at
/// a reflex one), the farthest later vertex (at most kMaxShortcut on) whose chord
/// is free on the static layer, passes no skipped vertex on its inner side by
/// more than 0.9 kMargin (the vertices are kMargin inside free cells, and the
/// reflex ones sit on lethal cells' corners) and cuts none off by more than 1.6
/// cells. Why: a staircase along an edge that is not axis-aligned zigzags across
/// a swath direction along that edge and splits the region into many thin cells;
/// the chords through its reflex corners do not.
Ring simplify(const Map& map, const Ring& ring) {
  const std::size_t n = ring.size();
  if (n < 5) return ring;
  const double in = 1.6 * map.static_layer().frame().resolution, out = 0.9 * kMargin;
  std::size_t s = 0;
  while (s < n && cross(ring[(s + n - 1) % n], ring[s], ring[(s + 1) % n]) >= 0) ++s;
  if (s == n) s = 0;
  Ring result;
  for (std::size_t i = 0; i < n;) {
    const Point2 a = ring[(s + i) % n];
    result.push_back(a);
    std::size_t best = i + 1;
    for (std::size_t j = i + 2; j <= n && j <= i + kMaxShortcut; ++j) {
      const Point2 b = ring[(s + j) % n];
      const double len = std::max(distance(a, b), 1e-12);
      double worst_out = 0.0, worst_in = 0.0;
      for (std::size_t k = i + 1; k < j; ++k) {
        const double side = cross(a, b, ring[(s + k) % n]) / len;  // > 0: chord outside it
        worst_out = std::max(worst_out, side);
        worst_in = std::max(worst_in, -side);
      }
      if (worst_in > 3 * in) break;  // the chord has left the boundary behind
      if (worst_out <= out && worst_in <= in && map.segment_free(a, b)) best = j;
    }
    i = best;
  }
  return result.size() >= 3 ? result : ring;
}

// --- the swath frame ----------------------------------------------------------

/// Rotation taking the swath direction to +y. Exact for the axis directions
/// (cos(pi/2) is not 0 in doubles, and a tilted vertical edge would split cells).
struct Frame {
  double c = 1.0, s = 0.0;
  int quarter = -1;  ///< 0: angle 0, 1: angle pi/2, -1: general

  explicit Frame(double angle) {
    if (angle == 0.0) {
      quarter = 0;
    } else if (angle == kPi / 2) {
      quarter = 1;
    } else {
      const double beta = kPi / 2 - angle;
      c = std::cos(beta);
      s = std::sin(beta);
    }
  }
  Point2 to(Point2 p) const {
    if (quarter == 0) return {-p.y, p.x};
    if (quarter == 1) return p;
    return {c * p.x - s * p.y, s * p.x + c * p.y};
  }
  Point2 from(Point2 q) const {
    if (quarter == 0) return {q.y, -q.x};
    if (quarter == 1) return q;
    return {c * q.x + s * q.y, -s * q.x + c * q.y};
  }
};

/// A boustrophedon cell in the swath frame: between two x-monotone chains (x
/// non-decreasing; a vertical step shows as two points with the same x).
struct SweepCell {
  std::vector<Point2> bottom, top;
  double x0 = 0.0, x1 = 0.0;
};

struct Decomposition {
  std::vector<SweepCell> cells;
  std::vector<std::set<std::size_t>> adjacent;
};

Point2 to_point(const EPoint& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

/// y of the non-vertical segment at x, exactly.
EPoint on_segment_at(const Curve& cv, const Kernel::FT& x) {
  const EPoint& a = cv.left();
  const EPoint& b = cv.right();
  return EPoint(x, a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
}

void insert_region(Arrangement& arr, const std::vector<PolygonData>& region) {
  std::vector<Curve> curves;
  const auto add_ring = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2 p = ring[i], q = ring[(i + 1) % ring.size()];
      if (p == q) continue;
      // The free side is on the left of the ring's direction.
      const int data = q.x > p.x ? kAbove : (q.x < p.x ? kBelow : kVerticalEdge);
      curves.emplace_back(SegmentTraits::X_monotone_curve_2(EPoint(p.x, p.y), EPoint(q.x, q.y)),
                          data);
    }
  };
  for (const PolygonData& p : region) {
    add_ring(p.outer);
    for (const Ring& h : p.holes) add_ring(h);
  }
  CGAL::insert(arr, curves.begin(), curves.end());
}

/// The vertical walls from every vertex into the free region, up and down to the
/// first feature (a vertex seen straight above another is joined once).
std::vector<Curve> walls_of(const Arrangement& arr, const std::vector<PolygonData>& region) {
  std::vector<DecompEntry> entries;
  CGAL::decompose(arr, std::back_inserter(entries));
  std::vector<Curve> walls;
  const auto wall = [&](const EPoint& a, const EPoint& b) {
    walls.emplace_back(SegmentTraits::X_monotone_curve_2(a, b), kWall);
  };
  for (const DecompEntry& e : entries) {
    const EPoint& v = e.first->point();
    const auto& [below, above] = e.second;
    if (above) {
      if (const auto* h = boost::get<Arrangement::Halfedge_const_handle>(&*above)) {
        if ((*h)->curve().data() == kBelow) wall(v, on_segment_at((*h)->curve(), v.x()));
      } else if (const auto* u = boost::get<Arrangement::Vertex_const_handle>(&*above)) {
        const Point2 a = to_point(v), b = to_point((*u)->point());
        if (in_polygons(region, {a.x, 0.5 * (a.y + b.y)})) wall(v, (*u)->point());
      }
    }
    if (below) {
      if (const auto* h = boost::get<Arrangement::Halfedge_const_handle>(&*below)) {
        if ((*h)->curve().data() == kAbove) wall(on_segment_at((*h)->curve(), v.x()), v);
      }
    }
  }
  return walls;
}

/// One trapezoid of the decomposition, in doubles.
struct Trapezoid {
  std::vector<std::pair<Point2, Point2>> bottom, top;  ///< left to right
  std::set<int> left, right;                           ///< neighbours across walls
};

bool free_face(Arrangement::Face_const_handle f) {
  auto he = f->outer_ccb();
  const auto first = he;
  do {
    const int data = he->curve().data();
    if (data == kAbove || data == kBelow)
      return (he->direction() == CGAL::ARR_LEFT_TO_RIGHT) == (data == kAbove);
  } while (++he != first);
  return false;
}

std::vector<Trapezoid> trapezoids_of(Arrangement& arr) {
  int n = 0;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
    f->set_data(!f->is_unbounded() && free_face(f) ? n++ : -1);
  std::vector<Trapezoid> traps(static_cast<std::size_t>(n));
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->data() < 0) continue;
    Trapezoid& t = traps[static_cast<std::size_t>(f->data())];
    auto he = f->outer_ccb();
    const auto first = he;
    do {
      const Point2 s = to_point(he->source()->point()), q = to_point(he->target()->point());
      const int data = he->curve().data();
      if (data == kWall) {
        const int other = he->twin()->face()->data();
        // Counter-clockwise: a face's left side runs down, its right side up.
        if (other >= 0) (s.y > q.y ? t.left : t.right).insert(other);
      } else if (data != kVerticalEdge) {
        if (he->direction() == CGAL::ARR_LEFT_TO_RIGHT)
          t.bottom.emplace_back(s, q);
        else
          t.top.emplace_back(q, s);
      }
    } while (++he != first);
    const auto by_x = [](const auto& a, const auto& b) { return a.first.x < b.first.x; };
    std::sort(t.bottom.begin(), t.bottom.end(), by_x);
    std::sort(t.top.begin(), t.top.end(), by_x);
  }
  return traps;
}

void append_chain(std::vector<Point2>& chain, const std::vector<std::pair<Point2, Point2>>& segs) {
  for (const auto& [a, b] : segs) {
    for (const Point2 p : {a, b})
      if (chain.empty() || std::abs(chain.back().x - p.x) > 1e-12 ||
          std::abs(chain.back().y - p.y) > 1e-12)
        chain.push_back(p);
  }
}

/// Trapezoids merged into boustrophedon cells: across a wall where each side has
/// exactly one neighbour on it (not a split or merge of the region's slices).
Decomposition decompose_region(const std::vector<PolygonData>& region) {
  Arrangement arr;
  insert_region(arr, region);
  const std::vector<Curve> walls = walls_of(arr, region);
  CGAL::insert(arr, walls.begin(), walls.end());
  const std::vector<Trapezoid> traps = trapezoids_of(arr);
  const std::size_t n = traps.size();
  std::vector<int> next(n, -1), prev(n, -1);
  for (std::size_t f = 0; f < n; ++f) {
    if (traps[f].right.size() != 1) continue;
    const int g = *traps[f].right.begin();
    if (traps[static_cast<std::size_t>(g)].left.size() == 1) {
      next[f] = g;
      prev[static_cast<std::size_t>(g)] = static_cast<int>(f);
    }
  }
  Decomposition d;
  std::vector<std::size_t> cell_of(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    if (prev[f] >= 0) continue;
    SweepCell cell;
    for (int g = static_cast<int>(f); g >= 0; g = next[static_cast<std::size_t>(g)]) {
      cell_of[static_cast<std::size_t>(g)] = d.cells.size();
      append_chain(cell.bottom, traps[static_cast<std::size_t>(g)].bottom);
      append_chain(cell.top, traps[static_cast<std::size_t>(g)].top);
    }
    if (cell.bottom.size() < 2 || cell.top.size() < 2) continue;
    cell.x0 = std::min(cell.bottom.front().x, cell.top.front().x);
    cell.x1 = std::max(cell.bottom.back().x, cell.top.back().x);
    d.cells.push_back(std::move(cell));
  }
  d.adjacent.resize(d.cells.size());
  for (std::size_t f = 0; f < n; ++f) {
    for (const int g : traps[f].right) {
      const std::size_t a = cell_of[f], b = cell_of[static_cast<std::size_t>(g)];
      if (a != b && a < d.cells.size() && b < d.cells.size()) {
        d.adjacent[a].insert(b);
        d.adjacent[b].insert(a);
      }
    }
  }
  return d;
}

// --- swaths in a cell ----------------------------------------------------------

/// A point on a chain: on vertex k (t == 0) or on segment k, k + 1 at fraction t.
struct ChainPos {
  std::size_t k = 0;
  double t = 0.0;
  Point2 p;
};

/// Where x meets the chain; at a vertical step, the end that narrows the slice
/// (the higher for a bottom chain, the lower for a top chain).
ChainPos locate(const std::vector<Point2>& chain, double x, bool bottom) {
  constexpr double kTol = 1e-9;
  ChainPos pos;
  bool found = false;
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (std::abs(chain[k].x - x) > kTol) continue;
    if (!found || (bottom ? chain[k].y > pos.p.y : chain[k].y < pos.p.y)) pos = {k, 0.0, chain[k]};
    found = true;
  }
  if (found) return pos;
  if (x <= chain.front().x) return {0, 0.0, chain.front()};
  if (x >= chain.back().x) return {chain.size() - 1, 0.0, chain.back()};
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const Point2 a = chain[k], b = chain[k + 1];
    if (a.x < x && x < b.x) {
      const double t = (x - a.x) / (b.x - a.x);
      return {k, t, {x, a.y + t * (b.y - a.y)}};
    }
  }
  return {chain.size() - 1, 0.0, chain.back()};
}

/// The chain's vertices strictly between two positions, in the order from a to b.
std::vector<Point2> between(const std::vector<Point2>& chain, const ChainPos& a,
                            const ChainPos& b) {
  const bool forward = a.k + a.t <= b.k + b.t;
  const ChainPos& lo = forward ? a : b;
  const ChainPos& hi = forward ? b : a;
  std::vector<Point2> out;
  const std::size_t last = hi.t == 0.0 ? hi.k : hi.k + 1;  // exclusive
  for (std::size_t k = lo.k + 1; k < last; ++k) out.push_back(chain[k]);
  if (!forward) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<double> swath_xs(const SweepCell& cell, double width) {
  const double span = cell.x1 - cell.x0;
  if (span <= 1e-9) return {0.5 * (cell.x0 + cell.x1)};
  const int n = std::max(1, static_cast<int>(std::ceil(span / width - 1e-9)));
  std::vector<double> xs;
  for (int i = 0; i <= n; ++i) xs.push_back(i == n ? cell.x1 : cell.x0 + span * i / n);
  return xs;
}

/// One way through a cell (swath frame).
struct CellRun {
  std::vector<Point2> path;
  std::vector<std::vector<Point2>> swaths;
  int spurs = 0;
};

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

/// True when some point of the polyline (sampled every width/4) is farther than
/// width/2 from both swaths: the boundary there is steep to the swaths and only a
/// spur along it covers the band beside it.
bool needs_spur(const std::vector<Point2>& chain, const std::vector<Point2>& s1,
                const std::vector<Point2>& s2, double width) {
  const double reach = 0.5 * width - 1e-3;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const int steps = 1 + static_cast<int>(distance(chain[i], chain[i + 1]) / (0.25 * width));
    for (int k = 0; k <= steps; ++k) {
      const Point2 p = detail::lerp(chain[i], chain[i + 1], static_cast<double>(k) / steps);
      if (segment_distance(p, s1[0], s1[1]) > reach && segment_distance(p, s2[0], s2[1]) > reach)
        return true;
    }
  }
  return false;
}

/// The cell swept from its left (or right, `reverse`) end, first swath upwards
/// (or downwards, `start_top`), joined along the boundary chains.
CellRun run_cell(const SweepCell& cell, double width, bool reverse, bool start_top) {
  std::vector<double> xs = swath_xs(cell, width);
  if (reverse) std::reverse(xs.begin(), xs.end());
  CellRun run;
  bool up = !start_top;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const ChainPos lo = locate(cell.bottom, xs[i], true), hi = locate(cell.top, xs[i], false);
    const Point2 a = up ? lo.p : hi.p, b = up ? hi.p : lo.p;
    run.swaths.push_back({a, b});
    run.path.push_back(a);
    run.path.push_back(b);
    if (i > 0) {
      // The chain this swath ends on was not followed from the previous swath
      // (that step ran along the other chain): follow it back and return where
      // it strays from both swaths.
      const std::vector<Point2>& chain = up ? cell.top : cell.bottom;
      const ChainPos here = up ? hi : lo, there = locate(chain, xs[i - 1], !up);
      std::vector<Point2> back{here.p};
      for (const Point2& p : between(chain, here, there)) back.push_back(p);
      back.push_back(there.p);
      if (needs_spur(back, run.swaths[i - 1], run.swaths[i], width)) {
        run.path.insert(run.path.end(), back.begin() + 1, back.end());
        run.path.insert(run.path.end(), back.rbegin() + 1, back.rend());
        ++run.spurs;
      }
    }
    if (i + 1 < xs.size()) {
      // To the next swath along the chain this one ended on.
      const std::vector<Point2>& chain = up ? cell.top : cell.bottom;
      const ChainPos from = up ? hi : lo, to = locate(chain, xs[i + 1], !up);
      for (const Point2& p : between(chain, from, to)) run.path.push_back(p);
    }
    up = !up;
  }
  return run;
}

// --- moves on the static layer --------------------------------------------------

/// A free polyline from a to b (both in free cells) by A* over the window's free
/// cells (8-neighbours, no corner cutting), shortened greedily with
/// Map::segment_free; empty when there is none.
std::vector<Point2> grid_move(const Map& map, Point2 a, Point2 b, const Window& w) {
  const GridView g = map.static_layer();
  const GridFrame& gf = g.frame();
  const auto cell = [&](Point2 p, int& c, int& r) {
    c = static_cast<int>(std::floor((p.x - gf.origin.x) / gf.resolution));
    r = static_cast<int>(std::floor((p.y - gf.origin.y) / gf.resolution));
    return c >= w.c0 && r >= w.r0 && c < w.c1 && r < w.r1 && g.at(c, r) == StaticCell::kFree;
  };
  int ac, ar, bc, br;
  if (!cell(a, ac, ar) || !cell(b, bc, br)) return {};
  const int nw = w.width();
  const auto id = [&](int c, int r) {
    return static_cast<std::size_t>(r - w.r0) * nw + (c - w.c0);
  };
  const auto passable = [&](int c, int r) {
    return c >= w.c0 && r >= w.r0 && c < w.c1 && r < w.r1 && g.at(c, r) == StaticCell::kFree;
  };
  const std::size_t n = static_cast<std::size_t>(nw) * w.height();
  std::vector<float> cost(n, std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> parent(n, -1);
  using Item = std::pair<float, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto h = [&](int c, int r) {
    const auto dx = static_cast<float>(std::abs(c - bc));
    const auto dy = static_cast<float>(std::abs(r - br));
    return std::max(dx, dy) + 0.41421356f * std::min(dx, dy);
  };
  cost[id(ac, ar)] = 0.0f;
  open.push({h(ac, ar), static_cast<std::int32_t>(id(ac, ar))});
  const std::size_t goal = id(bc, br);
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    const int uc = w.c0 + u % nw, ur = w.r0 + u / nw;
    if (f > cost[static_cast<std::size_t>(u)] + h(uc, ur) + 1e-3f) continue;
    if (static_cast<std::size_t>(u) == goal) break;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dc == 0 && dr == 0) || !passable(uc + dc, ur + dr)) continue;
        if (dc != 0 && dr != 0 && (!passable(uc + dc, ur) || !passable(uc, ur + dr))) continue;
        const std::size_t v = id(uc + dc, ur + dr);
        const float nc =
            cost[static_cast<std::size_t>(u)] + (dc != 0 && dr != 0 ? 1.41421356f : 1.0f);
        if (nc < cost[v]) {
          cost[v] = nc;
          parent[v] = u;
          open.push({nc + h(uc + dc, ur + dr), static_cast<std::int32_t>(v)});
        }
      }
    }
  }
  if (!std::isfinite(cost[goal])) return {};
  std::vector<Point2> raw{b};
  for (auto v = static_cast<std::int32_t>(goal); v >= 0; v = parent[static_cast<std::size_t>(v)]) {
    const int col = w.c0 + v % nw, row = w.r0 + v / nw;  // v is a window cell index
    raw.push_back(gf.cell_centre(col, row));
  }
  raw.push_back(a);
  std::reverse(raw.begin(), raw.end());
  std::vector<Point2> out{raw.front()};
  for (std::size_t i = 0; i + 1 < raw.size();) {
    std::size_t j = i + 1;
    while (j + 1 < raw.size() && map.segment_free(raw[i], raw[j + 1])) ++j;
    out.push_back(raw[j]);
    i = j;
  }
  return out;
}

/// A free move from a to b: straight when free, else over the grid near `near`,
/// else over the whole grid; empty when b cannot be reached.
std::vector<Point2> free_move(const Map& map, Point2 a, Point2 b, const Bounds2& near) {
  if (map.segment_free(a, b)) return {a, b};
  Bounds2 box = near;
  box.extend(a);
  box.extend(b);
  std::vector<Point2> move = grid_move(map, a, b, window_of(map.static_layer(), box, 3.0));
  if (move.empty()) move = grid_move(map, a, b, whole(map.static_layer()));
  return move;
}

// --- one direction -------------------------------------------------------------

struct Plan {
  AreaSweep sweep;
  bool valid = false;
};

double path_length(const std::vector<Point2>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += distance(path[i - 1], path[i]);
  return len;
}

/// Cells (and their ways through) in greedy nearest order, from the start that
/// gives the shortest sum of straight moves.
std::vector<std::pair<std::size_t, int>> order_cells(
    const std::vector<std::array<CellRun, 4>>& runs) {
  const std::size_t n = runs.size();
  std::vector<std::pair<std::size_t, int>> best;
  double best_cost = std::numeric_limits<double>::infinity();
  const std::size_t starts = std::min<std::size_t>(n, n <= 24 ? n : 6);
  for (std::size_t s = 0; s < starts; ++s) {
    for (int o = 0; o < 4; ++o) {
      std::vector<bool> done(n, false);
      std::vector<std::pair<std::size_t, int>> order{{s, o}};
      done[s] = true;
      double total = 0.0;
      for (std::size_t step = 1; step < n; ++step) {
        const Point2 at =
            runs[order.back().first][static_cast<std::size_t>(order.back().second)].path.back();
        double d_best = std::numeric_limits<double>::infinity();
        std::pair<std::size_t, int> pick{0, 0};
        for (std::size_t c = 0; c < n; ++c) {
          if (done[c]) continue;
          for (int oo = 0; oo < 4; ++oo) {
            const double d = distance(at, runs[c][static_cast<std::size_t>(oo)].path.front());
            if (d < d_best) d_best = d, pick = {c, oo};
          }
        }
        done[pick.first] = true;
        order.push_back(pick);
        total += d_best;
        if (total >= best_cost) break;
      }
      if (order.size() == n && total < best_cost) best_cost = total, best = order;
    }
  }
  return best;
}

/// Drops or replaces what is not free, so the guarantee holds whatever happened
/// upstream: a point in a lethal cell is dropped, a segment that is not free is
/// replaced by a grid move (or its end dropped).
std::vector<Point2> enforce_free(const Map& map, const std::vector<Point2>& path,
                                 const Bounds2& near, std::size_t& repairs) {
  std::vector<Point2> out;
  for (const Point2& p : path) {
    if (map.static_cell(p) != StaticCell::kFree) {
      ++repairs;
      continue;
    }
    if (!out.empty() && out.back() == p) continue;
    if (out.empty() || map.segment_free(out.back(), p)) {
      out.push_back(p);
      continue;
    }
    ++repairs;
    const std::vector<Point2> move = free_move(map, out.back(), p, near);
    out.insert(out.end(), move.begin() + (move.empty() ? 0 : 1), move.end());
  }
  return out;
}

Plan plan_direction(const Map& map, const std::vector<PolygonData>& region, const Bounds2& near,
                    double angle, double width) {
  const Frame frame(angle);
  std::vector<PolygonData> rotated = region;
  for (PolygonData& p : rotated) {
    for (Point2& q : p.outer) q = frame.to(q);
    for (Ring& h : p.holes)
      for (Point2& q : h) q = frame.to(q);
  }
  const Decomposition d = decompose_region(rotated);
  Plan plan;
  if (d.cells.empty()) return plan;
  std::vector<std::array<CellRun, 4>> runs(d.cells.size());
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    for (int o = 0; o < 4; ++o) {
      CellRun run = run_cell(d.cells[c], width, (o & 1) != 0, (o & 2) != 0);
      for (Point2& p : run.path) p = frame.from(p);
      for (auto& s : run.swaths)
        for (Point2& p : s) p = frame.from(p);
      runs[c][static_cast<std::size_t>(o)] = std::move(run);
    }
  }
  AreaSweep& sweep = plan.sweep;
  sweep.angle = angle;
  for (const auto& [c, o] : order_cells(runs)) {
    const CellRun& run = runs[c][static_cast<std::size_t>(o)];
    if (!sweep.path.empty()) {
      const std::vector<Point2> move = free_move(map, sweep.path.back(), run.path.front(), near);
      if (move.empty()) {
        ++sweep.unreachable_cells;
        continue;
      }
      sweep.path.insert(sweep.path.end(), move.begin() + 1, move.end() - 1);
    }
    Ring ring;
    for (const Point2& p : d.cells[c].bottom) ring.push_back(frame.from(p));
    for (auto it = d.cells[c].top.rbegin(); it != d.cells[c].top.rend(); ++it)
      ring.push_back(frame.from(*it));
    for (const auto& s : run.swaths) {
      sweep.swaths.push_back(s);
      sweep.swath_cell.push_back(sweep.cells.size());
    }
    sweep.cells.push_back(std::move(ring));
    sweep.spurs += run.spurs;
    sweep.path.insert(sweep.path.end(), run.path.begin(), run.path.end());
  }
  sweep.path = enforce_free(map, sweep.path, near, sweep.repairs);
  sweep.turns = std::max(0, static_cast<int>(sweep.swaths.size()) - 1) + 2 * sweep.spurs;
  sweep.length = path_length(sweep.path);
  plan.valid = !sweep.path.empty();
  return plan;
}

/// Directions of the free region's outer edges folded into [0, pi), the longest
/// (summed over edges within 1e-3 rad) first, at most kMaxCandidates and none
/// below kMinCandidateShare of the longest, with 0 and pi/2.
std::vector<double> candidate_angles(const std::vector<PolygonData>& region) {
  std::vector<std::pair<double, double>> dirs;  // angle, length
  for (const PolygonData& p : region) {
    for (std::size_t i = 0; i < p.outer.size(); ++i) {
      const Point2 a = p.outer[i], b = p.outer[(i + 1) % p.outer.size()];
      double t = std::atan2(b.y - a.y, b.x - a.x);
      if (t < 0) t += kPi;
      if (t >= kPi - 1e-3) t = 0.0;
      dirs.emplace_back(t, distance(a, b));
    }
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<std::pair<double, double>> merged;  // length, angle
  for (const auto& [t, len] : dirs) {
    if (!merged.empty() && t - merged.back().second < 1e-3)
      merged.back().first += len;
    else
      merged.emplace_back(len, t);
  }
  std::sort(merged.begin(), merged.end(), std::greater<>());
  std::vector<double> out{0.0, kPi / 2};
  for (const auto& [len, t] : merged) {
    // Short directions (the chords at a pillar's rounded corner) never win.
    if (out.size() >= kMaxCandidates + 2 || len < kMinCandidateShare * merged.front().first) break;
    const bool axis = std::abs(t) < 1e-3 || std::abs(t - kPi / 2) < 1e-3;
    if (!axis) out.push_back(t);
  }
  return out;
}

/// The narrowest extent of the area's outer rings across any of their edge
/// directions (and the axes): a swath wider than this does not fit.
double narrowest(const std::vector<PolygonData>& polygons) {
  std::vector<double> dirs{0.0, kPi / 2};
  for (const PolygonData& p : polygons)
    for (std::size_t i = 0; i < p.outer.size(); ++i) {
      const Point2 a = p.outer[i], b = p.outer[(i + 1) % p.outer.size()];
      if (a != b) dirs.push_back(std::atan2(b.y - a.y, b.x - a.x));
    }
  double best = std::numeric_limits<double>::infinity();
  for (const double t : dirs) {
    const double nx = -std::sin(t), ny = std::cos(t);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const PolygonData& p : polygons)
      for (const Point2& q : p.outer) {
        lo = std::min(lo, q.x * nx + q.y * ny);
        hi = std::max(hi, q.x * nx + q.y * ny);
      }
    best = std::min(best, hi - lo);
  }
  return best;
}

/// a folded into [0, pi); within 1e-9 of an axis, exactly on it (the exact
/// rotation, and the unstraightened region, are kept for the axes).
double fold_angle(double a) {
  double t = std::fmod(a, kPi);
  if (t < 0) t += kPi;
  if (t < 1e-9 || t > kPi - 1e-9) return 0.0;
  if (std::abs(t - kPi / 2) < 1e-9) return kPi / 2;
  return t;
}

}  // namespace

AreaSweep sweep_area(const Map& map, std::size_t area_index, const SweepParams& params) {
  const MapData& data = map.data();
  const std::string name = area_name(data, area_index);
  if (area_index >= data.areas.size()) {
    throw UsageError(name + " is out of range: the map has " + std::to_string(data.areas.size()) +
                     " areas");
  }
  const AreaData& area = data.areas[area_index];
  if (area.kind == AreaKind::kObstacle)
    throw UsageError(name + " is an obstacle: nothing to sweep");
  if (!std::isfinite(params.width) || params.width <= 0.0 || params.width > 100.0) {
    throw UsageError(name + ": width " + num(params.width) + " m is not in (0, 100]");
  }
  if (params.angle && !std::isfinite(*params.angle))
    throw UsageError(name + ": angle " + num(*params.angle) + " is not finite");
  const double across = narrowest(area.polygons);
  if (params.width > across) {
    throw UsageError("width " + num(params.width) + " m is larger than " + name + " (" +
                     num(across) + " m across at its narrowest): no swath fits");
  }
  const Bounds2 box = bounds_of(area.polygons);
  const GridView grid = map.static_layer();
  std::vector<PolygonData> region = free_region(
      area.polygons, nest(trace_free(grid, window_of(grid, box, grid.frame().resolution), kMargin)),
      grown_obstacles(data, box, map.options().robot_radius));
  if (region.empty()) {
    throw UsageError(name + " has no free space (all of it is an obstacle or within robot_radius " +
                     num(map.options().robot_radius) + " m of one)");
  }
  // The axis directions sweep the exact region (its staircases are parallel or
  // across the swaths); the others its straightened copy.
  std::vector<PolygonData> straight = region;
  for (PolygonData& p : straight) {
    p.outer = simplify(map, p.outer);
    for (Ring& h : p.holes) h = simplify(map, h);
  }
  const std::vector<double> angles =
      params.angle ? std::vector<double>{fold_angle(*params.angle)} : candidate_angles(straight);
  Plan best;
  for (const double angle : angles) {
    const bool axis = angle == 0.0 || angle == kPi / 2;
    Plan plan = plan_direction(map, axis ? region : straight, box, angle, params.width);
    if (!plan.valid) continue;
    const bool better =
        !best.valid || plan.sweep.turns < best.sweep.turns ||
        (plan.sweep.turns == best.sweep.turns && plan.sweep.length < best.sweep.length);
    if (better) {
      best = std::move(plan);
      best.sweep.free.clear();
      for (const PolygonData& p : axis ? region : straight) best.sweep.free.push_back(p.outer);
    }
  }
  if (!best.valid) throw UsageError(name + " has no free space a swath fits in");
  best.sweep.area = area_index;
  return std::move(best.sweep);
}

CoverageFigures measure_coverage(const Map& map, std::size_t area_index,
                                 const std::vector<Point2>& path, double width) {
  const MapData& data = map.data();
  if (area_index >= data.areas.size()) {
    throw UsageError(area_name(data, area_index) + " is out of range: the map has " +
                     std::to_string(data.areas.size()) + " areas");
  }
  if (!std::isfinite(width) || width <= 0.0)
    throw UsageError(area_name(data, area_index) + ": width " + num(width) + " m is not > 0");
  const AreaData& area = data.areas[area_index];
  const GridView g = map.static_layer();
  const Window w = window_of(g, bounds_of(area.polygons), 0.0);
  const int nw = w.width();
  const auto centre = [&](int c, int r) { return g.frame().cell_centre(c, r); };
  // 0: not counted, 1: counted, 2: counted and covered.
  std::vector<std::uint8_t> state(
      static_cast<std::size_t>(std::max(0, nw)) * std::max(0, w.height()), 0);
  CoverageFigures fig;
  for (int r = w.r0; r < w.r1; ++r)
    for (int c = w.c0; c < w.c1; ++c)
      if (g.at(c, r) != StaticCell::kObstacle && in_polygons(area.polygons, centre(c, r))) {
        state[static_cast<std::size_t>(r - w.r0) * nw + (c - w.c0)] = 1;
        ++fig.cells;
      }
  const double half = width / 2;
  const auto mark = [&](Point2 a, Point2 b) {
    Bounds2 bb;
    bb.extend(a);
    bb.extend(b);
    const Window sw = window_of(g, bb, half);
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    for (int r = std::max(sw.r0, w.r0); r < std::min(sw.r1, w.r1); ++r)
      for (int c = std::max(sw.c0, w.c0); c < std::min(sw.c1, w.c1); ++c) {
        std::uint8_t& s = state[static_cast<std::size_t>(r - w.r0) * nw + (c - w.c0)];
        if (s != 1) continue;
        const Point2 p = centre(c, r);
        const double t =
            len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
        if (std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy) <= half + 1e-9) s = 2;
      }
  };
  if (path.size() == 1) mark(path[0], path[0]);
  for (std::size_t i = 1; i < path.size(); ++i) mark(path[i - 1], path[i]);
  for (int r = w.r0; r < w.r1; ++r)
    for (int c = w.c0; c < w.c1; ++c) {
      const std::uint8_t s = state[static_cast<std::size_t>(r - w.r0) * nw + (c - w.c0)];
      if (s == 2) ++fig.covered;
      if (s == 1) fig.uncovered.push_back(centre(c, r));
    }
  fig.ratio =
      fig.cells == 0 ? 1.0 : static_cast<double>(fig.covered) / static_cast<double>(fig.cells);
  const double swept = path_length(path) * width;
  const double covered_area =
      static_cast<double>(fig.covered) * g.frame().resolution * g.frame().resolution;
  fig.overlap =
      covered_area > 0 ? swept / covered_area - 1.0 : std::numeric_limits<double>::infinity();
  return fig;
}

}  // namespace laneplan::detail
