// Pictures of a map and what was planned on it: SVG and PNG of a plan (with its
// request), of a lane tour and of a mission (docs/output.md).
#pragma once

#include <optional>
#include <string>

#include "laneplan/coverage.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan {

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

}  // namespace laneplan
