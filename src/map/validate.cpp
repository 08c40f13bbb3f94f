// Whole-map validation: the loaders' diagnostics, then warnings about the road
// network that only a built Map can tell (dead ends, unreachable lanes,
// intersections without lanes, lanes off the map, blocked lanes).
#include "laneplan/validate.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "laneplan/error.hpp"

namespace laneplan {
namespace {

using detail::segments_meet;

using io::Diagnostic;
using io::Diagnostics;
using io::Severity;

Diagnostic lane_warning(const Map& map, const Lane& lane, const std::string& message) {
  Diagnostic d;
  d.severity = Severity::kWarning;
  d.file = map.data().semantic_file;
  if (lane.source < map.data().lanes.size()) {
    const LaneData& feature = map.data().lanes[lane.source];
    d.feature_index = feature.feature_index;
    d.feature_id = feature.id;
  }
  d.message = "lane " + lane.name + " " + message;
  return d;
}

Diagnostic area_warning(const Map& map, const AreaData& area, const std::string& message) {
  Diagnostic d;
  d.severity = Severity::kWarning;
  d.file = map.data().semantic_file;
  d.feature_index = area.feature_index;
  d.feature_id = area.id;
  d.message = std::string(to_string(area.kind)) + " " + message;
  return d;
}

// --- strongly connected components ------------------------------------------------

/// Component of each lane (Tarjan, iterative: a garage's lane chain can be
/// thousands of lanes long, too deep for recursion on a small stack).
std::vector<int> strong_components(const Map& map, int& count) {
  const int n = static_cast<int>(map.lane_count());
  constexpr int kUnvisited = -1;
  std::vector<int> index(n, kUnvisited), low(n, 0), component(n, -1);
  std::vector<char> on_stack(n, 0);
  std::vector<int> stack;
  // Call stack frames: (lane, position in its successor list).
  std::vector<std::pair<int, std::size_t>> frames;
  int next_index = 0;
  count = 0;
  for (int root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    frames.emplace_back(root, 0);
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!frames.empty()) {
      auto& [v, pos] = frames.back();
      const std::vector<LaneIndex>& succ = map.successors(v);
      if (pos < succ.size()) {
        const int w = succ[pos++];
        if (w < 0 || w >= n) continue;
        if (index[w] == kUnvisited) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          on_stack[w] = 1;
          frames.emplace_back(w, 0);  // invalidates v and pos; they are not used again
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const int done = v;
      frames.pop_back();
      if (low[done] == index[done]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          component[w] = count;
        } while (w != done);
        ++count;
      }
      if (!frames.empty()) {
        const int parent = frames.back().first;
        low[parent] = std::min(low[parent], low[done]);
      }
    }
  }
  return component;
}

/// Lanes reachable from `from` (marked 1) along successors, or predecessors
/// when `backward`.
std::vector<char> reachable(const Map& map, const std::vector<char>& from, bool backward) {
  const std::size_t n = map.lane_count();
  std::vector<char> seen = from;
  std::vector<LaneIndex> queue;
  for (std::size_t i = 0; i < n; ++i) {
    if (seen[i]) queue.push_back(static_cast<LaneIndex>(i));
  }
  while (!queue.empty()) {
    const LaneIndex v = queue.back();
    queue.pop_back();
    const std::vector<LaneIndex>& next = backward ? map.predecessors(v) : map.successors(v);
    for (LaneIndex w : next) {
      if (w >= 0 && static_cast<std::size_t>(w) < n && !seen[w]) {
        seen[w] = 1;
        queue.push_back(w);
      }
    }
  }
  return seen;
}

void check_connectivity(const Map& map, Diagnostics& out) {
  const std::size_t n = map.lane_count();
  if (n < 2) return;
  int count = 0;
  const std::vector<int> component = strong_components(map, count);
  if (count < 2) return;
  // The largest component is the "main network"; among equal sizes the one
  // holding the lowest lane index, so the choice is stable.
  std::vector<std::size_t> size(count, 0);
  for (int c : component) ++size[c];
  int main_component = component[0];
  for (std::size_t i = 0; i < n; ++i) {
    if (size[component[i]] > size[main_component]) main_component = component[i];
  }
  // Without a single cycle every lane is its own component and "the main
  // network" means nothing; the dead-end warnings already say what is wrong.
  if (size[main_component] < 2) return;
  std::vector<char> in_main(n, 0);
  for (std::size_t i = 0; i < n; ++i) in_main[i] = component[i] == main_component;
  const std::vector<char> from_main = reachable(map, in_main, false);
  const std::vector<char> to_main = reachable(map, in_main, true);
  const std::string main_text = "the main network (the largest strongly connected part, " +
                                std::to_string(size[main_component]) + " of " + std::to_string(n) +
                                " lanes)";
  for (std::size_t i = 0; i < n; ++i) {
    if (in_main[i]) continue;
    std::string why;
    if (!from_main[i] && !to_main[i]) {
      why = "is unreachable: it is cut off from " + main_text;
    } else if (!from_main[i]) {
      why = "is unreachable from " + main_text;
    } else {
      why = "is a trap: " + main_text + " cannot be reached from it";
    }
    out.push_back(lane_warning(map, map.lane(static_cast<LaneIndex>(i)), why));
  }
}

// --- geometry ------------------------------------------------------------------------

bool segment_meets_ring(Point2 a, Point2 b, const Ring& ring) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (segments_meet(a, b, ring[i], ring[(i + 1) % ring.size()])) return true;
  }
  return false;
}

