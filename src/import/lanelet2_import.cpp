// Lanelet2 OSM maps -> map format v1 (docs/lanelet2.md): lanelets the vehicle may
// use become lanes along their centerlines, their outlines passages, their
// junction overlaps intersections; parking multipolygons, keep-out areas, walls
// and fences become parking areas and obstacles.
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/geometry.hpp"
#include "core/polygon_ops.hpp"
#include "import/import_common.hpp"
#include "import/osm_xml.hpp"
#include "io/limits.hpp"
#include "laneplan/import.hpp"

namespace laneplan::import {

const char* to_string(Projector projector) {
  switch (projector) {
    case Projector::kLocalCartesian:
      return "local_cartesian";
    case Projector::kUtm:
      return "utm";
  }
  return "unknown";
}

namespace {

using detail::AreaSet;
using detail::find_tag;
using detail::osm_name;
using detail::OsmData;
using detail::OsmId;
using detail::OsmRelation;
using detail::OsmTags;
using detail::OsmWay;
using detail::Reporter;

constexpr double kMinOverlapArea = 0.5;      // m^2: smaller lanelet overlaps are slivers
constexpr double kShortLanelet = 30.0;       // m: a junction lanelet up to this long is whole
constexpr double kJunctionMargin = 3.0;      // m: around the overlap of a longer one
constexpr double kWallWidth = 0.2;           // m: walls and fences as obstacles
constexpr double kMinCenterlineStep = 0.01;  // m: closer centerline points are merged
constexpr double kGridCells = 67108864.0;    // 2^26: the static layer budget

// Lanelet2's Attribute::asBool: "1", "0", "true", "yes", "false", "no".
std::optional<bool> as_bool(const std::string& value) {
  if (value == "1" || value == "true" || value == "yes") return true;
  if (value == "0" || value == "false" || value == "no") return false;
  return std::nullopt;
}

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// Lanelet2's override lookup: the tag whose key is a prefix of `full` (at least
// `prefix` long), as a bool; `fallback` when absent or not a bool.
bool override_value(const OsmTags& tags, std::string_view prefix, std::string_view full,
                    bool fallback) {
  for (const auto& [key, value] : tags) {
    if (key.size() >= prefix.size() && starts_with(full, key)) {
      return as_bool(value).value_or(fallback);
    }
  }
  return fallback;
}

bool has_key_prefix(const OsmTags& tags, std::string_view prefix) {
  return std::any_of(tags.begin(), tags.end(),
                     [&](const auto& tag) { return starts_with(tag.first, prefix); });
}

// GenericTrafficRules::canPass(lanelet) for participant "vehicle" (without
// regulatory elements): participant:* tags override the subtype.
bool vehicle_may_use(const OsmTags& tags) {
  if (has_key_prefix(tags, "participant")) {
    return override_value(tags, "participant", "participant:vehicle", false);
  }
  const std::string* subtype = find_tag(tags, "subtype");
  const std::string s = subtype ? *subtype : "";
  return s.empty() || s == "road" || s == "highway" || s == "play_street" || s == "exit";
}

// isDrivingDir of the inverted lanelet for "vehicle": may it be driven backwards?
bool reverse_allowed(const OsmTags& tags) {
  if (const std::string* one_way = find_tag(tags, "one_way")) {
    if (const auto b = as_bool(*one_way)) return !*b;
  }
  if (has_key_prefix(tags, "one_way")) {
    return !override_value(tags, "one_way", "one_way:vehicle", true);
  }
  return false;
}

std::string json_string_if_plain(const std::string& text) {
  for (const char c : text) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-' || c == ':' || c == '.';
    if (!plain) return "";
  }
  return text.empty() ? "" : "\"" + text + "\"";
}

struct Bound {
  std::vector<OsmId> ids;
  std::vector<Point2> points;

  void invert() {
    std::reverse(ids.begin(), ids.end());
    std::reverse(points.begin(), points.end());
  }
};

using laneplan::detail::distance;

// Lanelet2's signedDistance(linestring, point): distance to the nearest segment,
// positive when the point lies left of it.
double signed_distance(const std::vector<Point2>& line, Point2 p) {
  double best = std::numeric_limits<double>::infinity();
  double sign = 1.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Point2 a = line[i];
    const Point2 b = line[i + 1];
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double d = std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
    if (d < best) {
      best = d;
      sign = (dx * (p.y - a.y) - dy * (p.x - a.x)) >= 0.0 ? 1.0 : -1.0;
    }
  }
  return sign * best;
}

