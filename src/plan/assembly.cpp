#include "plan/assembly.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"
#include "map/lane_graph.hpp"
#include "map/map_impl.hpp"

namespace laneplan::detail {

void append_polyline(const std::vector<Point2>& poly, std::vector<Piece>& pieces) {
  for (std::size_t k = 1; k < poly.size(); ++k) pieces.push_back({poly[k - 1], poly[k], kNoLane});
}

void append_route(const Map& map, const Route& route, const Candidate& cs, const Candidate& cg,
                  std::vector<Piece>& pieces, std::vector<LaneIndex>& lanes) {
  if (route.vertices.empty()) {  // the goal lies ahead on the start's lane
    pieces.push_back({cs.match, cg.match, cs.lane});
    lanes.push_back(cs.lane);
    return;
  }
  const LaneGraph& g = impl_of(map).network->graph();
  pieces.push_back({cs.match, map.lane(cs.lane).end, cs.lane});
  lanes.push_back(cs.lane);
  for (std::size_t k = 1; k < route.vertices.size(); ++k) {
    const GraphVertex u = route.vertices[k - 1], v = route.vertices[k];
    const auto [e, exists] = boost::edge(u, v, g);
    if (!exists) continue;  // cannot happen: the search walked it
    const Lane& lv = map.lane(lane_of(v));
    if (g[e].kind == EdgeKind::kLane) {
      pieces.push_back({lv.start, lv.end, lv.index});
      lanes.push_back(lv.index);
    } else {
      pieces.push_back({map.lane(lane_of(u)).end, lv.start, lv.index});
    }
  }
  // The route ends at start(goal lane): its part up to the match is a new entry,
  // even when the lane before is the same one (a lane whose end joins its start).
  pieces.push_back({map.lane(cg.lane).start, cg.match, cg.lane});
  lanes.push_back(cg.lane);
}

namespace {

/// Points each piece gets (0 for a piece of no length).
int steps_of(const Piece& pc, double spacing) {
  const double len = distance(pc.a, pc.b);
  return len <= 0 ? 0 : std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
}

}  // namespace

void densify(const std::vector<Piece>& pieces, double spacing, double start_theta, Path& out) {
  out.clear();
  // Exactly the points needed: a batch keeps thousands of results at once.
  std::size_t total = 1;
  for (const Piece& pc : pieces) total += static_cast<std::size_t>(steps_of(pc, spacing));
  out.reserve(total);
  for (const Piece& pc : pieces) {
    const int steps = steps_of(pc, spacing);
    if (steps == 0) continue;
    const double theta = std::atan2(pc.b.y - pc.a.y, pc.b.x - pc.a.x);
    for (int s = 0; s < steps; ++s) {
      const Point2 p = lerp(pc.a, pc.b, static_cast<double>(s) / steps);
      out.push_back({p.x, p.y, theta, pc.lane});
    }
  }
  if (pieces.empty()) return;
  const Piece& last = pieces.back();
  if (out.empty()) {
    out.push_back({pieces.front().a.x, pieces.front().a.y, start_theta, kNoLane});
    return;
  }
  out.push_back({last.b.x, last.b.y, out.back().theta, last.lane});
}

double length_of(const std::vector<Piece>& pieces) {
  double l = 0;
  for (const Piece& pc : pieces) l += distance(pc.a, pc.b);
  return l;
}

double path_length(const Path& path) {
  double sum = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    sum += distance({path[i - 1].x, path[i - 1].y}, {path[i].x, path[i].y});
  return sum;
}

}  // namespace laneplan::detail
