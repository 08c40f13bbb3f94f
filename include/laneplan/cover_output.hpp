// A cleaning result as JSON: the lane tour and the area mission (docs/coverage.md).
#pragma once

#include <string>

#include "laneplan/coverage.hpp"
#include "laneplan/map.hpp"

namespace laneplan {

/// The `laneplan cover --lanes` JSON object (docs/coverage.md): status, figures
/// (length, cost, bound, gap, deadhead, ...), unreachable and route as
/// {"lane": id, "piece": k}, path.
std::string tour_to_json(const Map& map, const LaneTour& tour, double time_ms);
/// The `laneplan cover --areas` JSON object (docs/coverage.md): status, figures,
/// areas in the order swept, parts (sweep or transit), path with each point's part.
std::string mission_to_json(const Map& map, const Mission& mission, double time_ms);

}  // namespace laneplan