Point2 middle_point(const std::vector<Point2>& line) {
  if (line.size() > 2) return line[line.size() / 2];
  return {(line.front().x + line.back().x) * 0.5, (line.front().y + line.back().y) * 0.5};
}

// Lanelet2's geometry::align: invert the left bound unless the right bound's middle
// lies right of it, then the right bound unless the left one's middle lies left.
void align(Bound& left, Bound& right) {
  if (!(signed_distance(left.points, middle_point(right.points)) < 0.0)) left.invert();
  if (!(signed_distance(right.points, middle_point(left.points)) > 0.0)) right.invert();
}

std::vector<double> fractions(const std::vector<Point2>& line) {
  std::vector<double> cumulative(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) {
    cumulative[i] = cumulative[i - 1] + distance(line[i - 1], line[i]);
  }
  const double total = cumulative.back();
  for (double& c : cumulative) c = total > 0.0 ? c / total : 0.0;
  return cumulative;
}

Point2 at_fraction(const std::vector<Point2>& line, const std::vector<double>& f, double t) {
  if (t <= 0.0) return line.front();
  if (t >= 1.0) return line.back();
  const auto it = std::upper_bound(f.begin(), f.end(), t);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - f.begin()));
  if (i >= line.size()) return line.back();
  const double span = f[i] - f[i - 1];
  const double u = span > 0.0 ? (t - f[i - 1]) / span : 0.0;
  return {line[i - 1].x + u * (line[i].x - line[i - 1].x),
          line[i - 1].y + u * (line[i].y - line[i - 1].y)};
}

// Midpoints of the two bounds at the same fractions of their lengths: every
// vertex fraction of either bound.
std::vector<Point2> centerline(const std::vector<Point2>& left, const std::vector<Point2>& right) {
  const std::vector<double> fl = fractions(left);
  const std::vector<double> fr = fractions(right);
  std::vector<double> ts(fl);
  ts.insert(ts.end(), fr.begin(), fr.end());
  std::sort(ts.begin(), ts.end());
  std::vector<Point2> raw;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    if (k > 0 && ts[k] - ts[k - 1] < 1e-12) continue;
    const Point2 a = at_fraction(left, fl, ts[k]);
    const Point2 b = at_fraction(right, fr, ts[k]);
    raw.push_back({(a.x + b.x) * 0.5, (a.y + b.y) * 0.5});
  }
  // Exact ends (the midpoints of the bounds' end nodes), interior points thinned.
  const Point2 first{(left.front().x + right.front().x) * 0.5,
                     (left.front().y + right.front().y) * 0.5};
  const Point2 last{(left.back().x + right.back().x) * 0.5, (left.back().y + right.back().y) * 0.5};
  std::vector<Point2> line{first};
  for (std::size_t k = 1; k + 1 < raw.size(); ++k) {
    if (distance(raw[k], line.back()) >= kMinCenterlineStep &&
        distance(raw[k], last) >= kMinCenterlineStep) {
      line.push_back(raw[k]);
    }
  }
  line.push_back(last);
  return line;
}

// The quadrilaterals between the bounds at the same fractions of their lengths,
// each as the four triangles of its corners.
std::vector<Ring> strips_between(const std::vector<Point2>& left,
                                 const std::vector<Point2>& right) {
  const std::vector<double> fl = fractions(left);
  const std::vector<double> fr = fractions(right);
  std::vector<double> ts(fl);
  ts.insert(ts.end(), fr.begin(), fr.end());
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  std::vector<Ring> strips;
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const Point2 a = at_fraction(left, fl, ts[k]);
    const Point2 b = at_fraction(left, fl, ts[k + 1]);
    const Point2 c = at_fraction(right, fr, ts[k + 1]);
    const Point2 d = at_fraction(right, fr, ts[k]);
    // All four triangles: a twisted quadrilateral is covered too.
    strips.push_back({a, b, c});
    strips.push_back({a, c, d});
    strips.push_back({a, b, d});
    strips.push_back({b, c, d});
  }
  return strips;
}

double length_of(const std::vector<Point2>& line) {
  double total = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) total += distance(line[i - 1], line[i]);
  return total;
}

Bounds2 bounds_of(const AreaSet& set) {
  Bounds2 b;
  for (const PolygonData& polygon : set) {
    for (const Point2& p : polygon.outer) b.extend(p);
  }
  return b;
}

