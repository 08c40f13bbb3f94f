// Text writers of plan results: the CLI's JSON object, GeoJSON and CSV.
// Values go through nlohmann_json so that strings are escaped and numbers are
// printed in their shortest round-trip form; the layout is written by hand so
// that a long path stays one point a line instead of five.
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "laneplan/metrics.hpp"
#include "laneplan/plan_output.hpp"
#include "output/json_common.hpp"

namespace laneplan {
namespace {

using detail::json::append_num;
using detail::json::dump;
using detail::json::finite_or_zero;
using detail::json::Json;
using detail::json::num;
using detail::json::route_json;
using detail::json::str;

// d_e and theta_e are NaN on a map without lanes: not defined, so null.
Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// The result's metrics, or those of its path when it has none
/// (PlannerOptions::metrics off).
PathMetrics metrics_of(const Map& map, const PlanResult& result) {
  return result.metrics ? *result.metrics : compute_metrics(map, result.path);
}

Json metrics_json(const PathMetrics& metrics) {
  Json j;
  j["length"] = finite_or_zero(metrics.length);
  j["d_e"] = number_or_null(metrics.d_e);
  j["theta_e"] = number_or_null(metrics.theta_e);
  return j;
}

Json legs_json(const Map& map, const PlanResult& result) {
  Json legs = Json::array();
  for (const PlanLeg& leg : result.legs)
    legs.push_back(Json{{"status", to_string(leg.status)},
                        {"message", leg.message},
                        {"case", to_string(leg.plan_case)},
                        {"length", finite_or_zero(leg.length)},
                        {"cost", finite_or_zero(leg.cost)},
                        {"first_point", leg.first_point},
                        {"last_point", leg.last_point},
                        {"route", route_json(map, driven_route(map, leg))}});
  return legs;
}

Json curvature_json(const PathCurvature& c) {
  return Json{{"max", finite_or_zero(c.max)}, {"rms", finite_or_zero(c.rms)}};
}

Json turn_json(const TurnInPlace& t) {
  return Json{{"start", finite_or_zero(t.start)}, {"goal", finite_or_zero(t.goal)}};
}

Json warnings_json(const std::vector<PlanWarning>& warnings) {
  Json out = Json::array();
  for (const PlanWarning& w : warnings)
    out.push_back(Json{{"at", Json::array({finite_or_zero(w.where.x), finite_or_zero(w.where.y)})},
                       {"message", w.message}});
  return out;
}

Json position(double x, double y) { return Json::array({finite_or_zero(x), finite_or_zero(y)}); }

// A LineString needs two positions: a one-point line (start == goal, or a start
// exactly on its lane) is written as that point twice, an empty one as null.
Json line_geometry(const std::vector<Point2>& points) {
  if (points.empty()) return nullptr;
  Json coords = Json::array();
  for (const Point2& p : points) coords.push_back(position(p.x, p.y));
  if (points.size() == 1) coords.push_back(coords.front());
  return Json{{"type", "LineString"}, {"coordinates", coords}};
}

std::vector<Point2> path_points(const Path& path) {
  std::vector<Point2> out;
  out.reserve(path.size());
  for (const PathPoint& p : path) out.push_back({p.x, p.y});
  return out;
}

Json lane_names(const Map& map, const std::vector<LaneIndex>& lanes) {
  Json names = Json::array();
  for (LaneIndex i : lanes) {
    if (i >= 0 && static_cast<std::size_t>(i) < map.lane_count()) names.push_back(map.lane(i).name);
  }
  return names;
}

Json feature(Json geometry, Json properties) {
  return Json{{"type", "Feature"}, {"properties", std::move(properties)}, {"geometry", geometry}};
}

// Shortest text that reads back to the same double (std::to_chars), so CSV
// values round-trip like the JSON ones.
std::string csv_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, finite_or_zero(v));
  return res.ec == std::errc() ? std::string(buf, res.ptr) : std::string("0");
}

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
// Lane names come from user ids, so they can contain any of these.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string plan_to_json(const Map& map, const PlanResult& result, const RunTimes& times) {
  std::ostringstream out;
  out << "{\n";
  out << "  \"status\": " << str(to_string(result.status)) << ",\n";
  out << "  \"message\": " << str(result.message) << ",\n";
  out << "  \"case\": " << str(to_string(result.plan_case)) << ",\n";
  out << "  \"length\": " << num(result.length) << ",\n";
  out << "  \"cost\": " << num(result.cost) << ",\n";
  out << "  \"metrics\": " << dump(metrics_json(metrics_of(map, result))) << ",\n";
  out << "  \"time_us\": {\"median\": " << num(times.total.median)
      << ", \"min\": " << num(times.total.min) << ", \"max\": " << num(times.total.max)
      << ", \"runs\": " << times.runs << "},\n";
  out << "  \"route\": " << dump(route_json(map, driven_route(map, result))) << ",\n";
  out << "  \"legs\": [";
  const Json legs = legs_json(map, result);
  for (std::size_t i = 0; i < legs.size(); ++i)
    out << (i == 0 ? "\n    " : ",\n    ") << dump(legs[i]);
  out << (legs.empty() ? "],\n" : "\n  ],\n");
  out << "  \"curvature\": " << dump(curvature_json(result.curvature)) << ",\n";
  out << "  \"turn_in_place\": " << dump(turn_json(result.turn_in_place)) << ",\n";
  out << "  \"warnings\": " << dump(warnings_json(result.warnings)) << ",\n";
  out << "  \"path\": [";
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    const PathPoint& p = result.path[i];
    out << (i == 0 ? "\n    [" : ",\n    [") << num(p.x) << ", " << num(p.y) << ", " << num(p.theta)
        << "]";
  }
  out << (result.path.empty() ? "]\n" : "\n  ]\n");
  out << "}\n";
  return out.str();
}

