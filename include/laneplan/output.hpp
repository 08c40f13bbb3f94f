// Writing plan results: JSON, GeoJSON, CSV, and SVG drawings of a map.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "laneplan/coverage.hpp"
#include "laneplan/map.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/potential_map.hpp"

namespace laneplan {

/// The CLI's JSON object: status, message, case, length, cost, metrics, time_us
/// (this one run's result.timing.total_us), route (the lanes travelled, each
/// {"lane": feature id, "piece": k}), legs, curvature and path (docs/output.md).
std::string plan_to_json(const Map& map, const PlanResult& result, const PathMetrics& metrics);
/// One answer line of `laneplan batch`: the same members as plan_to_json but
/// metrics, with "id" (id_json, a JSON value's text) first and time_us a number;
/// compact, without a line break.
std::string plan_to_json_line(const Map& map, const PlanResult& result, const std::string& id_json);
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
/// As above, with what the query asked drawn too: its via-points (numbered in
/// order), the lanes it closed (as closed lanes) and its blocked areas.
std::string render_svg(const Map& map, const PlanResult& result, const PlanRequest& request,
                       const SvgOptions& options = {});

/// An SVG of the map and a lane tour, the path coloured by the order it is driven
/// (blue first, red last).
std::string render_svg(const Map& map, const LaneTour& tour, const SvgOptions& options = {});
/// An SVG of the map and a mission: the boustrophedon cells, the swaths coloured
/// by the order of the areas (blue first, red last), the transits on the lanes.
std::string render_svg(const Map& map, const Mission& mission, const SvgOptions& options = {});

/// The `laneplan cover --lanes` JSON object (docs/coverage.md): status, figures
/// (length, cost, bound, gap, deadhead, ...), unreachable and route as
/// {"lane": id, "piece": k}, path.
std::string tour_to_json(const Map& map, const LaneTour& tour, double time_ms);
/// The `laneplan cover --areas` JSON object (docs/coverage.md): status, figures,
/// areas in the order swept, parts (sweep or transit), path with each point's part.
std::string mission_to_json(const Map& map, const Mission& mission, double time_ms);

struct PngOptions {
  /// Pixels per metre. Range: (0, 100]. DEFAULT: 4
  double scale = 4.0;
  /// The part of the map to draw, metres; must not be empty. DEFAULT: the whole
  /// map (Map::bounds)
  std::optional<Bounds2> region;
};

/// A PNG of the map, north up: areas by kind, the static layer's obstacles and
/// inflated cells, lanes, and, when result is given and ok, the path with its start
/// (green) and goal (violet). Throws UsageError for a scale out of range or a
/// picture of more than 64 M pixels.
std::string render_png(const Map& map, const PlanResult* result, const PngOptions& options = {});
/// As above, with the query's via-points (orange), the lanes it closed (grey) and
/// its blocked areas (red) drawn too.
std::string render_png(const Map& map, const PlanResult& result, const PlanRequest& request,
                       const PngOptions& options = {});

// --- pictures of an intersection's potential map (laneplan render, Fig. 5) ---------------

/// "static", "semantic", "combined".
const char* to_string(PotentialLayer layer);

/// A binary PGM (P5, 8-bit), one pixel a cell, the grid's top row first (north up).
/// Grey: 255 (white) at potential 0 down to 32 at p0, and 0 (black) for lethal
/// cells, so a lethal cell never looks like a merely high potential.
/// Throws UsageError when the layer's size does not match width x height.
std::string render_layer_pgm(const PotentialMap& map, PotentialLayer layer);

/// An 8-bit RGB PNG, one pixel a cell, north up. Semantic and combined layers:
/// light yellow at potential 0 to dark violet at p0 (the paper's Fig. 5), lethal
/// black; the static layer in the greys of render_layer_pgm.
/// Throws UsageError when the layer's size does not match width x height.
std::string render_layer_png(const PotentialMap& map, PotentialLayer layer);

/// An SVG in metres (options.scale pixels a metre): the layer as an embedded PNG,
/// the intersection's outline, and the lanes that cross the grid with arrows.
std::string render_layer_svg(const Map& map, const PotentialMap& potential, PotentialLayer layer,
                             const SvgOptions& options = {});

}  // namespace laneplan