bool overlap(const Bounds2& a, const Bounds2& b) {
  return !a.empty() && !b.empty() && a.min_x <= b.max_x && b.min_x <= a.max_x &&
         a.min_y <= b.max_y && b.min_y <= a.max_y;
}

Ring box_ring(const Bounds2& b, double margin) {
  return {{b.min_x - margin, b.min_y - margin},
          {b.max_x + margin, b.min_y - margin},
          {b.max_x + margin, b.max_y + margin},
          {b.min_x - margin, b.max_y + margin}};
}

std::string node_key(OsmId left, OsmId right) {
  return "n" + std::to_string(left) + "_" + std::to_string(right);
}

// The passage beyond a lane end with no lane after it (or a start with none
// before): Map::build marks a lane piece that touches the inflated rim of the free
// space blocked, so the free space must reach past a dead end.
struct Cap {
  std::string key;  // the lane's from (start cap) or to (end cap)
  bool start = false;
  Point2 a, b;       // the bound nodes at that end (exact, shared with the outline)
  Point2 direction;  // unit, pointing out of the lanelet
};

struct Lanelet {
  OsmId id = 0;
  std::vector<Cap> caps;
  std::vector<std::pair<std::string, std::string>> lanes;  // (from, to) of its lanes
  AreaSet polygon;  // its outline (left bound, right bound reversed)
  Bounds2 box;
  double length = 0.0;
};

bool simple(const Ring& ring) { return ring.size() >= 3 && detail::is_simple(ring); }

// True when a lane of b starts where a lane of a ends (b succeeds a).
bool follows(const Lanelet& a, const Lanelet& b) {
  for (const auto& x : a.lanes) {
    for (const auto& y : b.lanes) {
      if (x.second == y.first) return true;
    }
  }
  return false;
}

class Importer {
 public:
  Importer(const std::string& file, const Lanelet2Options& options, io::Diagnostics& diagnostics)
      : options_(options), report_{file, diagnostics} {}

  // Parses, projects and makes the lanes; false after any error.
  bool read(std::string_view text, MapData& out) {
    const bool origin_ok = check_options();
    detail::parse_osm(text, report_, osm_);
    index();
    check_references();
    if (origin_ok) project();
    if (!origin_ok || failed()) return false;
    lanelets(out);
    return !failed();
  }

  // Of every projected node.
  Bounds2 bounds() const {
    Bounds2 b;
    for (const auto& [id, p] : points_) b.extend(p);
    return b;
  }

  std::size_t lanelets_read = 0;  // relations with type=lanelet

 private:
  bool failed() const { return io::has_errors(report_.diagnostics); }

  bool check_options() {
    bool ok = true;
    const auto check = [&](double value, double limit, const char* key) {
      if (std::isnan(value)) {
        report_.error(-1, "options",
                      std::string(key) +
                          " is not given: the map origin (latitude, longitude) "
                          "is required");
        ok = false;
      } else if (!(std::fabs(value) <= limit)) {
        std::ostringstream s;
        s << key << " " << value << " is out of range [-" << limit << ", " << limit << "]";
        report_.error(-1, "options", s.str());
        ok = false;
      }
    };
    check(options_.origin_lat, 90.0, "origin_lat");
    check(options_.origin_lon, 180.0, "origin_lon");
    if (options_.participant != "vehicle") {
      report_.error(-1, "options",
                    "participant \"" + options_.participant +
                        "\" is not supported; only \"vehicle\" (Lanelet2's German traffic rules)");
    }
    return ok;
  }

  void index() {
    for (std::size_t i = 0; i < osm_.nodes.size(); ++i) node_index_[osm_.nodes[i].id] = i;
    for (std::size_t i = 0; i < osm_.ways.size(); ++i) way_index_[osm_.ways[i].id] = i;
    for (std::size_t i = 0; i < osm_.relations.size(); ++i) {
      relation_index_[osm_.relations[i].id] = i;
    }
  }

