// The semantic GeoJSON file (docs/design.md §2): areas (Polygon / MultiPolygon) and
// lanes (LineString). Every bad feature is reported with its index and id and
// left out; the caller refuses the map when any error was reported.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/limits.hpp"
#include "io/parts.hpp"
#include "laneplan/io.hpp"

namespace laneplan::io {

namespace {

using nlohmann::json;

// Coordinates beyond this are a unit mistake (io/limits.hpp).

// Thrown inside the geometry readers for the first problem of a geometry; caught
// per feature so that the other features are still checked.
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a JSON value is, for messages ("a string \"x\"", "an array").
std::string describe(const json& value) {
  if (value.is_string()) return "the string \"" + value.get<std::string>() + "\"";
  if (value.is_number()) return "the number " + value.dump();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_null()) return "null";
  return std::string(value.is_array() ? "an array" : "an object");
}

Point2 read_position(const json& position, const std::string& where) {
  if (!position.is_array()) {
    throw GeometryError(where + " must be a position [x, y], got " + describe(position));
  }
  const std::size_t n = position.size();
  if (n < 2 || n > 3) {
    throw GeometryError(where + " has " + std::to_string(n) +
                        " numbers; a position is [x, y] or [x, y, z]");
  }
  static const char* const kAxis[] = {"x", "y", "z"};
  double values[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const json& c = position[i];
    if (!c.is_number()) {
      throw GeometryError(where + " coordinate " + kAxis[i] + " must be a number, got " +
                          describe(c));
    }
    values[i] = c.get<double>();
    if (!std::isfinite(values[i])) {
      throw GeometryError(where + " coordinate " + kAxis[i] + " is not finite");
    }
    // z is ignored, so only x and y need to be plausible map coordinates.
    if (i < 2 && std::abs(values[i]) > limits::kMaxCoordinate) {
      throw GeometryError(where + " coordinate " + kAxis[i] + " = " + number_text(values[i]) +
                          " is absurd (|c| > " + std::string(limits::kMaxCoordinateText) + " m)");
    }
  }
  return {values[0], values[1]};
}

const json& require_array(const json& value, const std::string& what) {
  if (!value.is_array()) throw GeometryError(what + " must be an array, got " + describe(value));
  return value;
}

std::size_t distinct_count(std::vector<Point2> points) {
  const auto less = [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  };
  std::sort(points.begin(), points.end(), less);
  return static_cast<std::size_t>(std::unique(points.begin(), points.end()) - points.begin());
}

// A ring without exact repeats of consecutive vertices: GeoJSON repeats the first
// vertex at the end, GIS tools sometimes double a vertex, and both would make a
// valid ring look non-simple to the exact predicates.
Ring read_ring(const json& coordinates, const std::string& where) {
  require_array(coordinates, where);
  Ring ring;
  ring.reserve(coordinates.size());
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const Point2 p = read_position(coordinates[i], where + ", vertex " + std::to_string(i));
    if (ring.empty() || ring.back() != p) ring.push_back(p);
  }
  while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
  const std::size_t distinct = distinct_count(ring);
  if (distinct < 3) {
    throw GeometryError(where + " has " + std::to_string(distinct) +
                        " distinct vertices; a ring needs at least 3");
  }
  return ring;
}

// where is "" for a Polygon and "polygon 2, " inside a MultiPolygon.
PolygonData read_polygon(const json& coordinates, const std::string& where) {
  const std::string name = where.empty() ? std::string("Polygon coordinates") : where + "rings";
  require_array(coordinates, name);
  if (coordinates.empty()) throw GeometryError(name + " are empty; a polygon needs an outer ring");
  PolygonData polygon;
  polygon.outer = read_ring(coordinates[0], where + "outer ring");
  for (std::size_t i = 1; i < coordinates.size(); ++i) {
    polygon.holes.push_back(read_ring(coordinates[i], where + "hole " + std::to_string(i - 1)));
  }
  return polygon;
}

std::vector<PolygonData> read_area_geometry(const std::string& type, const json& coordinates) {
  if (type == "Polygon") return {read_polygon(coordinates, "")};
  require_array(coordinates, "MultiPolygon coordinates");
  if (coordinates.empty()) throw GeometryError("MultiPolygon has no polygons");
  std::vector<PolygonData> polygons;
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    polygons.push_back(read_polygon(coordinates[i], "polygon " + std::to_string(i) + ", "));
  }
  return polygons;
}

