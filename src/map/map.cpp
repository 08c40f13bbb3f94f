#include "laneplan/map.hpp"

#include <chrono>
#include <cmath>

#include "laneplan/error.hpp"
#include "map/local_frame.hpp"
#include "map/map_impl.hpp"
#include "map/potential_map.hpp"
#include "map/potential_map_access.hpp"

namespace laneplan {

const char* to_string(StaticCell cell) {
  switch (cell) {
    case StaticCell::kFree:
      return "free";
    case StaticCell::kInflated:
      return "inflated";
    case StaticCell::kObstacle:
      return "obstacle";
  }
  return "unknown";
}

namespace {

/// One record per intersection: its crossings (one entry per intersection area,
/// in areas order) with its potential map, and the area -> record table.
void index_intersections(detail::MapImpl& impl,
                         std::vector<detail::IntersectionCrossings> crossings) {
  impl.intersection_of_area.assign(impl.data.areas.size(), -1);
  std::vector<const PotentialMap*> potential_of_area(impl.data.areas.size(), nullptr);
  for (const PotentialMap& m : impl.potential_maps) potential_of_area[m.area()] = &m;
  for (detail::IntersectionCrossings& c : crossings) {
    impl.intersection_of_area[c.area] = static_cast<int>(impl.intersections.size());
    detail::Intersection x;
    x.area = c.area;
    x.potential = potential_of_area[c.area];
    x.crossings = std::move(c);
    impl.intersections.push_back(std::move(x));
  }
}

}  // namespace

Map::Map(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Map::~Map() = default;

std::shared_ptr<const Map> Map::build(MapData data) {
  const MapOptions options = data.parameters;
  return build(std::move(data), options);
}

std::shared_ptr<const Map> Map::build(MapData data, const MapOptions& options) {
  validate(options);
  const Point2 offset = detail::frame_offset(data);
  if (offset.x == 0 && offset.y == 0) return build_in_frame(std::move(data), options, offset);
  const auto t0 = std::chrono::steady_clock::now();
  auto impl = std::make_unique<Impl>();
  impl->local = build_in_frame(detail::moved(data, {-offset.x, -offset.y}), options, offset);
  impl->offset = offset;
  impl->options = options;
  impl->data = std::move(data);
  impl->stats = impl->local->stats();
  impl->stats.bounds = detail::moved(impl->stats.bounds, offset);
  for (Lane l : impl->local->lanes()) {
    l.start = detail::moved(l.start, offset);
    l.end = detail::moved(l.end, offset);
    impl->map_frame_lanes.push_back(std::move(l));
  }
  for (PotentialMap m : impl->local->potential_maps()) {
    GridFrame& f = detail::PotentialMapAccess::frame(m);
    f.origin = detail::moved(f.origin, offset);
    impl->potential_maps.push_back(std::move(m));
  }
  impl->stats.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return std::shared_ptr<const Map>(new Map(std::move(impl)));
}

std::shared_ptr<const Map> Map::build_in_frame(MapData data, const MapOptions& options,
                                               Point2 offset) {
  const auto t0 = std::chrono::steady_clock::now();
  auto impl = std::make_unique<Impl>();
  impl->offset = offset;
  impl->options = options;
  impl->data = std::move(data);
  impl->semantic = std::make_unique<detail::SemanticMap>(impl->data);
  impl->static_layer = detail::StaticLayer::build(impl->data, options);
  const detail::StaticLayer& layer = impl->static_layer;
  impl->network = std::make_unique<detail::RoadNetwork>(
      impl->data, options, [&layer](Point2 a, Point2 b) { return layer.segment_free(a, b); });
  for (const Lane& l : impl->network->lanes()) {
    const LaneData& f = impl->data.lanes[l.source];
    impl->lanes_by_id[f.id.empty() ? "#" + std::to_string(f.feature_index) : f.id].push_back(
        l.index);
  }
  std::vector<detail::IntersectionCrossings> crossings =
      detail::build_boundary_crossings(impl->data, impl->network->lanes());
  const auto tp = std::chrono::steady_clock::now();
  impl->potential_maps =
      detail::build_potential_maps(impl->data, options, layer, *impl->semantic, *impl->network);
  index_intersections(*impl, std::move(crossings));
  const double potential_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tp).count();

  MapStats& s = impl->stats;
  for (const AreaData& a : impl->data.areas) {
    switch (a.kind) {
      case AreaKind::kPassage:
        ++s.passages;
        break;
      case AreaKind::kIntersection:
        ++s.intersections;
        break;
      case AreaKind::kParking:
        ++s.parkings;
        break;
      case AreaKind::kObstacle:
        ++s.obstacles;
        break;
    }
  }
  s.lane_features = impl->data.lanes.size();
  s.lanes = impl->network->lanes().size();
  s.connections = impl->network->connection_count();
  s.reverse_pairs = impl->network->reverse_pair_count();
  for (const Lane& l : impl->network->lanes()) {
    s.closed_lanes += l.closed ? 1 : 0;
    s.blocked_lanes += l.blocked ? 1 : 0;
    s.bounds.extend(l.start);
    s.bounds.extend(l.end);
  }
  const Bounds2 sb = impl->semantic->bounds();
  if (!sb.empty()) {
    s.bounds.extend({sb.min_x, sb.min_y});
    s.bounds.extend({sb.max_x, sb.max_y});
  }
  const GridFrame& g = layer.frame();
  if (g.width > 0) {
    s.bounds.extend(g.origin);
    s.bounds.extend({g.origin.x + g.width * g.resolution, g.origin.y + g.height * g.resolution});
  }
  s.grid_width = g.width;
  s.grid_height = g.height;
  s.grid_resolution = g.resolution;
  s.potential_maps = impl->potential_maps.size();
  for (const auto& x : impl->intersections) s.boundary_crossings += x.crossings.crossings.size();
  s.potential_build_ms = potential_ms;
  for (const PotentialMap& m : impl->potential_maps) s.potential_cells += m.frame().cell_count();
  s.build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return std::shared_ptr<const Map>(new Map(std::move(impl)));
}

const MapData& Map::data() const { return impl_->data; }
const MapOptions& Map::options() const { return impl_->options; }
const MapStats& Map::stats() const { return impl_->stats; }
Bounds2 Map::bounds() const { return impl_->stats.bounds; }

// Far from the origin every question goes to the local frame: points in moved
// by -offset, points out by +offset (map/map_impl.hpp).
namespace {
Point2 in(const detail::MapImpl& m, Point2 p) {
  return detail::moved(p, {-m.offset.x, -m.offset.y});
}
std::vector<LaneDistance> out(const detail::MapImpl& m, std::vector<LaneDistance> d) {
  for (LaneDistance& x : d) x.foot = detail::moved(x.foot, m.offset);
  return d;
}
}  // namespace

std::optional<AreaRef> Map::locate(Point2 p) const {
  if (impl_->local) return impl_->local->locate(in(*impl_, p));
  return impl_->semantic->locate(p);
}
std::vector<AreaRef> Map::locate_all(Point2 p) const {
  if (impl_->local) return impl_->local->locate_all(in(*impl_, p));
  return impl_->semantic->locate_all(p);
}
bool Map::in_semantic_obstacle(Point2 p) const {
  if (impl_->local) return impl_->local->in_semantic_obstacle(in(*impl_, p));
  return impl_->semantic->in_obstacle(p);
}

std::size_t Map::lane_count() const { return lanes().size(); }
const Lane& Map::lane(LaneIndex i) const {
  if (i < 0 || static_cast<std::size_t>(i) >= lane_count())
    throw UsageError("lane index " + std::to_string(i) + " out of range");
  return lanes()[i];
}
const std::vector<Lane>& Map::lanes() const {
  return impl_->local ? impl_->map_frame_lanes : impl_->network->lanes();
}
std::vector<LaneIndex> Map::lanes_of(const std::string& feature_id) const {
  if (impl_->local) return impl_->local->lanes_of(feature_id);
  const auto it = impl_->lanes_by_id.find(feature_id);
  return it == impl_->lanes_by_id.end() ? std::vector<LaneIndex>{} : it->second;
}
const std::vector<LaneIndex>& Map::successors(LaneIndex i) const {
  if (impl_->local) return impl_->local->successors(i);
  return impl_->network->successors(lane(i).index);
}
const std::vector<LaneIndex>& Map::predecessors(LaneIndex i) const {
  if (impl_->local) return impl_->local->predecessors(i);
  return impl_->network->predecessors(lane(i).index);
}
const std::vector<LaneIndex>& Map::reverse_lanes(LaneIndex i) const {
  if (impl_->local) return impl_->local->reverse_lanes(i);
  return impl_->network->reverse(lane(i).index);
}
std::vector<LaneDistance> Map::closest_lanes(Point2 p, double tie_tolerance) const {
  if (impl_->local) return out(*impl_, impl_->local->closest_lanes(in(*impl_, p), tie_tolerance));
  return impl_->network->closest(p, tie_tolerance);
}
std::vector<LaneDistance> Map::nearest_lanes(Point2 p, std::size_t k) const {
  if (impl_->local) return out(*impl_, impl_->local->nearest_lanes(in(*impl_, p), k));
  return impl_->network->nearest(p, k);
}
std::vector<LaneDistance> Map::lanes_within(Point2 p, double radius) const {
  if (impl_->local) return out(*impl_, impl_->local->lanes_within(in(*impl_, p), radius));
  return impl_->network->within(p, radius);
}
double Map::distance_to_network(Point2 p) const {
  if (impl_->local) return impl_->local->distance_to_network(in(*impl_, p));
  return impl_->network->distance(p);
}

GridView Map::static_layer() const {
  if (impl_->local) {
    GridView view = impl_->local->static_layer();
    view.frame_.origin = detail::moved(view.frame_.origin, impl_->offset);
    return view;
  }
  const detail::TiledRaster<std::uint8_t>& cells = impl_->static_layer.cells();
  GridView view;
  view.frame_ = impl_->static_layer.frame();
  view.tile_shift_ = detail::kTileShift;
  view.tiles_per_row_ = cells.tiles_x();
  view.tiles_ = cells.tile_pointers();
  view.fills_ = cells.fills();
  return view;
}
bool Map::in_map(Point2 p) const {
  if (impl_->local) return impl_->local->in_map(in(*impl_, p));
  return impl_->static_layer.in_bounds(p);
}
StaticCell Map::static_cell(Point2 p) const {
  if (impl_->local) return impl_->local->static_cell(in(*impl_, p));
  return impl_->static_layer.at_point(p);
}
bool Map::segment_free(Point2 a, Point2 b) const {
  if (impl_->local) return impl_->local->segment_free(in(*impl_, a), in(*impl_, b));
  return impl_->static_layer.segment_free(a, b);
}

const std::vector<PotentialMap>& Map::potential_maps() const { return impl_->potential_maps; }
const PotentialMap* Map::potential_map(const std::string& intersection_id) const {
  // A dozen maps per garage: a linear scan beats keeping an index in sync.
  for (const PotentialMap& m : impl_->potential_maps)
    if (m.id() == intersection_id) return &m;
  return nullptr;
}

}  // namespace laneplan