  void check_references() {
    for (const OsmWay& way : osm_.ways) {
      for (const OsmId ref : way.nodes) {
        if (node_index_.count(ref) == 0) {
          report_.error(-1, osm_name("way", way.id),
                        "names node " + std::to_string(ref) + ", which is missing");
          bad_ways_.insert(way.id);
        }
      }
    }
    for (const OsmRelation& relation : osm_.relations) {
      for (const auto& member : relation.members) {
        const bool found = member.type == "node"  ? node_index_.count(member.ref) > 0
                           : member.type == "way" ? way_index_.count(member.ref) > 0
                                                  : relation_index_.count(member.ref) > 0;
        if (!found) {
          report_.error(-1, osm_name("relation", relation.id),
                        "member " + member.type + " " + std::to_string(member.ref) + " (role \"" +
                            member.role.substr(0, 40) + "\") is missing");
        }
      }
    }
  }

  void project() {
    const double lat0 = options_.origin_lat;
    const double lon0 = options_.origin_lon;
    try {
      const GeographicLib::LocalCartesian local(lat0, lon0, 0.0);
      int zone0 = 0;
      bool north0 = true;
      double x0 = 0.0;
      double y0 = 0.0;
      if (options_.projector == Projector::kUtm) {
        GeographicLib::UTMUPS::Forward(lat0, lon0, zone0, north0, x0, y0);
      }
      for (const auto& node : osm_.nodes) {
        Point2 p;
        try {
          if (options_.projector == Projector::kUtm) {
            int zone = 0;
            bool north = true;
            double x = 0.0;
            double y = 0.0;
            double gamma = 0.0;
            double k = 0.0;
            GeographicLib::UTMUPS::Forward(node.lat, node.lon, zone, north, x, y, gamma, k, zone0);
            if (north != north0) {
              if (zone0 == GeographicLib::UTMUPS::UPS) {
                throw std::runtime_error("lies in the other polar UPS projection");
              }
              y += north ? 1e7 : -1e7;  // the origin's hemisphere's northing
            }
            p = {x - x0, y - y0};
          } else {
            double z = 0.0;
            local.Forward(node.lat, node.lon, 0.0, p.x, p.y, z);
          }
        } catch (const std::exception& e) {
          report_.error(-1, osm_name("node", node.id),
                        std::string("cannot be projected (") + to_string(options_.projector) +
                            "): " + e.what());
          continue;
        }
        if (!(std::fabs(p.x) <= io::limits::kMaxCoordinate &&
              std::fabs(p.y) <= io::limits::kMaxCoordinate)) {
          std::ostringstream s;
          s << "lies at (" << p.x << ", " << p.y << ") m from the origin, beyond the map limit of "
            << io::limits::kMaxCoordinateText << " m: is the origin right?";
          report_.error(-1, osm_name("node", node.id), s.str());
          continue;
        }
        points_[node.id] = p;
      }
    } catch (const std::exception& e) {
      report_.error(-1, "options", std::string("cannot set up the projection: ") + e.what());
    }
  }

  // The way named by role of a lanelet; reported and nullptr unless exactly one.
  const OsmWay* bound_way(const OsmRelation& relation, const char* role) {
    const OsmWay* found = nullptr;
    int count = 0;
    for (const auto& member : relation.members) {
      if (member.role != role) continue;
      ++count;
      if (member.type != "way") {
        report_.error(
            -1, osm_name("relation", relation.id),
            std::string("lanelet's ") + role + " member is a " + member.type + ", not a way");
        return nullptr;
      }
      const auto it = way_index_.find(member.ref);
      if (it != way_index_.end()) found = &osm_.ways[it->second];
    }
    if (count == 0) {
      report_.error(
          -1, osm_name("relation", relation.id),
          std::string("lanelet has no ") + role + " way (a member with role \"" + role + "\")");
      return nullptr;
    }
    if (count > 1) {
      report_.error(-1, osm_name("relation", relation.id),
                    std::string("lanelet has ") + std::to_string(count) + " " + role +
                        " ways; it needs exactly one");
      return nullptr;
    }
    return found;  // nullptr: missing, reported by check_references
  }

  bool make_bound(const OsmRelation& relation, const OsmWay& way, const char* role, Bound& bound) {
    if (bad_ways_.count(way.id) > 0) return false;
    for (const OsmId id : way.nodes) {
      if (!bound.ids.empty() && bound.ids.back() == id) continue;
      const auto it = points_.find(id);
      if (it == points_.end()) return false;  // not projected: reported
      bound.ids.push_back(id);
      bound.points.push_back(it->second);
    }
    if (bound.ids.size() < 2 || length_of(bound.points) <= 0.0) {
      report_.error(-1, osm_name("relation", relation.id),
                    std::string("lanelet's ") + role + " way " + std::to_string(way.id) +
                        " has fewer than 2 distinct points");
      return false;
    }
    return true;
  }

