// A deterministic generator of garages like the paper's Fig. 3: right-hand
// traffic, long and cross passages with two opposite lanes each, intersections
// with through and turning lanes, parking rows, pillars and walls.
// Used for data/garage/, the property tests and the benchmarks.
#pragma once

#include <cstdint>

#include "laneplan/map_data.hpp"

namespace laneplan {

struct GarageSpec {
  /// Outer size. Unit: metres. DEFAULT: 75 x 128
  double width = 75.0;
  double length = 128.0;
  /// Passages running along y (long) and along x (cross). Range: >= 2 each.
  int long_passages = 4;
  int cross_passages = 3;
  /// Passage width and lane offset from the passage centre line. Unit: metres.
  double passage_width = 6.0;
  double lane_offset = 1.5;
  /// Parking row depth next to a wall. Unit: metres.
  double parking_depth = 5.0;
  double wall_thickness = 0.3;
  /// Square pillars between back-to-back parking rows. Unit: metres.
  double pillar_size = 0.8;
  double pillar_spacing = 8.1;
  /// Passage lanes are split into pieces of about this length. Unit: metres.
  double lane_piece_length = 10.0;
  /// Occupancy grid cell size; <= 0 writes no occupancy grid. Unit: metres.
  double occupancy_resolution = 0.05;
  /// 0: the regular garage. Otherwise a seed for random variations (closed lanes,
  /// missing turns, extra pillars) used by property tests.
  std::uint64_t seed = 0;
};

/// Builds the map. Throws UsageError when the spec does not fit (too small, etc.).
MapData generate_garage(const GarageSpec& spec);

}  // namespace laneplan
