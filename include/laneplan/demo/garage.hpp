// A deterministic generator of garages like the paper's Fig. 3: right-hand
// traffic, long and cross passages with two opposite lanes each, intersections
// with through and turning lanes, parking rows, pillars and walls.
// Used for data/garage/ and data/garage_in_use/ (with parked cars), the property
// tests and the benchmarks.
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

  // Parked cars ("garage in use", data/garage_in_use/). Every parking area that faces
  // a passage along one side gets a row of stalls side by side along that side, each
  // stall perpendicular to the passage (the car's length across the row). Each car is
  // parked nose-in at the back of its stall, as drivers park in a real garage: its
  // far end car_margin from the real back of the row, which is the parking area's
  // edge away from the passage or, where pillars stand across that edge (the midline
  // of two back-to-back rows), the pillars' face. Why: cars at the passage edge would
  // leave a wide free aisle behind them, between the two halves of a block, that no
  // real garage has and a free-space planner drives along; nose-in, the stall's free
  // part lies by the passage, and between the car ends of back-to-back rows only 2 x
  // car_margin + pillar_size stays (1.6 m in the demo garage), which each pillar
  // closes to an inflated robot unless a stall beside it is free. A stall exists only
  // where its car fits inside the parking area, car_margin from every passage,
  // intersection, wall and pillar and robot_radius + 0.3 m from every lane.
  // round(parked_fraction x stalls) of them hold a car: an `obstacle` area
  // "O-CAR-<parking id>-<stall>" (stalls numbered from the south or west end of the
  // row, 1-based), in the semantic map and so in the occupancy grid.
  /// Share of the stalls taken. 0 leaves every parking area empty (the demo garage,
  /// byte for byte). Unit: dimensionless. Range: [0, 1]. DEFAULT: 0
  double parked_fraction = 0.0;
  /// Car footprint: width along the row, length across it. Unit: metres.
  /// Range: > 0. DEFAULT: 1.9 x 4.8
  double car_width = 1.9;
  double car_length = 4.8;
  /// Stall width along the row; stall_width - car_width is the gap between two
  /// parked neighbours. Unit: metres. Range: >= car_width. DEFAULT: 2.5
  double stall_width = 2.5;
  /// Least gap between a car and a passage, an intersection, a wall or a pillar, so
  /// the inflated car (robot_radius 0.35 m) leaves the passages free; also the gap
  /// between a car's far end and the back of its stall. Unit: metres.
  /// Range: >= 0.35 (MapOptions' default robot_radius). DEFAULT: 0.4
  double car_margin = 0.4;
  /// Seed of the std::mt19937_64 (seeded with this value as is) that draws which
  /// stalls are taken, by integer arithmetic on its raw output, so the garage is
  /// the same with every standard library. Unit: none. Range: any. DEFAULT: 1
  std::uint64_t parked_seed = 1;
};

/// Builds the map. Throws UsageError when the spec does not fit (too small, etc.).
MapData generate_garage(const GarageSpec& spec);

}  // namespace laneplan