  void lanelets(MapData& out) {
    for (const OsmRelation& relation : osm_.relations) {
      const std::string* type = find_tag(relation.tags, "type");
      if (type == nullptr || *type != "lanelet") continue;
      ++lanelets_read;
      read_lanelet(relation, out);
    }
    if (out.lanes.empty() && !failed()) {
      report_.error(-1, "",
                    "no lanelet the vehicle may use: the map would have no lanes (" +
                        std::to_string(lanelets_read) + " lanelets read)");
    }
  }

  // One lanelet relation: its lanes (when the vehicle may use it) and outline.
  void read_lanelet(const OsmRelation& relation, MapData& out) {
    const OsmWay* left_way = bound_way(relation, "left");
    const OsmWay* right_way = bound_way(relation, "right");
    if (left_way == nullptr || right_way == nullptr) return;
    Bound left;
    Bound right;
    if (!make_bound(relation, *left_way, "left", left) ||
        !make_bound(relation, *right_way, "right", right)) {
      return;
    }
    if (!vehicle_may_use(relation.tags)) return;
    align(left, right);
    const std::vector<Point2> center = centerline(left.points, right.points);
    if (center.size() < 2 || length_of(center) <= 0.0) {
      report_.error(-1, osm_name("relation", relation.id),
                    "lanelet's centerline has no length (its bounds start and end together)");
      return;
    }
    Lanelet lanelet;
    lanelet.id = relation.id;
    lanelet.length = length_of(center);
    const std::string from = node_key(left.ids.front(), right.ids.front());
    const std::string to = node_key(left.ids.back(), right.ids.back());
    lanelet.lanes = {{from, to}};

    LaneData lane;
    lane.id = std::to_string(relation.id);
    lane.points = center;
    lane.from = from;
    lane.to = to;
    lane.extra.emplace_back("lanelet", std::to_string(relation.id));
    const std::string* subtype = find_tag(relation.tags, "subtype");
    const std::string subtype_json = subtype ? json_string_if_plain(*subtype) : "";
    if (!subtype_json.empty()) lane.extra.emplace_back("subtype", subtype_json);
    const auto unit = [](Point2 from_point, Point2 to_point) {
      const double d = distance(from_point, to_point);
      return Point2{(to_point.x - from_point.x) / d, (to_point.y - from_point.y) / d};
    };
    const Point2 out_start = unit(center[1], center[0]);
    const Point2 out_end = unit(center[center.size() - 2], center.back());
    lanelet.caps.push_back({from, true, left.points.front(), right.points.front(), out_start});
    lanelet.caps.push_back({to, false, left.points.back(), right.points.back(), out_end});
    out.lanes.push_back(lane);
    if (reverse_allowed(relation.tags)) {
      LaneData reverse = lane;
      reverse.id += "-rev";
      std::reverse(reverse.points.begin(), reverse.points.end());
      reverse.from = node_key(right.ids.back(), left.ids.back());
      reverse.to = node_key(right.ids.front(), left.ids.front());
      lanelet.lanes.emplace_back(reverse.from, reverse.to);
      lanelet.caps.push_back(
          {reverse.from, true, left.points.back(), right.points.back(), out_end});
      lanelet.caps.push_back(
          {reverse.to, false, left.points.front(), right.points.front(), out_start});
      out.lanes.push_back(std::move(reverse));
    }
    lanelet.polygon = outline(relation, left, right);
    lanelet.box = bounds_of(lanelet.polygon);
    used_.push_back(std::move(lanelet));
  }

  // Left bound, then the right bound reversed; when that is not simple (a bound
  // hooking back or crossing the other), the union of the triangles between the
  // bounds at the centerline's fractions.
  AreaSet outline(const OsmRelation& relation, const Bound& left, const Bound& right) {
    Ring ring = left.points;
    ring.insert(ring.end(), right.points.rbegin(), right.points.rend());
    std::vector<std::size_t> rejected;
    AreaSet polygon = detail::union_of({ring}, &rejected);
    if (rejected.empty() && !polygon.empty()) return polygon;
    const std::vector<Ring> strips = strips_between(left.points, right.points);
    polygon = clean(detail::union_of(strips));
    report_.warning(-1, osm_name("relation", relation.id),
                    std::string("lanelet's outline (left bound, then right bound reversed) is "
                                "not a simple polygon; ") +
                        (polygon.empty() ? "it is left out of the passages"
                                         : "the union of the triangles between its bounds (at the "
                                           "centerline's fractions) is used instead"));
    return polygon;
  }

