// A plan result as text: JSON (the CLI's object, a batch answer line), GeoJSON
// and CSV (docs/output.md).
#pragma once

#include <string>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {

/// The CLI's JSON object: status, message, case, length, cost, metrics
/// (result.metrics, or compute_metrics of the path when it has none), time_us (this one run's
/// result.timing.total_us), route (the lanes travelled, each {"lane": feature id, "piece": k}),
/// legs, curvature and path (docs/output.md).
std::string plan_to_json(const Map& map, const PlanResult& result);
/// As above, with time_us the total times of repeated runs (laneplan plan --repeat).
std::string plan_to_json(const Map& map, const PlanResult& result, const RunTimes& times);
/// One answer line of `laneplan batch`: the same members as plan_to_json, with
/// "id" (id_json, a JSON value's text) first, metrics only when the result has
/// them (PlannerOptions::metrics, `--metrics`) and time_us a number; compact,
/// without a line break.
std::string plan_to_json_line(const Map& map, const PlanResult& result, const std::string& id_json);
/// FeatureCollection: the path LineString (status, case, length, metrics as in
/// plan_to_json) and the two cut segments.
std::string plan_to_geojson(const Map& map, const PlanResult& result);
/// "x,y,theta,lane_id" header and one row a point (lane_id empty on a cut).
std::string plan_to_csv(const Map& map, const PlanResult& result);

}  // namespace laneplan
