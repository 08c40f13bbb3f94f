// Random points in a map's free space, by area kind: for benchmarks, property
// tests and users who want random queries.
#pragma once

#include <cstdint>
#include <vector>

#include "laneplan/map.hpp"

namespace laneplan {

struct SampleOptions {
  /// Which passable areas to draw from. DEFAULT: passages and parking areas
  bool passages = true;
  bool parkings = true;
  bool intersections = false;
  /// Give up after this many rejected draws per point. DEFAULT: 10000
  int max_tries = 10000;
};

/// n points, uniform over the chosen areas (by their bounding boxes, rejection
/// sampled), each on a free static-layer cell (StaticCell::kFree) and located in a chosen area
/// kind.
/// Deterministic for a seed. Fewer than n when the areas have (almost) no free cell.
std::vector<Point2> sample_free_points(const Map& map, std::size_t n, std::uint64_t seed,
                                       const SampleOptions& options = {});

}  // namespace laneplan
