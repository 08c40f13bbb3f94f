// Nav2 route graph -> map format v1: one lane per edge (the straight segment
// between its nodes, as nav2_route measures an edge), joined by node ids;
// passages are corridors around the edges, junction nodes get intersections.
#include <cmath>
#include <map>
#include <set>

#include "core/geometry.hpp"
#include "core/polygon_ops.hpp"
#include "import/import_common.hpp"
#include "import/nav2_graph.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/import.hpp"

namespace laneplan::import {
namespace {

using detail::AreaSet;
using detail::Nav2Edge;
using detail::Nav2Graph;
using detail::Reporter;
using laneplan::detail::distance;

// A junction: a node with this many distinct neighbours or more.
constexpr std::size_t kJunctionDegree = 3;

void check_options(const Nav2Options& options, const Reporter& report) {
  if (!(options.corridor_width > 0.0 && options.corridor_width <= 100.0)) {
    report.error(-1, "",
                 "--corridor must be in (0, 100] m, got " + std::to_string(options.corridor_width));
  }
  if (!(options.junction_radius >= 0.0 && options.junction_radius <= 100.0)) {
    report.error(-1, "",
                 "--junction-radius must be in [0, 100] m (0: the corridor width), got " +
                     std::to_string(options.junction_radius));
  }
}

LaneData lane_of(const Nav2Edge& edge, Point2 a, Point2 b) {
  LaneData lane;
  lane.id = std::to_string(edge.id);
  if (edge.repeated_id) lane.id += "#" + std::to_string(edge.feature_index);
  lane.feature_index = edge.feature_index;
  lane.points = {a, b};
  lane.from = std::to_string(edge.start);
  lane.to = std::to_string(edge.end);
  lane.cost = edge.cost;
  lane.extra = edge.extra;
  return lane;
}

// Lanes, one per edge. An edge between two nodes at one position has no
// direction and no length: an error naming it.
void add_lanes(const Nav2Graph& graph, const std::map<std::uint32_t, Point2>& at, MapData& out,
               const Reporter& report) {
  for (const Nav2Edge& edge : graph.edges) {
    const Point2 a = at.at(edge.start);
    const Point2 b = at.at(edge.end);
    if (distance(a, b) < 1e-3) {
      report.error(edge.feature_index, std::to_string(edge.id),
                   "edge joins nodes " + std::to_string(edge.start) + " and " +
                       std::to_string(edge.end) + ", which are less than 1 mm apart");
      continue;
    }
    out.lanes.push_back(lane_of(edge, a, b));
  }
}

// Corridors around every edge (once per node pair) plus a disc at every node
// with an edge, so that bends are covered; junction discs are cut out and
// become the intersections.
void add_areas(const Nav2Graph& graph, const std::map<std::uint32_t, Point2>& at,
               const Nav2Options& options, MapData& out) {
  const double width = options.corridor_width;
  const double radius = options.junction_radius > 0.0 ? options.junction_radius : width;
  std::set<std::pair<std::uint32_t, std::uint32_t>> segments;
  std::map<std::uint32_t, std::set<std::uint32_t>> neighbours;
  for (const Nav2Edge& e : graph.edges) {
    segments.insert({std::min(e.start, e.end), std::max(e.start, e.end)});
    neighbours[e.start].insert(e.end);
    neighbours[e.end].insert(e.start);
  }
  std::vector<Ring> corridors;
  for (const auto& [a, b] : segments) {
    if (distance(at.at(a), at.at(b)) >= 1e-3) {
      corridors.push_back(detail::corridor_ring(at.at(a), at.at(b), width));
    }
  }
  std::vector<Ring> junctions;
  for (const auto& [node, near] : neighbours) {
    corridors.push_back(detail::disc_ring(at.at(node), width / 2.0));
    if (near.size() >= kJunctionDegree) junctions.push_back(detail::disc_ring(at.at(node), radius));
  }
  const AreaSet junction_set = detail::union_of(junctions);
  const AreaSet passages = detail::union_minus(corridors, junctions);
  detail::add_areas(out, AreaKind::kPassage, "passage", passages);
  detail::add_areas(out, AreaKind::kIntersection, "junction", junction_set);
}

void add_occupancy(const std::string& yaml, MapData& out, io::Diagnostics& diagnostics) {
  try {
    out.occupancy = io::load_occupancy(yaml);
  } catch (const MapError& e) {
    diagnostics.push_back({io::Severity::kError, e.file(), -1, "", e.message()});
  }
}

}  // namespace

io::Diagnostics import_nav2_text(std::string_view text, const std::string& file,
                                 const Nav2Options& options, MapData& out) {
  out = MapData{};
  io::Diagnostics diagnostics;
  const Reporter report{file, diagnostics};
  check_options(options, Reporter{"options", diagnostics});
  const Nav2Graph graph = detail::parse_nav2_graph(text, file, diagnostics);
  MapData data;
  data.name = detail::file_stem(file);
  data.parameters.connect = ConnectMode::kNodes;
  detail::apply_parameters(options.parameters, data.parameters, diagnostics);
  std::map<std::uint32_t, Point2> at;
  for (const auto& node : graph.nodes) at[node.id] = node.position;
  add_lanes(graph, at, data, report);
  if (!options.occupancy.empty()) add_occupancy(options.occupancy, data, diagnostics);
  if (io::has_errors(diagnostics)) return diagnostics;
  add_areas(graph, at, options, data);
  detail::check_result(data, file, diagnostics);
  if (io::has_errors(diagnostics)) return diagnostics;
  out = std::move(data);
  return diagnostics;
}

io::Diagnostics import_nav2(const std::string& graph_file, const Nav2Options& options,
                            MapData& out) {
  out = MapData{};
  std::string text;
  io::Diagnostics diagnostics;
  if (!detail::read_input(graph_file, text, diagnostics)) return diagnostics;
  return import_nav2_text(text, graph_file, options, out);
}

}  // namespace laneplan::import