std::vector<Point2> read_lane_geometry(const json& coordinates) {
  require_array(coordinates, "LineString coordinates");
  std::vector<Point2> points;
  points.reserve(coordinates.size());
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    points.push_back(read_position(coordinates[i], "vertex " + std::to_string(i)));
  }
  const std::size_t distinct = distinct_count(points);
  if (distinct < 2) {
    throw GeometryError("lane has " + std::to_string(distinct) +
                        " distinct vertices; a lane needs at least 2");
  }
  return points;
}

// The features read so far. Deques: a vector of 10^6 lanes grown one at a time
// would move every lane about twenty times (a fifth of the load); these are moved
// once, into MapData, when the collection is known to be good.
struct Features {
  std::deque<AreaData> areas;
  std::deque<LaneData> lanes;
};

// Collects the problems of one feature under its index and id.
struct FeatureReport {
  const std::string& file;
  long index;
  std::string id;
  Diagnostics& diagnostics;
  bool failed = false;

  void error(const std::string& message) {
    diagnostics.push_back({Severity::kError, file, index, id, message});
    failed = true;
  }
};

std::optional<AreaKind> area_kind(const std::string& kind) {
  if (kind == "passage") return AreaKind::kPassage;
  if (kind == "intersection") return AreaKind::kIntersection;
  if (kind == "parking") return AreaKind::kParking;
  if (kind == "obstacle") return AreaKind::kObstacle;
  return std::nullopt;
}

// properties.id as text; integers are written the way JSON wrote them.
std::string read_id(const json& properties, FeatureReport& report) {
  if (!properties.is_object()) return "";
  const auto it = properties.find("id");
  if (it == properties.end() || it->is_null()) return "";
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number_integer()) return it->dump();
  report.error("properties.id must be a string or an integer, got " + describe(*it));
  return "";
}

// The geometry object of a feature, with its type checked against the kind.
// Returns nullptr after reporting when the feature cannot have that geometry.
const json* checked_geometry(const json& feature, const std::string& kind, bool is_lane,
                             FeatureReport& report) {
  const char* expected = is_lane ? "a LineString" : "a Polygon or MultiPolygon";
  const auto it = feature.find("geometry");
  if (it == feature.end() || it->is_null()) {
    report.error(std::string(it == feature.end() ? "geometry is missing" : "geometry is null") +
                 "; a " + kind + " needs " + expected);
    return nullptr;
  }
  if (!it->is_object() || !it->contains("type") || !(*it)["type"].is_string()) {
    report.error("geometry must be a GeoJSON geometry object with a type");
    return nullptr;
  }
  const std::string type = (*it)["type"].get<std::string>();
  const bool fits = is_lane ? type == "LineString" : type == "Polygon" || type == "MultiPolygon";
  if (!fits) {
    report.error("geometry type " + type + " does not fit kind " + kind + ", which needs " +
                 expected);
    return nullptr;
  }
  if (!it->contains("coordinates")) {
    report.error(type + " geometry has no coordinates");
    return nullptr;
  }
  return &*it;
}

// properties.from / properties.to: a node id, a non-empty string or an integer
// (written the way JSON wrote it, like properties.id).
void read_node(const json& properties, const char* key, std::string& out, FeatureReport& report) {
  const auto it = properties.find(key);
  if (it == properties.end() || it->is_null()) return;
  if (it->is_string() && !it->get<std::string>().empty()) {
    out = it->get<std::string>();
  } else if (it->is_number_integer()) {
    out = it->dump();
  } else {
    report.error(std::string("properties.") + key +
                 " must be a node id (a non-empty string or an integer), got " + describe(*it));
  }
}

// Properties the format does not define are kept as JSON text and written back.
void read_extra_properties(const json& properties, LaneData& lane) {
  static const char* const kKnown[] = {"kind", "id", "closed", "speed_limit", "from", "to", "cost"};
  for (const auto& [key, value] : properties.items()) {
    const bool known = std::any_of(std::begin(kKnown), std::end(kKnown),
                                   [&key = key](const char* k) { return key == k; });
    if (!known) lane.extra.emplace_back(key, value.dump());
  }
}

