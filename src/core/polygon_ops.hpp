// The geometry floor's Boolean operations on plain polygons (docs/design.md
// §3.15): the importers' corridors and lanelet outlines unioned into passages and
// junctions cut out of them; the sweeps' free region. Exact constructions inside
// (CGAL Epeck), since unions of many overlapping polygons create new vertices
// that inexact constructions would place off their edges. Plain types outside.
#pragma once

#include <cstddef>
#include <vector>

#include "laneplan/map_data.hpp"

namespace laneplan::detail {

/// A set of polygons with holes; empty is the empty set.
using AreaSet = std::vector<PolygonData>;

/// The union of the simple rings of `rings` (any orientation). Rings that are not
/// simple (or have fewer than 3 distinct vertices) are left out and their indices
/// appended to `rejected` when it is given.
AreaSet union_of(const std::vector<Ring>& rings, std::vector<std::size_t>* rejected = nullptr);

/// The union of every polygon of every set, in one sweep (cheaper than joining
/// them one by one).
AreaSet union_of_sets(const std::vector<AreaSet>& sets);

/// True when the ring (consecutive repeats and a repeated closing vertex aside)
/// has at least 3 vertices and is simple: what union_of accepts.
bool is_simple(const Ring& ring);

/// The union of `a` minus the union of `b`, exactly (no rounding in between,
/// unlike difference(union_of(a), union_of(b))). Rings as in union_of.
AreaSet union_minus(const std::vector<Ring>& a, const std::vector<Ring>& b);

/// a minus b.
AreaSet difference(const AreaSet& a, const AreaSet& b);

/// a and b.
AreaSet intersection(const AreaSet& a, const AreaSet& b);

/// a or b.
AreaSet join(const AreaSet& a, const AreaSet& b);

/// The total area, square metres.
double area_of(const AreaSet& set);

/// Drops near-repeated vertices (< 1e-7 m) and spikes (the ring turning straight
/// back) until none is left; empty when fewer than 3 vertices remain.
Ring clean_ring(Ring ring);

/// A ring that passes a vertex twice, split there into loops (each cleaned).
std::vector<Ring> split_pinches(const Ring& ring);

/// The area centroid of a ring (its first vertex when it has no area).
Point2 centroid(const Ring& ring);

/// Rounded polygons made map polygons again: rings cleaned, pinches split, and
/// what is still not simple left out (holes go to the piece that holds them).
/// Every set this file returns has been through it.
AreaSet cleaned(const AreaSet& set);

/// A regular polygon of `sides` vertices that contains the disc of `radius` about
/// `centre` (its edges touch the circle).
Ring disc_ring(Point2 centre, double radius, int sides = 16);

/// The rectangle of width `width` along segment a-b (a != b).
Ring corridor_ring(Point2 a, Point2 b, double width);

}  // namespace laneplan::detail
