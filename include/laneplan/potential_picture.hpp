// Pictures of an intersection's potential map (laneplan render, the paper's Fig. 5):
// PGM, PNG and SVG of one layer.
#pragma once

#include <string>

#include "laneplan/map.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/potential_map.hpp"

namespace laneplan {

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