void read_lane_properties(const json& properties, LaneData& lane, FeatureReport& report) {
  if (const auto it = properties.find("closed"); it != properties.end() && !it->is_null()) {
    if (it->is_boolean()) {
      lane.closed = it->get<bool>();
    } else {
      report.error("properties.closed must be true or false, got " + describe(*it));
    }
  }
  if (const auto it = properties.find("speed_limit"); it != properties.end() && !it->is_null()) {
    const double value = it->is_number() ? it->get<double>() : 0.0;
    if (it->is_number() && std::isfinite(value) && value > 0.0) {
      lane.speed_limit = value;
    } else {
      report.error("properties.speed_limit must be a positive number (m/s), got " + describe(*it));
    }
  }
  read_node(properties, "from", lane.from, report);
  read_node(properties, "to", lane.to, report);
  read_extra_properties(properties, lane);
  if (const auto it = properties.find("cost"); it != properties.end() && !it->is_null()) {
    const double value = it->is_number() ? it->get<double>() : 0.0;
    if (it->is_number() && std::isfinite(value) && value > 0.0) {
      lane.cost = value;
    } else {
      report.error("properties.cost must be a finite number > 0 (the lane's travel cost), got " +
                   describe(*it));
    }
  }
}

void read_lane(const json& feature, const json& properties, FeatureReport& report, Features& out) {
  LaneData lane;
  lane.id = report.id;
  lane.feature_index = report.index;
  read_lane_properties(properties, lane, report);
  const json* geometry = checked_geometry(feature, "lane", true, report);
  if (geometry == nullptr) return;
  try {
    lane.points = read_lane_geometry((*geometry)["coordinates"]);
  } catch (const GeometryError& e) {
    report.error(e.what());
  }
  if (!report.failed) out.lanes.push_back(std::move(lane));
}

void read_area(const json& feature, AreaKind kind, FeatureReport& report, Features& out) {
  AreaData area;
  area.kind = kind;
  area.id = report.id;
  area.feature_index = report.index;
  const json* geometry = checked_geometry(feature, to_string(kind), false, report);
  if (geometry == nullptr) return;
  try {
    area.polygons =
        read_area_geometry((*geometry)["type"].get<std::string>(), (*geometry)["coordinates"]);
  } catch (const GeometryError& e) {
    report.error(e.what());
  }
  if (!report.failed) out.areas.push_back(std::move(area));
}

void read_feature(const json& feature, FeatureReport& report, Features& out) {
  if (!feature.is_object()) {
    report.error("a feature must be a GeoJSON Feature object, got " + describe(feature));
    return;
  }
  const auto type = feature.find("type");
  if (type == feature.end() || !type->is_string() || type->get<std::string>() != "Feature") {
    report.error("feature type must be \"Feature\", got " +
                 (type == feature.end() ? std::string("nothing") : describe(*type)));
    return;
  }
  static const json kNoProperties = json::object();
  const auto props = feature.find("properties");
  const json& properties = props == feature.end() || props->is_null() ? kNoProperties : *props;
  if (!properties.is_object()) {
    report.error("properties must be an object, got " + describe(properties));
    return;
  }
  report.id = read_id(properties, report);
  const auto kind = properties.find("kind");
  if (kind == properties.end() || !kind->is_string()) {
    report.error(std::string(kind == properties.end() ? "properties.kind is missing"
                                                      : "properties.kind must be a string") +
                 " (one of passage, intersection, parking, obstacle, lane)");
    return;
  }
  const std::string name = kind->get<std::string>();
  if (name == "lane") {
    read_lane(feature, properties, report, out);
  } else if (const auto area = area_kind(name)) {
    read_area(feature, *area, report, out);
  } else {
    report.error("unknown kind \"" + name +
                 "\" (expected passage, intersection, parking, obstacle or lane)");
  }
}

// nlohmann prefixes its messages with "[json.exception.parse_error.101] ".
std::string without_exception_tag(const std::string& what) {
  const std::size_t end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                            : what;
}

// The checks of the collection itself; its features are read as they are parsed
// (FeatureStream). Returns false after reporting when it is not a collection.
bool check_collection(const json& root, const std::string& file, Diagnostics& diagnostics) {
  const auto fail = [&](const std::string& message) {
    diagnostics.push_back({Severity::kError, file, -1, "", message});
    return false;
  };
  if (!root.is_object()) {
    return fail("the semantic file must be a GeoJSON FeatureCollection object, got " +
                describe(root));
  }
  const auto type = root.find("type");
  if (type == root.end() || !type->is_string() || type->get<std::string>() != "FeatureCollection") {
    return fail("the semantic file must be a GeoJSON FeatureCollection; its type is " +
                (type == root.end() ? std::string("missing") : describe(*type)));
  }
  const auto features = root.find("features");
  if (features == root.end() || !features->is_array()) {
    return fail("the FeatureCollection must have a features array");
  }
  return true;
}