  // Closed rings from the ways of `role`, joined end to end by node id.
  std::vector<Ring> rings(const OsmRelation& relation, const std::string& role, bool& ok) {
    std::vector<std::vector<OsmId>> pieces;
    for (const auto& member : relation.members) {
      if (member.role != role || member.type != "way") continue;
      const auto it = way_index_.find(member.ref);
      if (it == way_index_.end() || bad_ways_.count(member.ref) > 0) {
        ok = false;  // reported by check_references
        continue;
      }
      if (!osm_.ways[it->second].nodes.empty()) pieces.push_back(osm_.ways[it->second].nodes);
    }
    std::vector<Ring> result;
    while (!pieces.empty()) {
      std::vector<OsmId> ring = pieces.back();
      pieces.pop_back();
      while (ring.front() != ring.back() || ring.size() < 2) {
        const auto next = std::find_if(pieces.begin(), pieces.end(), [&](const auto& piece) {
          return piece.front() == ring.back() || piece.back() == ring.back();
        });
        if (next == pieces.end()) break;
        std::vector<OsmId> piece = *next;
        pieces.erase(next);
        if (piece.front() != ring.back()) std::reverse(piece.begin(), piece.end());
        ring.insert(ring.end(), piece.begin() + 1, piece.end());
      }
      if (ring.front() != ring.back() || ring.size() < 4) {
        report_.warning(-1, osm_name("relation", relation.id),
                        "its " + role + " ways do not close into a ring (open at node " +
                            std::to_string(ring.back()) + "); that part is left out");
        continue;
      }
      Ring points;
      for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
        const auto p = points_.find(ring[i]);
        if (p == points_.end()) {
          ok = false;
          break;
        }
        points.push_back(p->second);
      }
      if (ok) result.push_back(std::move(points));
    }
    return result;
  }

  AreaSet multipolygon(const OsmRelation& relation) {
    bool ok = true;
    const std::vector<Ring> outer = rings(relation, "outer", ok);
    const std::vector<Ring> inner = rings(relation, "inner", ok);
    if (!ok) return {};
    std::vector<std::size_t> rejected;
    AreaSet set = clean(detail::union_of(outer, &rejected));
    if (!inner.empty()) set = difference(set, clean(detail::union_of(inner, &rejected)));
    if (!rejected.empty()) {
      report_.warning(-1, osm_name("relation", relation.id),
                      std::to_string(rejected.size()) +
                          " of its rings are not simple polygons; they are left out");
    }
    return set;
  }

  // The area set as map polygons: rings rounded to doubles may carry spikes and
  // pinches that the exact sets did not have; those are removed or split, and a
  // polygon that still is not simple is left out with a warning.
  AreaSet clean(const AreaSet& set, const std::string& what = "") {
    AreaSet result;
    for (const PolygonData& polygon : set) {
      std::vector<Ring> outers = detail::split_pinches(detail::clean_ring(polygon.outer));
      std::vector<Ring> holes;
      for (const Ring& hole : polygon.holes) {
        for (Ring& part : detail::split_pinches(detail::clean_ring(hole)))
          holes.push_back(std::move(part));
      }
      for (Ring& outer : outers) {
        if (!simple(outer)) {
          if (!what.empty()) {
            report_.warning(-1, "",
                            "a " + what + " polygon is not simple after rounding; left out");
          }
          continue;
        }
        PolygonData data;
        data.outer = std::move(outer);
        for (const Ring& hole : holes) {
          if (simple(hole) && detail::inside(data.outer, detail::centroid(hole)))
            data.holes.push_back(hole);
        }
        result.push_back(std::move(data));
      }
    }
    return result;
  }

 public:
  // polygon_ops on cleaned operands: its inputs must be simple polygons, which a
  // rounded result with a pinch is not.
  AreaSet join(const AreaSet& a, const AreaSet& b) {
    return clean(detail::join(clean(a), clean(b)));
  }
  AreaSet difference(const AreaSet& a, const AreaSet& b) {
    return clean(detail::difference(clean(a), clean(b)));
  }
  AreaSet intersection(const AreaSet& a, const AreaSet& b) {
    return clean(detail::intersection(clean(a), clean(b)));
  }
  AreaSet union_of(const std::vector<Ring>& rings) { return clean(detail::union_of(rings)); }

  void areas(MapData& out, const MapOptions& parameters) {
    const std::vector<Ring> caps = dead_end_caps(out, parameters);
    const std::vector<std::vector<AreaSet>> junction_parts = junction_parts_of_lanelets();
    std::vector<AreaSet> all_parts;
    for (const auto& parts : junction_parts) {
      for (const AreaSet& part : parts) all_parts.push_back(clean(part));
    }
    AreaSet junctions = clean(detail::union_of_sets(all_parts));
    // Lanelets wholly inside the junctions are left out of the union before the
    // difference: fewer constructed (rounded) vertices on shared edges.
    std::vector<Ring> passage_rings = caps;
    for (std::size_t k = 0; k < used_.size(); ++k) {
      const bool whole = !junction_parts[k].empty() && used_[k].length <= kShortLanelet;
      if (whole) continue;
      for (const PolygonData& polygon : used_[k].polygon) passage_rings.push_back(polygon.outer);
    }
    AreaSet passages = difference(union_of(passage_rings), junctions);
    junctions = clean(junctions, "intersection");
    passages = clean(passages, "passage");
    detail::add_areas(out, AreaKind::kPassage, "passage", passages);
    detail::add_areas(out, AreaKind::kIntersection, "intersection", junctions);
    other_areas(out);
  }

  // The passage beyond every dead end (see Cap).
  std::vector<Ring> dead_end_caps(const MapData& out, const MapOptions& parameters) const {
    std::set<std::string> froms;
    std::set<std::string> tos;
    for (const LaneData& lane : out.lanes) {
      froms.insert(lane.from);
      tos.insert(lane.to);
    }
    const double cap_length = parameters.robot_radius + 2.0 * parameters.grid_resolution + 0.05;
    std::vector<Ring> caps;
    for (const Lanelet& lanelet : used_) {
      if (lanelet.polygon.empty()) continue;
      for (const Cap& cap : lanelet.caps) {
        if ((cap.start ? tos : froms).count(cap.key) > 0) continue;  // not a dead end
        const Point2 shift{cap.direction.x * cap_length, cap.direction.y * cap_length};
        caps.push_back({cap.a,
                        cap.b,
                        {cap.b.x + shift.x, cap.b.y + shift.y},
                        {cap.a.x + shift.x, cap.a.y + shift.y}});
        // A lanelet tapering to a point has no width there: a disc around its end.
        const Point2 end{(cap.a.x + cap.b.x) * 0.5, (cap.a.y + cap.b.y) * 0.5};
        caps.push_back(detail::disc_ring(end, cap_length));
      }
    }
    return caps;
  }

  // Per lanelet, its parts of the junctions (one per overlap it takes part in):
  // lanelets whose outlines overlap although neither follows the other.
  std::vector<std::vector<AreaSet>> junction_parts_of_lanelets() {
    std::vector<std::vector<AreaSet>> junction_parts(used_.size());
    for (std::size_t i = 0; i < used_.size(); ++i) {
      for (std::size_t j = i + 1; j < used_.size(); ++j) {
        const Lanelet& a = used_[i];
        const Lanelet& b = used_[j];
        if (!overlap(a.box, b.box)) continue;
        if (follows(a, b) || follows(b, a)) continue;
        const AreaSet common = intersection(a.polygon, b.polygon);
        if (detail::area_of(common) < kMinOverlapArea) continue;
        const Bounds2 box = bounds_of(common);
        for (const std::size_t k : {i, j}) {
          const Lanelet& l = used_[k];
          // A short lanelet joins whole; a long one only its part near the overlap.
          if (l.length <= kShortLanelet) {
            if (junction_parts[k].empty()) junction_parts[k].push_back(l.polygon);
          } else {
            junction_parts[k].push_back(
                intersection(l.polygon, AreaSet{PolygonData{box_ring(box, kJunctionMargin), {}}}));
          }
        }
      }
    }
    return junction_parts;
  }

  // Parking multipolygons; keep-out areas, walls and fences as obstacles.
  void other_areas(MapData& out) {
    AreaSet parking;
    AreaSet obstacles;
    for (const OsmRelation& relation : osm_.relations) {
      const std::string* type = find_tag(relation.tags, "type");
      if (type == nullptr || *type != "multipolygon") continue;
      const std::string* subtype = find_tag(relation.tags, "subtype");
      if (subtype == nullptr) continue;
      if (*subtype == "parking") parking = join(parking, multipolygon(relation));
      if (*subtype == "keepout") obstacles = join(obstacles, multipolygon(relation));
    }
    std::vector<Ring> wall_rings;
    std::vector<Ring> keepout_rings;
    for (const OsmWay& way : osm_.ways) {
      if (bad_ways_.count(way.id) > 0) continue;
      const std::string* type = find_tag(way.tags, "type");
      const std::string* subtype = find_tag(way.tags, "subtype");
      const bool wall = type != nullptr && (*type == "wall" || *type == "fence");
      const bool keepout =
          (type != nullptr && *type == "keepout") || (subtype != nullptr && *subtype == "keepout");
      const bool closed = way.nodes.size() >= 4 && way.nodes.front() == way.nodes.back();
      if (!wall && !(keepout && closed)) continue;
      std::vector<Point2> points;
      for (const OsmId id : way.nodes) {
        const auto p = points_.find(id);
        if (p != points_.end()) points.push_back(p->second);
      }
      if (keepout && closed) {
        points.pop_back();
        keepout_rings.push_back(points);
      } else {
        for (std::size_t i = 1; i < points.size(); ++i) {
          if (points[i] != points[i - 1]) {
            wall_rings.push_back(detail::corridor_ring(points[i - 1], points[i], kWallWidth));
          }
        }
      }
    }
    obstacles = join(obstacles, union_of(keepout_rings));
    obstacles = join(obstacles, union_of(wall_rings));
    detail::add_areas(out, AreaKind::kParking, "parking", clean(parking, "parking"));
    detail::add_areas(out, AreaKind::kObstacle, "obstacle", clean(obstacles, "obstacle"));
  }

 private:
  const Lanelet2Options& options_;
  Reporter report_;
  OsmData osm_;
  std::unordered_map<OsmId, std::size_t> node_index_;
  std::unordered_map<OsmId, std::size_t> way_index_;
  std::unordered_map<OsmId, std::size_t> relation_index_;
  std::unordered_map<OsmId, Point2> points_;
  std::set<OsmId> bad_ways_;
  std::vector<Lanelet> used_;
};

}  // namespace

