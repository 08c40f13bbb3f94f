// Pieces shared by the JSON writers (plan results, coverage): numbers in their
// shortest round-trip form, strings escaped, lanes as {"lane": id, "piece": k}.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "laneplan/map.hpp"
#include "laneplan/route.hpp"

namespace laneplan::detail::json {

using Json = nlohmann::ordered_json;

// JSON has no NaN or infinity; nlohmann would write null there, which breaks the
// "number" type of the contract. A non-finite value is a bug upstream, but the
// output must stay parseable with the promised types, so it is written as 0.
inline double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

// Shortest text that reads back to the same double (std::to_chars), like
// nlohmann's, several times faster: a batch answer writes 10^4 numbers.
inline void append_num(std::string& out, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, finite_or_zero(v));
  if (res.ec == std::errc()) {
    out.append(buf, res.ptr);
  } else {
    out += '0';
  }
}

inline std::string num(double v) {
  std::string out;
  append_num(out, v);
  return out;
}

// Strings come from user files (ids in messages); invalid UTF-8 is replaced
// rather than thrown on, so a writer never fails on its input.
inline std::string dump(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

inline std::string str(const std::string& s) { return dump(Json(s)); }

/// The feature id of a lane (properties.id, or "#<index>").
inline std::string feature_id(const Map& map, const Lane& lane) {
  const LaneData& f = map.data().lanes[lane.source];
  return f.id.empty() ? "#" + std::to_string(f.feature_index) : f.id;
}

/// The lanes travelled, each {"lane": feature id, "piece": k}.
inline Json route_json(const Map& map, const std::vector<LaneIndex>& lanes) {
  Json route = Json::array();
  for (LaneIndex i : lanes) {
    if (i < 0 || static_cast<std::size_t>(i) >= map.lane_count()) continue;
    const Lane& l = map.lane(i);
    route.push_back(Json{{"lane", feature_id(map, l)}, {"piece", l.piece}});
  }
  return route;
}

/// A plan's route as driven (laneplan/route.hpp): lane steps as
/// {"lane": feature id, "piece": k, "length": m}, the parts off the lanes as
/// {"off_lane": "start_access" | "gap" | "goal_access" | "off_network", "length": m}.
inline Json route_json(const Map& map, const std::vector<RouteStep>& steps) {
  Json route = Json::array();
  for (const RouteStep& s : steps) {
    if (s.kind != RouteStepKind::kLane) {
      route.push_back(Json{{"off_lane", to_string(s.kind)}, {"length", finite_or_zero(s.length)}});
      continue;
    }
    if (s.lane < 0 || static_cast<std::size_t>(s.lane) >= map.lane_count()) continue;
    const Lane& l = map.lane(s.lane);
    route.push_back(Json{
        {"lane", feature_id(map, l)}, {"piece", l.piece}, {"length", finite_or_zero(s.length)}});
  }
  return route;
}

}  // namespace laneplan::detail::json
