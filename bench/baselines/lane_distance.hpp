// The distance from every cell centre of the static layer grid to the nearest lane,
// computed once per map for the "-in-SS" baselines (their cost of deviating from the
// road network).
#pragma once

#include <memory>
#include <vector>

#include "laneplan/map.hpp"

namespace laneplan::baselines {

/// Exact distances (point to segment, every lane of the map, usable or not: the same
/// lanes laneplan::compute_metrics measures against), saturated at a band.
///
/// Why not Map::distance_to_network per cell: it is exact too, but at 0.64 us a query
/// the 3.7 M free cells of the demo garage take 2.4 s; splatting each lane over the
/// cells within the band of it takes 0.08 s (band 5 m; 0.035 s for 2 m) and gives the
/// same numbers inside the band (baselines_test checks it). Outside the band the cost
/// functions of the baselines are flat anyway.
class LaneDistanceField {
 public:
  /// band: distances above it are stored as band. Unit: metres. DEFAULT: 5
  explicit LaneDistanceField(const Map& map, double band = 5.0);

  const GridFrame& grid() const { return grid_; }
  double band() const { return band_; }
  /// Distance of the centre of cell (col, row); the caller checks bounds.
  float at(int col, int row) const { return d_[static_cast<std::size_t>(row) * grid_.width + col]; }
  float at_index(std::size_t i) const { return d_[i]; }
  /// Distance at the cell containing p; band outside the grid.
  double at(Point2 p) const;
  const std::vector<float>& values() const { return d_; }

 private:
  GridFrame grid_;
  double band_ = 5.0;
  std::vector<float> d_;
};

}  // namespace laneplan::baselines
