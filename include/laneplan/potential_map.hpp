// The two-layer potential map of the paper (Sec. III-B Case 2, Eq. (4), Fig. 5),
// one grid per intersection, built once in Map::build and read-only afterwards.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "laneplan/grid_frame.hpp"
#include "laneplan/types.hpp"

namespace laneplan {

/// Cell values of the layers: 0 .. kPotentialScale is p / p0 scaled to 16 bits;
/// kLethal marks a cell of the inflated static layer.
inline constexpr std::uint16_t kPotentialScale = 65534;
inline constexpr std::uint16_t kLethal = 65535;

namespace detail {
struct PotentialMapAccess;
}

/// Which layer of a PotentialMap.
enum class PotentialLayer { kStatic, kSemantic, kCombined };

/// One intersection's grids, all on frame(): a value per cell, taken at the cell
/// centre. Read-only; Map::build makes them (a default-constructed one has no
/// cells). The cell accessors are unchecked: (c, r) must be in bounds
/// (frame().in_bounds(c, r)).
class PotentialMap {
 public:
  PotentialMap() = default;

  std::size_t area() const { return area_; }     ///< index into MapData::areas (an intersection)
  const std::string& id() const { return id_; }  ///< the intersection's id
  const GridFrame& frame() const { return frame_; }  ///< resolution: MapOptions::grid_resolution

  /// Layer 1: kLethal where the static layer (occupancy + semantic obstacles,
  /// inflated by robot_radius) is not free, else 0.
  std::uint16_t static_value(int c, int r) const { return static_layer_[frame_.index(c, r)]; }
  /// Layer 2: Eq. (4), p = p0 [1 - exp(-d^2 / 2 sigma^2)] with d the exact distance
  /// from the cell centre to the nearest lane, scaled by kPotentialScale / p0, for
  /// cells in a passable area; 0 elsewhere.
  std::uint16_t semantic(int c, int r) const { return semantic_layer_[frame_.index(c, r)]; }
  /// max(layer 1, layer 2): the map the grid search runs on.
  std::uint16_t combined(int c, int r) const { return combined_[frame_.index(c, r)]; }
  /// The cell's value on the given layer.
  std::uint16_t value(PotentialLayer layer, int c, int r) const {
    return layer == PotentialLayer::kStatic     ? static_value(c, r)
           : layer == PotentialLayer::kSemantic ? semantic(c, r)
                                                : combined(c, r);
  }

 private:
  friend struct detail::PotentialMapAccess;  // the builders and the grid search, in src/
  std::size_t area_ = 0;
  std::string id_;
  GridFrame frame_;
  // Row-major, bottom row first, frame_.cell_count() cells each: the storage, which may change.
  std::vector<std::uint16_t> static_layer_;
  std::vector<std::uint16_t> semantic_layer_;
  std::vector<std::uint16_t> combined_;
};

}  // namespace laneplan
