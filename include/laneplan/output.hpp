// Writing plan results: JSON, GeoJSON, CSV, and SVG drawings of a map.
#pragma once

#include <ostream>
#include <string>

#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {

/// Planning times of repeated runs, microseconds.
struct RunTimes {
  double median = 0.0, min = 0.0, max = 0.0;
  int runs = 0;
};

/// The CLI's JSON object: status, message, case, length, metrics, time_us, path.
std::string plan_to_json(const PlanResult& result, const PathMetrics& metrics,
                         const RunTimes& times);
/// FeatureCollection: the path LineString (status, case, length, metrics) and the
/// two cut segments.
std::string plan_to_geojson(const Map& map, const PlanResult& result, const PathMetrics& metrics);
/// "x,y,theta,lane_id" header and one row a point (lane_id empty on a cut).
std::string plan_to_csv(const Map& map, const PlanResult& result);

struct SvgOptions {
  /// Pixels per metre. DEFAULT: 10
  double scale = 10.0;
  /// Draw the static layer's obstacle cells. DEFAULT: true
  bool draw_static_layer = true;
};

/// An SVG of the map (areas by kind, obstacles, lanes with arrows) and, when
/// result is given and ok, the path with its cuts.
std::string render_svg(const Map& map, const PlanResult* result, const SvgOptions& options = {});

}  // namespace laneplan