bool located_in(const Map& map, Point2 p, std::size_t area_index) {
  for (const AreaRef& ref : map.locate_all(p)) {
    if (ref.index == area_index) return true;
  }
  return false;
}

// A lane enters an area when it has a point inside or on it: either its start
// lies in the area, or it meets one of the area's rings (outer or hole). This is
// exact, unlike sampling points along the lane, which misses a lane that only
// clips a corner.
bool lane_enters(const Map& map, const Lane& lane, std::size_t area_index) {
  const AreaData& area = map.data().areas[area_index];
  if (located_in(map, lane.start, area_index)) return true;
  for (const PolygonData& polygon : area.polygons) {
    if (segment_meets_ring(lane.start, lane.end, polygon.outer)) return true;
    for (const Ring& hole : polygon.holes) {
      if (segment_meets_ring(lane.start, lane.end, hole)) return true;
    }
  }
  return false;
}

Bounds2 area_bounds(const AreaData& area) {
  Bounds2 b;
  for (const PolygonData& polygon : area.polygons) {
    for (const Point2& p : polygon.outer) b.extend(p);
  }
  return b;
}

bool boxes_overlap(const Bounds2& a, const Bounds2& b) {
  return a.min_x <= b.max_x && b.min_x <= a.max_x && a.min_y <= b.max_y && b.min_y <= a.max_y;
}

void check_intersections(const Map& map, Diagnostics& out) {
  const std::vector<AreaData>& areas = map.data().areas;
  for (std::size_t a = 0; a < areas.size(); ++a) {
    if (areas[a].kind != AreaKind::kIntersection) continue;
    const Bounds2 box = area_bounds(areas[a]);
    bool entered = false;
    for (const Lane& lane : map.lanes()) {
      Bounds2 lane_box;
      lane_box.extend(lane.start);
      lane_box.extend(lane.end);
      if (boxes_overlap(box, lane_box) && lane_enters(map, lane, a)) {
        entered = true;
        break;
      }
    }
    if (!entered) {
      out.push_back(area_warning(
          map, areas[a],
          "has no lane entering it: a start or goal inside it cannot reach the network"));
    }
  }
}

void check_lanes(const Map& map, Diagnostics& out) {
  for (const Lane& lane : map.lanes()) {
    const LaneIndex i = lane.index;
    if (map.successors(i).empty()) {
      out.push_back(lane_warning(map, lane, "has no successor: it is a dead end"));
    }
    if (map.predecessors(i).empty()) {
      out.push_back(lane_warning(map, lane, "has no predecessor: no lane leads onto it"));
    }
    const Point2 mid{0.5 * (lane.start.x + lane.end.x), 0.5 * (lane.start.y + lane.end.y)};
    if (map.locate_all(lane.start).empty() && map.locate_all(mid).empty() &&
        map.locate_all(lane.end).empty()) {
      out.push_back(
          lane_warning(map, lane, "lies outside every passage, intersection and parking area"));
    }
    if (lane.blocked) {
      out.push_back(lane_warning(
          map, lane, "crosses an obstacle of the static layer: it is blocked and never travelled"));
    }
  }
}

}  // namespace

Diagnostics network_diagnostics(const Map& map) {
  Diagnostics out;
  check_lanes(map, out);
  check_connectivity(map, out);
  check_intersections(map, out);
  return out;
}

Diagnostics validate_map(const std::string& manifest_path) {
  MapData data;
  Diagnostics out;
  try {
    out = io::read_map(manifest_path, data);
  } catch (const MapError& e) {
    // read_map collects rather than throws; this keeps the promise if it does not.
    out.push_back({Severity::kError, e.file(), e.feature_index(), e.feature_id(), e.message()});
    return out;
  }
  if (io::has_errors(out)) return out;
  std::shared_ptr<const Map> map;
  try {
    map = Map::build(std::move(data));
  } catch (const MapError& e) {
    out.push_back({Severity::kError, e.file(), e.feature_index(), e.feature_id(), e.message()});
    return out;
  } catch (const Error& e) {
    // Map::build validates the manifest parameters (UsageError); name the manifest.
    out.push_back({Severity::kError, manifest_path, -1, "", e.what()});
    return out;
  }
  Diagnostics network = network_diagnostics(*map);
  out.insert(out.end(), network.begin(), network.end());
  return out;
}

}  // namespace laneplan
