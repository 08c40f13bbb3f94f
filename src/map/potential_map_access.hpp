// The door to a PotentialMap's layers for the code that builds, copies and
// searches them (map/, grid/, plan/, output/): the public header gives cell
// accessors only, so that the storage can change without touching its users.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "laneplan/potential_map.hpp"

namespace laneplan::detail {

struct PotentialMapAccess {
  /// A map on `frame` with empty layers: the caller fills the ones it needs.
  static PotentialMap make(std::size_t area, std::string id, const GridFrame& frame) {
    PotentialMap m;
    m.area_ = area;
    m.id_ = std::move(id);
    m.frame_ = frame;
    return m;
  }
  // Each member as its map is: mutable for a PotentialMap&, read-only for a const one.
  template <typename M>
  static auto& frame(M& m) {
    return m.frame_;
  }
  template <typename M>
  static auto& static_layer(M& m) {
    return m.static_layer_;
  }
  template <typename M>
  static auto& semantic_layer(M& m) {
    return m.semantic_layer_;
  }
  template <typename M>
  static auto& combined(M& m) {
    return m.combined_;
  }
};

/// The combined layer, row-major: what the grid search reads.
inline const std::vector<std::uint16_t>& combined_cells(const PotentialMap& m) {
  return PotentialMapAccess::combined(m);
}

}  // namespace laneplan::detail
