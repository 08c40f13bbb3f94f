#include "import/nav2_graph.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

#include "import/import_common.hpp"
#include "io/limits.hpp"
#include "io/parts.hpp"

namespace laneplan::import::detail {
namespace {

using nlohmann::json;

// Larger coordinates are a unit mistake (degrees would be tiny, millimetres huge),
// as in map format v1 itself.

// The CRS names that mean "plain metres in the map frame": what nav2_route's
// samples declare (it never projects; it uses the numbers as metres).
bool metric_crs(const std::string& name) {
  return name == "urn:ogc:def:crs:EPSG::3857" || name == "EPSG:3857" ||
         name == "urn:ogc:def:crs:EPSG:3857";
}

std::string describe(const json& value) {
  if (value.is_string()) return "the string \"" + value.get<std::string>() + "\"";
  if (value.is_number()) return "the number " + value.dump();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_null()) return "null";
  return value.is_array() ? "an array" : "an object";
}

// A member that must be an unsigned 32-bit integer (nav2_route reads ids as
// unsigned int). Reports and returns nullopt otherwise.
// feature_id: the feature's own id when known, so that a bad startid names its edge.
std::optional<std::uint32_t> read_id(const json& properties, const char* key, long index,
                                     const Reporter& report, const std::string& feature_id = "") {
  const auto it = properties.find(key);
  if (it == properties.end() || it->is_null()) {
    report.error(index, feature_id, std::string("properties.") + key + " is missing");
    return std::nullopt;
  }
  if (!it->is_number_unsigned() || it->get<std::uint64_t>() > 0xffffffffULL) {
    report.error(index, feature_id,
                 std::string("properties.") + key +
                     " must be an integer in [0, 4294967295] (nav2_route reads ids as "
                     "unsigned int), got " +
                     describe(*it));
    return std::nullopt;
  }
  return static_cast<std::uint32_t>(it->get<std::uint64_t>());
}

std::optional<Point2> read_point(const json& geometry, long index, const std::string& id,
                                 const Reporter& report) {
  const auto it = geometry.find("coordinates");
  if (it == geometry.end() || !it->is_array() || it->size() < 2 || it->size() > 3) {
    report.error(index, id,
                 "a node needs coordinates [x, y] (metres in the map frame), got " +
                     (it == geometry.end() ? std::string("none") : describe(*it)));
    return std::nullopt;
  }
  const json& c = *it;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c[i].is_number() || !std::isfinite(c[i].get<double>()) ||
        std::abs(c[i].get<double>()) > io::limits::kMaxCoordinate) {
      report.error(index, id,
                   "node coordinate " + std::to_string(i) +
                       " must be a finite number of metres with |value| <= " +
                       io::limits::kMaxCoordinateText + ", got " + describe(c[i]));
      return std::nullopt;
    }
  }
  return Point2{c[0].get<double>(), c[1].get<double>()};
}

void check_crs(const json& root, const Reporter& report) {
  const auto crs = root.find("crs");
  if (crs == root.end() || crs->is_null()) return;
  std::string name;
  if (crs->is_object() && crs->contains("properties") && (*crs)["properties"].is_object() &&
      (*crs)["properties"].contains("name") && (*crs)["properties"]["name"].is_string()) {
    name = (*crs)["properties"]["name"].get<std::string>();
  }
  if (!metric_crs(name)) {
    report.error(-1, "",
                 "crs " + (name.empty() ? describe(*crs) : "\"" + name + "\"") +
                     " is not supported: a route graph must be in map-frame metres "
                     "(urn:ogc:def:crs:EPSG::3857, as nav2_route's graphs declare, or no crs)");
  }
}

class GraphReader {
 public:
  GraphReader(const Reporter& report, Nav2Graph& graph) : report_(report), graph_(graph) {}

  void feature(const json& f, long index) {
    if (!f.is_object() || !f.contains("geometry") || !f["geometry"].is_object() ||
        !f["geometry"].contains("type") || !f["geometry"]["type"].is_string()) {
      report_.error(index, "", "a feature must be an object with a geometry that has a type");
      return;
    }
    static const json kEmpty = json::object();
    const json& props = f.contains("properties") ? f["properties"] : kEmpty;
    if (!props.is_object()) {
      report_.error(index, "", "properties must be an object, got " + describe(props));
      return;
    }
    const std::string type = f["geometry"]["type"].get<std::string>();
    if (type == "Point") {
      node(f["geometry"], props, index);
    } else if (type == "LineString" || type == "MultiLineString") {
      edge(props, index);
    } else {
      report_.warning(index, "",
                      "geometry type " + type + " is neither a node nor an edge; ignored");
    }
  }

  // Edges are checked against the nodes once all features are read.
  void check_edges() {
    std::vector<Nav2Edge> kept;
    for (Nav2Edge& e : graph_.edges) {
      const std::string id = std::to_string(e.id);
      bool ok = true;
      for (const auto& [end, key] : {std::pair{e.start, "startid"}, std::pair{e.end, "endid"}}) {
        if (node_ids_.count(end) == 0) {
          report_.error(e.feature_index, id,
                        std::string(key) + " " + std::to_string(end) + " names no node");
          ok = false;
        }
      }
      if (e.start == e.end) {
        report_.error(e.feature_index, id,
                      "edge from node " + std::to_string(e.start) + " to itself");
        ok = false;
      }
      if (ok) kept.push_back(std::move(e));
    }
    graph_.edges = std::move(kept);
  }