// The parser's callback: reads each element of the root's "features" array as soon
// as it is parsed and then drops its tree, so that a file of 10^6 features never
// holds more than one feature's tree (the whole tree would take ~10 times the
// text), and the features array stays empty (nlohmann looks for a dropped element
// from the array's start: a kept array would make that quadratic). What it reads
// is kept apart until the collection itself is known to be good. A repeated
// "features" key starts over, like the tree's last-one-wins.
class FeatureStream {
 public:
  explicit FeatureStream(const std::string& file) : file_(file) {}

  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    using Event = json::parse_event_t;
    if (depth == 1) {
      if (event == Event::key) {
        in_features_ = parsed.is_string() && parsed.get_ref<const std::string&>() == "features";
      } else if (event == Event::array_start && in_features_) {
        reading_ = true;
        index_ = 0;
        data_.areas.clear();
        data_.lanes.clear();
        diagnostics_.clear();
      } else if (event == Event::array_end || event == Event::object_end) {
        reading_ = false;
      }
      return true;
    }
    if (depth != 2 || !reading_) return true;
    if (event != Event::object_end && event != Event::array_end && event != Event::value) {
      return true;
    }
    FeatureReport report{file_, index_++, "", diagnostics_};
    try {
      read_feature(parsed, report, data_);
    } catch (const json::exception& e) {
      // Not expected (every access is type-checked first); kept so that a missed
      // case is a clear error instead of an escaping library exception.
      report.error("unexpected GeoJSON structure: " + without_exception_tag(e.what()));
    }
    return false;  // drop the feature's tree
  }

  // Moves what was read into out and diagnostics.
  void take(MapData& out, Diagnostics& diagnostics) {
    out.areas.reserve(out.areas.size() + data_.areas.size());
    out.lanes.reserve(out.lanes.size() + data_.lanes.size());
    for (AreaData& area : data_.areas) out.areas.push_back(std::move(area));
    for (LaneData& lane : data_.lanes) out.lanes.push_back(std::move(lane));
    for (Diagnostic& d : diagnostics_) diagnostics.push_back(std::move(d));
  }

 private:
  const std::string& file_;
  bool in_features_ = false;  // the last key of the root object is "features"
  bool reading_ = false;      // inside the root's features array
  long index_ = 0;
  Features data_;
  Diagnostics diagnostics_;
};

// Where a SAX parse stops. nlohmann's out_of_range errors (a number that
// overflows to infinity, the only way JSON text can hold a non-finite coordinate)
// carry no position, so the text is parsed a second time to find it.
class ErrorPosition : public nlohmann::json_sax<json> {
 public:
  std::size_t position = 0;

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t byte, const std::string& token,
                   const nlohmann::detail::exception&) override {
    // byte counts the characters read, up to and including the bad token.
    position = byte >= token.size() ? byte - token.size() : 0;
    return false;
  }
};

// "line 3, column 7" of the byte at 0-based offset (1-based, as editors count).
std::string line_and_column(std::string_view text, std::size_t offset) {
  const std::size_t end = std::min(offset, text.size());
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string parse_error_text(std::string_view text, const json::exception& e) {
  if (dynamic_cast<const json::parse_error*>(&e) != nullptr) {
    return without_exception_tag(e.what());
  }
  ErrorPosition sax;
  json::sax_parse(text.begin(), text.end(), &sax);
  return "at " + line_and_column(text, sax.position) + ": " + without_exception_tag(e.what());
}

}  // namespace

std::string parse_json(std::string_view text, nlohmann::json& out) {
  try {
    out = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    return "invalid JSON: " + parse_error_text(text, e);
  }
  return "";
}

void parse_semantic(std::string_view text, const std::string& file, MapData& out,
                    Diagnostics& diagnostics) {
  FeatureStream stream(file);
  json root;
  try {
    // The callback is copied into the parser: it holds a reference to stream.
    root = json::parse(text.begin(), text.end(),
                       [&stream](int depth, json::parse_event_t event, json& parsed) {
                         return stream(depth, event, parsed);
                       });
  } catch (const json::exception& e) {
    diagnostics.push_back(
        {Severity::kError, file, -1, "", "invalid JSON: " + parse_error_text(text, e)});
    return;
  }
  if (check_collection(root, file, diagnostics)) stream.take(out, diagnostics);
}

}  // namespace laneplan::io
