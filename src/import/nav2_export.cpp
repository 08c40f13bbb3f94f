// A map's lane network -> a Nav2 route graph (GeoJSON), with the members
// nav2_route's loader needs: nodes with id and coordinates, edges with id,
// startid, endid, and cost where it is not the length.
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

#include "laneplan/import.hpp"
#include "laneplan/map.hpp"

namespace laneplan::import {
namespace {

using nlohmann::json;

// Lane ends closer than this are one node.
constexpr double kMergeDistance = 1e-6;

// Node ids by position: ends within kMergeDistance share a node. Cells of the
// merge distance, searched with their neighbours, find every such pair.
class NodeIndex {
 public:
  std::uint32_t id_of(Point2 p) {
    const long cx = std::lround(std::floor(p.x / kMergeDistance));
    const long cy = std::lround(std::floor(p.y / kMergeDistance));
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find({cx + dx, cy + dy});
        if (it == cells_.end()) continue;
        for (std::uint32_t id : it->second) {
          if (std::hypot(points_[id].x - p.x, points_[id].y - p.y) <= kMergeDistance) return id;
        }
      }
    }
    const auto id = static_cast<std::uint32_t>(points_.size());
    points_.push_back(p);
    cells_[{cx, cy}].push_back(id);
    return id;
  }
  const std::vector<Point2>& points() const { return points_; }

 private:
  std::vector<Point2> points_;
  std::map<std::pair<long, long>, std::vector<std::uint32_t>> cells_;
};

json point_feature(std::uint32_t id, Point2 p) {
  return {{"type", "Feature"},
          {"properties", {{"id", id}, {"frame", "map"}}},
          {"geometry", {{"type", "Point"}, {"coordinates", {p.x, p.y}}}}};
}

// The lane's own id when it is one piece with an integer id not used yet;
// otherwise the next free id above every node and kept edge id.
bool integer_id(const std::string& text, std::uint32_t& out) {
  if (text.empty() || text.size() > 10) return false;
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + static_cast<std::uint64_t>(c - '0');
  }
  if (value > 0xffffffffULL) return false;
  out = static_cast<std::uint32_t>(value);
  return true;
}

json edge_feature(const Map& map, const Lane& lane, std::uint32_t id, std::uint32_t start,
                  std::uint32_t end) {
  json properties = {{"id", id}, {"startid", start}, {"endid", end}};
  if (std::abs(lane.cost - lane.length) > 1e-9 * std::max(1.0, lane.length)) {
    properties["cost"] = lane.cost;
  }
  const LaneData& source = map.data().lanes[lane.source];
  for (const auto& [key, text] : source.extra) {
    if (properties.contains(key)) continue;
    json value = json::parse(text, nullptr, false);
    if (!value.is_discarded()) properties[key] = std::move(value);
  }
  return {{"type", "Feature"},
          {"properties", std::move(properties)},
          {"geometry",
           {{"type", "LineString"},
            {"coordinates", {{lane.start.x, lane.start.y}, {lane.end.x, lane.end.y}}}}}};
}

}  // namespace

std::string export_nav2(const Map& map) {
  NodeIndex nodes;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ends;
  std::vector<const Lane*> exported;
  for (const Lane& lane : map.lanes()) {
    if (lane.closed) continue;
    const std::uint32_t a = nodes.id_of(lane.start);
    const std::uint32_t b = nodes.id_of(lane.end);
    if (a == b) continue;  // shorter than the merge distance: no edge nav2 could follow
    ends.emplace_back(a, b);
    exported.push_back(&lane);
  }
  // Ids are unique over nodes and edges (nav2_route needs it): nodes 0..n-1, then
  // each edge keeps its lane's integer id where that is free, else the next free.
  std::set<std::uint32_t> used;
  for (std::uint32_t i = 0; i < nodes.points().size(); ++i) used.insert(i);
  std::vector<std::uint32_t> ids(exported.size(), 0);
  std::vector<bool> assigned(exported.size(), false);
  for (std::size_t i = 0; i < exported.size(); ++i) {
    const Lane& lane = *exported[i];
    const LaneData& source = map.data().lanes[lane.source];
    std::uint32_t id = 0;
    if (source.points.size() == 2 && integer_id(source.id, id) && used.insert(id).second) {
      ids[i] = id;
      assigned[i] = true;
    }
  }
  std::uint32_t next = used.empty() ? 0 : *used.rbegin() + 1;
  for (std::size_t i = 0; i < exported.size(); ++i) {
    if (!assigned[i]) ids[i] = next++;
  }
  json features = json::array();
  for (std::uint32_t i = 0; i < nodes.points().size(); ++i) {
    features.push_back(point_feature(i, nodes.points()[i]));
  }
  for (std::size_t i = 0; i < exported.size(); ++i) {
    features.push_back(edge_feature(map, *exported[i], ids[i], ends[i].first, ends[i].second));
  }
  const json root = {
      {"type", "FeatureCollection"},
      {"name", map.data().name.empty() ? std::string("laneplan") : map.data().name},
      {"crs", {{"type", "name"}, {"properties", {{"name", "urn:ogc:def:crs:EPSG::3857"}}}}},
      {"features", std::move(features)}};
  // One feature per line, like the files nav2 ships.
  std::string out = "{\"type\":\"FeatureCollection\",\"name\":" + root["name"].dump() +
                    ",\"crs\":" + root["crs"].dump() + ",\"features\":[\n";
  for (std::size_t i = 0; i < root["features"].size(); ++i) {
    out += (i > 0 ? ",\n" : "") + root["features"][i].dump();
  }
  return out + "\n]}\n";
}

}  // namespace laneplan::import