io::Diagnostics import_lanelet2_text(std::string_view text, const std::string& file,
                                     const Lanelet2Options& options, MapData& out) {
  out = MapData{};
  io::Diagnostics diagnostics;
  MapData data;
  Importer importer(file, options, diagnostics);
  const bool ok = importer.read(text, data);
  data.parameters.connect = ConnectMode::kNodes;
  if (ok) {
    // A large map gets a coarser grid than the default, so that its static layer
    // stays within kGridCells cells (the user's grid_resolution still wins).
    const Bounds2 b = importer.bounds();
    const double area = (b.max_x - b.min_x + 2.0) * (b.max_y - b.min_y + 2.0);
    const double resolution = data.parameters.grid_resolution;
    if (area / (resolution * resolution) > kGridCells) {
      const double step = 0.05;
      const double coarse = std::ceil(std::sqrt(area / kGridCells) / step) * step;
      data.parameters.grid_resolution = std::min(coarse, 5.0);
      std::ostringstream s;
      s << "the map spans " << std::lround(b.max_x - b.min_x) << " m x "
        << std::lround(b.max_y - b.min_y) << " m: grid_resolution set to "
        << data.parameters.grid_resolution << " m (from " << resolution
        << " m) to keep the static layer within 2^26 cells";
      detail::Reporter{file, diagnostics}.warning(-1, "", s.str());
    }
  }
  detail::apply_parameters(options.parameters, data.parameters, diagnostics);
  if (io::has_errors(diagnostics)) return diagnostics;
  importer.areas(data, data.parameters);
  detail::check_result(data, file, diagnostics);
  if (io::has_errors(diagnostics)) return diagnostics;
  data.name = detail::file_stem(file);
  out = std::move(data);
  return diagnostics;
}

io::Diagnostics import_lanelet2(const std::string& osm_file, const Lanelet2Options& options,
                                MapData& out) {
  out = MapData{};
  std::string text;
  io::Diagnostics diagnostics;
  if (!detail::read_input(osm_file, text, diagnostics)) return diagnostics;
  return import_lanelet2_text(text, osm_file, options, out);
}

}  // namespace laneplan::import
