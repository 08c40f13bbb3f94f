// Whole-map validation: everything `laneplan validate` reports.
#pragma once

#include <string>

#include "laneplan/io.hpp"
#include "laneplan/map.hpp"

namespace laneplan {

/// Every error and warning of a map: the files' (io::read_map), then, when those
/// have no error, the road network's (network_diagnostics). Never throws MapError.
io::Diagnostics validate_map(const std::string& manifest_path);

/// Warnings about a built road network: a lane with no successor or no
/// predecessor, lanes unreachable from the rest (outside the largest strongly
/// connected component), an intersection no lane enters, a lane outside every
/// area, a lane blocked by an obstacle.
io::Diagnostics network_diagnostics(const Map& map);

}  // namespace laneplan
