#include "map/semantic_map.hpp"

#include <algorithm>
#include <cmath>

#include "laneplan/error.hpp"
#include "map/cgal_types.hpp"

namespace laneplan::detail {

/// An area polygon with its bounding box (SemanticMap::Impl holds them, so not in
/// the anonymous namespace).
struct IndexedAreaPolygon {
  std::size_t area = 0;
  AreaKind kind = AreaKind::kPassage;
  Bounds2 box;
  CgalPolygonWithHoles polygon;
};

namespace {

CgalPolygon make_ring(const Ring& ring, const MapData& data, const AreaData& area) {
  CgalPolygon poly;
  for (const Point2& p : ring) {
    if (!poly.is_empty() && to_cgal(p) == *(poly.vertices_end() - 1)) continue;
    poly.push_back(to_cgal(p));
  }
  if (poly.size() > 1 && poly[0] == poly[poly.size() - 1]) poly.erase(poly.vertices_end() - 1);
  if (poly.size() < 3) {
    throw MapError(data.semantic_file, area.feature_index, area.id,
                   "polygon ring has fewer than 3 distinct vertices");
  }
  if (!poly.is_simple()) {
    throw MapError(data.semantic_file, area.feature_index, area.id,
                   "polygon ring is not simple (it crosses or touches itself)");
  }
  return poly;
}

int kind_rank(AreaKind kind) {
  switch (kind) {
    case AreaKind::kIntersection:
      return 0;
    case AreaKind::kParking:
      return 1;
    case AreaKind::kPassage:
      return 2;
    case AreaKind::kObstacle:
      return 3;
  }
  return 4;
}

}  // namespace

struct SemanticMap::Impl {
  std::vector<IndexedAreaPolygon> polygons;
  Bounds2 bounds;
  // Uniform bucket grid over the bounds: each bucket lists the polygons whose box
  // overlaps it, so a query tests a handful of polygons, not all of them.
  int cols = 0, rows = 0;
  double cell = 1.0;
  std::vector<std::vector<std::uint32_t>> buckets;

  bool contains(const IndexedAreaPolygon& ip, Point2 p) const {
    if (!ip.box.contains(p)) return false;
    const CgalPoint q = to_cgal(p);
    if (ip.polygon.outer_boundary().bounded_side(q) == CGAL::ON_UNBOUNDED_SIDE) return false;
    for (auto h = ip.polygon.holes_begin(); h != ip.polygon.holes_end(); ++h)
      if (h->bounded_side(q) == CGAL::ON_BOUNDED_SIDE) return false;
    return true;
  }

  const std::vector<std::uint32_t>* bucket(Point2 p) const {
    if (buckets.empty() || !bounds.contains(p)) return nullptr;
    const int c = std::min(cols - 1, static_cast<int>((p.x - bounds.min_x) / cell));
    const int r = std::min(rows - 1, static_cast<int>((p.y - bounds.min_y) / cell));
    return &buckets[static_cast<std::size_t>(r) * cols + c];
  }

  void build_index() {
    if (polygons.empty()) return;
    const double w = std::max(bounds.max_x - bounds.min_x, 1e-9);
    const double h = std::max(bounds.max_y - bounds.min_y, 1e-9);
    // About four buckets per polygon, at most 2^20 buckets.
    const double target = std::min(1048576.0, 4.0 * static_cast<double>(polygons.size()));
    cell = std::max(std::sqrt(w * h / target), 1e-6);
    cols = std::max(1, static_cast<int>(std::ceil(w / cell)));
    rows = std::max(1, static_cast<int>(std::ceil(h / cell)));
    while (static_cast<double>(cols) * rows > 1048576.0) {
      cell *= 2;
      cols = std::max(1, static_cast<int>(std::ceil(w / cell)));
      rows = std::max(1, static_cast<int>(std::ceil(h / cell)));
    }
    buckets.assign(static_cast<std::size_t>(cols) * rows, {});
    for (std::uint32_t i = 0; i < polygons.size(); ++i) {
      const Bounds2& b = polygons[i].box;
      const int c0 = std::clamp(static_cast<int>((b.min_x - bounds.min_x) / cell), 0, cols - 1);
      const int c1 = std::clamp(static_cast<int>((b.max_x - bounds.min_x) / cell), 0, cols - 1);
      const int r0 = std::clamp(static_cast<int>((b.min_y - bounds.min_y) / cell), 0, rows - 1);
      const int r1 = std::clamp(static_cast<int>((b.max_y - bounds.min_y) / cell), 0, rows - 1);
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) buckets[static_cast<std::size_t>(r) * cols + c].push_back(i);
    }
  }
};

SemanticMap::SemanticMap(const MapData& data) : impl_(std::make_unique<Impl>()) {
  for (std::size_t a = 0; a < data.areas.size(); ++a) {
    const AreaData& area = data.areas[a];
    for (const PolygonData& pd : area.polygons) {
      CgalPolygon outer = make_ring(pd.outer, data, area);
      if (outer.is_clockwise_oriented()) outer.reverse_orientation();
      std::vector<CgalPolygon> holes;
      for (const Ring& hr : pd.holes) {
        CgalPolygon hole = make_ring(hr, data, area);
        if (hole.is_counterclockwise_oriented()) hole.reverse_orientation();
        holes.push_back(std::move(hole));
      }
      IndexedAreaPolygon ip;
      ip.area = a;
      ip.kind = area.kind;
      for (const Point2& p : pd.outer) ip.box.extend(p);
      ip.polygon = CgalPolygonWithHoles(outer, holes.begin(), holes.end());
      impl_->bounds.extend({ip.box.min_x, ip.box.min_y});
      impl_->bounds.extend({ip.box.max_x, ip.box.max_y});
      impl_->polygons.push_back(std::move(ip));
    }
  }
  impl_->build_index();
}

SemanticMap::~SemanticMap() = default;
SemanticMap::SemanticMap(SemanticMap&&) noexcept = default;
SemanticMap& SemanticMap::operator=(SemanticMap&&) noexcept = default;

std::vector<AreaRef> SemanticMap::locate_all(Point2 p) const {
  std::vector<AreaRef> out;
  const auto* b = impl_->bucket(p);
  if (!b) return out;
  for (std::uint32_t i : *b) {
    const IndexedAreaPolygon& ip = impl_->polygons[i];
    if (ip.kind == AreaKind::kObstacle || !impl_->contains(ip, p)) continue;
    if (!out.empty() && out.back().index == ip.area) continue;
    out.push_back({ip.area, ip.kind});
  }
  std::sort(out.begin(), out.end(),
            [](const AreaRef& x, const AreaRef& y) { return x.index < y.index; });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const AreaRef& x, const AreaRef& y) { return x.index == y.index; }),
            out.end());
  return out;
}

std::optional<AreaRef> SemanticMap::locate(Point2 p) const {
  std::optional<AreaRef> best;
  for (const AreaRef& a : locate_all(p)) {
    if (!best || kind_rank(a.kind) < kind_rank(best->kind)) best = a;
  }
  return best;
}

bool SemanticMap::in_obstacle(Point2 p) const {
  const auto* b = impl_->bucket(p);
  if (!b) return false;
  for (std::uint32_t i : *b) {
    const IndexedAreaPolygon& ip = impl_->polygons[i];
    if (ip.kind == AreaKind::kObstacle && impl_->contains(ip, p)) return true;
  }
  return false;
}

Bounds2 SemanticMap::bounds() const { return impl_->bounds; }

}  // namespace laneplan::detail
