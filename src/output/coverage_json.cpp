// The JSON of `laneplan cover`: a lane tour or a mission, laid out like plan's
// (figures first, one path point a line).
#include <sstream>
#include <string>

#include "laneplan/cover_output.hpp"
#include "output/json_common.hpp"

namespace laneplan {
namespace {

using detail::json::dump;
using detail::json::finite_or_zero;
using detail::json::Json;
using detail::json::num;
using detail::json::route_json;
using detail::json::str;

Json points_json(const std::vector<Point2>& points) {
  Json out = Json::array();
  for (const Point2& p : points) out.push_back(Json::array({p.x, p.y}));
  return out;
}

/// "path": one [x, y, theta] (and `mark(i)` when given) a line.
template <typename Mark>
void write_path(std::ostringstream& out, const Path& path, Mark mark) {
  out << "  \"path\": [";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PathPoint& p = path[i];
    out << (i == 0 ? "\n    [" : ",\n    [") << num(p.x) << ", " << num(p.y) << ", " << num(p.theta)
        << mark(i) << "]";
  }
  out << (path.empty() ? "]\n" : "\n  ]\n");
}

Json leg_json(const Map& map, const std::optional<PlanResult>& leg) {
  if (!leg) return nullptr;
  return Json{{"case", to_string(leg->plan_case)},
              {"length", finite_or_zero(leg->length)},
              {"cost", finite_or_zero(leg->cost)},
              {"route", route_json(map, driven_route(map, *leg))}};
}

Json area_json(const AreaCoverage& a) {
  return Json{{"id", a.id},
              {"angle_deg", finite_or_zero(a.angle * 180.0 / 3.14159265358979323846)},
              {"reversed", a.reversed},
              {"cells", a.cells.size()},
              {"swaths", a.swaths.size()},
              {"grid_cells", a.grid_cells},
              {"covered", a.covered},
              {"coverage", finite_or_zero(a.coverage)},
              {"overlap", finite_or_zero(a.overlap)},
              {"length", finite_or_zero(a.length)},
              {"turns", a.turns},
              {"uncovered", points_json(a.uncovered)}};
}

Json part_json(const Map& map, const Mission& m, const MissionPart& p) {
  Json j{{"kind", to_string(p.kind)},
         {"first_point", p.first_point},
         {"last_point", p.last_point},
         {"length", finite_or_zero(p.length)}};
  if (p.kind == PartKind::kSweep) {
    j["area"] = m.areas[p.area].id;
  } else {
    j["to"] = p.area < m.areas.size() ? Json(m.areas[p.area].id) : Json("start");
    j["case"] = to_string(p.transit->plan_case);
    j["cost"] = finite_or_zero(p.transit->cost);
    j["route"] = route_json(map, driven_route(map, *p.transit));
  }
  return j;
}

}  // namespace

std::string tour_to_json(const Map& map, const LaneTour& t, double time_ms) {
  std::ostringstream out;
  out << "{\n";
  out << "  \"status\": " << str(to_string(t.status)) << ",\n";
  out << "  \"message\": " << str(t.message) << ",\n";
  out << "  \"length\": " << num(t.length) << ",\n";
  out << "  \"cost\": " << num(t.cost) << ",\n";
  out << "  \"tour_cost\": " << num(t.tour_cost) << ",\n";
  out << "  \"bound\": " << num(t.bound) << ",\n";
  out << "  \"balance_bound\": " << num(t.balance_bound) << ",\n";
  out << "  \"gap\": " << num(t.gap) << ",\n";
  out << "  \"deadhead\": " << num(t.deadhead) << ",\n";
  out << "  \"required\": " << t.required << ",\n";
  out << "  \"required_length\": " << num(t.required_length) << ",\n";
  out << "  \"parts\": " << t.parts << ",\n";
  out << "  \"time_ms\": " << num(time_ms) << ",\n";
  out << "  \"unreachable\": " << dump(route_json(map, t.unreachable)) << ",\n";
  out << "  \"leg_out\": " << dump(leg_json(map, t.leg_out)) << ",\n";
  out << "  \"leg_back\": " << dump(leg_json(map, t.leg_back)) << ",\n";
  out << "  \"route\": " << dump(route_json(map, driven_route(map, t))) << ",\n";
  write_path(out, t.path, [](std::size_t) { return ""; });
  out << "}\n";
  return out.str();
}

std::string mission_to_json(const Map& map, const Mission& m, double time_ms) {
  std::ostringstream out;
  out << "{\n";
  out << "  \"status\": " << str(to_string(m.status)) << ",\n";
  out << "  \"message\": " << str(m.message) << ",\n";
  out << "  \"length\": " << num(m.length) << ",\n";
  out << "  \"sweep_length\": " << num(m.sweep_length) << ",\n";
  out << "  \"transit_length\": " << num(m.transit_length) << ",\n";
  out << "  \"transit_cost\": " << num(m.transit_cost) << ",\n";
  out << "  \"turns\": " << m.turns << ",\n";
  out << "  \"coverage\": " << num(m.coverage) << ",\n";
  out << "  \"overlap\": " << num(m.overlap) << ",\n";
  out << "  \"order_exact\": " << (m.order_exact ? "true" : "false") << ",\n";
  out << "  \"time_ms\": " << num(time_ms) << ",\n";
  out << "  \"areas\": [";
  for (std::size_t i = 0; i < m.areas.size(); ++i)
    out << (i == 0 ? "\n    " : ",\n    ") << dump(area_json(m.areas[i]));
  out << (m.areas.empty() ? "],\n" : "\n  ],\n");
  out << "  \"parts\": [";
  for (std::size_t i = 0; i < m.parts.size(); ++i)
    out << (i == 0 ? "\n    " : ",\n    ") << dump(part_json(map, m, m.parts[i]));
  out << (m.parts.empty() ? "],\n" : "\n  ],\n");
  // Each point's part; the joint points of a sweep and a transit are the sweep's.
  std::vector<const char*> kind(m.path.size(), "transit");
  for (const MissionPart& p : m.parts)
    if (p.kind == PartKind::kSweep)
      for (std::size_t i = p.first_point; i <= p.last_point && i < kind.size(); ++i)
        kind[i] = "sweep";
  write_path(out, m.path, [&](std::size_t i) { return std::string(", \"") + kind[i] + "\""; });
  out << "}\n";
  return out.str();
}

}  // namespace laneplan