std::string plan_to_json(const Map& map, const PlanResult& result) {
  return plan_to_json(map, result, summarize({result.timing}));
}

std::string plan_to_json_line(const Map& map, const PlanResult& result,
                              const std::string& id_json) {
  std::string out = "{\"id\":" + (id_json.empty() ? std::string("null") : id_json);
  out += ",\"status\":" + str(to_string(result.status));
  out += ",\"message\":" + str(result.message);
  out += ",\"case\":" + str(to_string(result.plan_case));
  out += ",\"length\":" + num(result.length);
  out += ",\"cost\":" + num(result.cost);
  if (result.metrics) out += ",\"metrics\":" + dump(metrics_json(*result.metrics));
  out += ",\"time_us\":" + num(result.timing.total_us);
  out += ",\"route\":" + dump(route_json(map, driven_route(map, result)));
  out += ",\"legs\":" + dump(legs_json(map, result));
  out += ",\"curvature\":" + dump(curvature_json(result.curvature));
  out += ",\"turn_in_place\":" + dump(turn_json(result.turn_in_place));
  out += ",\"warnings\":" + dump(warnings_json(result.warnings));
  out += ",\"path\":[";
  out.reserve(out.size() + 64 * result.path.size());
  for (std::size_t i = 0; i < result.path.size(); ++i) {
    const PathPoint& p = result.path[i];
    out += i > 0 ? ",[" : "[";
    append_num(out, p.x);
    out += ',';
    append_num(out, p.y);
    out += ',';
    append_num(out, p.theta);
    out += ']';
  }
  out += "]}";
  return out;
}

std::string plan_to_geojson(const Map& map, const PlanResult& result) {
  Json path_props;
  path_props["role"] = "path";
  path_props["status"] = to_string(result.status);
  path_props["message"] = result.message;
  path_props["case"] = to_string(result.plan_case);
  path_props["length"] = finite_or_zero(result.length);
  path_props["cost"] = finite_or_zero(result.cost);
  path_props["metrics"] = metrics_json(metrics_of(map, result));
  path_props["lanes"] = lane_names(map, result.lanes);
  path_props["route"] = route_json(map, driven_route(map, result));
  path_props["curvature"] = curvature_json(result.curvature);
  path_props["turn_in_place"] = turn_json(result.turn_in_place);
  path_props["warnings"] = warnings_json(result.warnings);

  // A failed plan still yields its path feature (geometry null) so that the
  // status and reason are in the file the user asked for.
  std::vector<Json> features;
  features.push_back(feature(line_geometry(path_points(result.path)), path_props));
  features.push_back(feature(line_geometry(result.start_cut), Json{{"role", "start_cut"}}));
  features.push_back(feature(line_geometry(result.goal_cut), Json{{"role", "goal_cut"}}));
  // Each leg on its own (start -> via 0 -> ... -> goal), for a viewer to colour.
  for (std::size_t k = 0; k < result.legs.size(); ++k) {
    const PlanLeg& leg = result.legs[k];
    std::vector<Point2> points;
    for (std::size_t i = leg.first_point; i <= leg.last_point && i < result.path.size(); ++i)
      points.push_back({result.path[i].x, result.path[i].y});
    Json props{{"role", "leg"},
               {"leg", k},
               {"status", to_string(leg.status)},
               {"case", to_string(leg.plan_case)},
               {"length", finite_or_zero(leg.length)},
               {"cost", finite_or_zero(leg.cost)},
               {"route", route_json(map, driven_route(map, leg))}};
    features.push_back(feature(line_geometry(points), std::move(props)));
  }

  std::string out = "{\"type\": \"FeatureCollection\", \"features\": [\n";
  for (std::size_t i = 0; i < features.size(); ++i) {
    out += dump(features[i]);
    out += i + 1 < features.size() ? ",\n" : "\n";
  }
  out += "]}\n";
  return out;
}

std::string plan_to_csv(const Map& map, const PlanResult& result) {
  std::string out = "x,y,theta,lane_id\n";
  for (const PathPoint& p : result.path) {
    out += csv_number(p.x) + ',' + csv_number(p.y) + ',' + csv_number(p.theta) + ',';
    if (p.lane >= 0 && static_cast<std::size_t>(p.lane) < map.lane_count()) {
      out += csv_field(map.lane(p.lane).name);
    }
    out += '\n';
  }
  return out;
}

}  // namespace laneplan