 private:
  // Node ids must be unique: nav2_route maps each id to one node. A repeated edge
  // id is only a warning, since nav2_route's loader keeps both edges (Nav2's own
  // depot graph repeats six); the lane is then named "<id>#<feature index>". An
  // id shared by a node and an edge breaks the README's rule, not the loader.
  bool unique_node(std::uint32_t id, long index) {
    const auto [it, fresh] = node_use_.emplace(id, index);
    if (!fresh) {
      report_.error(index, std::to_string(id),
                    "duplicate node id " + std::to_string(id) + " (first used by feature " +
                        std::to_string(it->second) + ")");
    } else if (const auto e = edge_use_.find(id); e != edge_use_.end()) {
      shared_id_warning(id, index, e->second);
    }
    return fresh;
  }

  bool first_edge_id(std::uint32_t id, long index) {
    const auto [it, fresh] = edge_use_.emplace(id, index);
    if (!fresh) {
      report_.warning(index, std::to_string(id),
                      "edge id " + std::to_string(id) + " repeats feature " +
                          std::to_string(it->second) +
                          "'s; both edges are kept (as nav2_route does), this lane is named " +
                          std::to_string(id) + "#" + std::to_string(index));
    } else if (const auto n = node_use_.find(id); n != node_use_.end()) {
      shared_id_warning(id, index, n->second);
    }
    return fresh;
  }

  void shared_id_warning(std::uint32_t id, long index, long other) {
    report_.warning(index, std::to_string(id),
                    "id " + std::to_string(id) + " is used by a node and an edge (feature " +
                        std::to_string(other) + "); nav2_route asks for ids unique over both");
  }

  void node(const json& geometry, const json& props, long index) {
    const std::optional<std::uint32_t> id = read_id(props, "id", index, report_);
    const std::optional<Point2> p =
        read_point(geometry, index, id ? std::to_string(*id) : "", report_);
    if (!id || !p || !unique_node(*id, index)) return;
    node_ids_.insert(*id);
    graph_.nodes.push_back({*id, *p, index});
  }

  void edge(const json& props, long index) {
    const auto id = read_id(props, "id", index, report_);
    const std::string name = id ? std::to_string(*id) : "";
    const auto start = read_id(props, "startid", index, report_, name);
    const auto end = read_id(props, "endid", index, report_, name);
    Nav2Edge e;
    bool ok = id && start && end;
    if (const auto it = props.find("cost"); it != props.end() && !it->is_null()) {
      if (it->is_number() && std::isfinite(it->get<double>()) && it->get<double>() > 0.0) {
        e.cost = it->get<double>();
      } else {
        report_.error(index, id ? std::to_string(*id) : "",
                      "properties.cost must be a finite number > 0, got " + describe(*it));
        ok = false;
      }
    }
    if (const auto it = props.find("overridable"); it != props.end() && !it->is_boolean()) {
      report_.error(index, id ? std::to_string(*id) : "",
                    "properties.overridable must be true or false, got " + describe(*it));
      ok = false;
    }
    if (!ok) return;
    e.repeated_id = !first_edge_id(*id, index);
    e.id = *id;
    e.start = *start;
    e.end = *end;
    e.feature_index = index;
    for (const auto& [key, value] : props.items()) {
      if (key != "id" && key != "startid" && key != "endid" && key != "cost") {
        e.extra.emplace_back(key, value.dump());
      }
    }
    graph_.edges.push_back(std::move(e));
  }

  const Reporter& report_;
  Nav2Graph& graph_;
  std::map<std::uint32_t, long> node_use_;
  std::map<std::uint32_t, long> edge_use_;
  std::set<std::uint32_t> node_ids_;
};

}  // namespace

Nav2Graph parse_nav2_graph(std::string_view text, const std::string& file,
                           io::Diagnostics& diagnostics) {
  const Reporter report{file, diagnostics};
  Nav2Graph graph;
  // The document tree is many times the text (io/limits.hpp): refuse first.
  if (text.size() > io::limits::kMaxDocumentBytes) {
    report.error(-1, "",
                 "route graph of " + std::to_string(text.size()) + " bytes is above the limit of " +
                     io::limits::bytes_text(io::limits::kMaxDocumentBytes) + " (" +
                     std::to_string(io::limits::kMaxDocumentBytes) + " bytes)");
    return graph;
  }
  json root;
  if (std::string error = io::parse_json(text, root); !error.empty()) {
    report.error(-1, "", error);
    return graph;
  }
  if (!root.is_object() || !root.contains("features") || !root["features"].is_array()) {
    report.error(-1, "", "a route graph must be a GeoJSON FeatureCollection with a features array");
    return graph;
  }
  check_crs(root, report);
  GraphReader reader(report, graph);
  long index = 0;
  for (const json& f : root["features"]) reader.feature(f, index++);
  reader.check_edges();
  if (graph.nodes.empty() || graph.edges.empty()) {
    report.error(-1, "",
                 "the graph has " + std::to_string(graph.nodes.size()) + " usable nodes and " +
                     std::to_string(graph.edges.size()) + " usable edges; it needs both");
  }
  return graph;
}

}  // namespace laneplan::import::detail
