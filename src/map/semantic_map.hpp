// SemanticMap: the area polygons (CGAL Polygon_with_holes_2, Epick) with a
// spatial index for point location. The CGAL types stay in semantic_map.cpp.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::detail {

class SemanticMap {
 public:
  /// Normalises ring orientation. Throws MapError for a polygon that is not
  /// simple or has fewer than 3 distinct vertices.
  SemanticMap(const MapData& data);
  ~SemanticMap();
  SemanticMap(SemanticMap&&) noexcept;
  SemanticMap& operator=(SemanticMap&&) noexcept;

  /// Passable areas containing p (boundary included), in index order.
  std::vector<AreaRef> locate_all(Point2 p) const;
  /// The preferred one: intersection, then parking, then passage, then lower index.
  std::optional<AreaRef> locate(Point2 p) const;
  bool in_obstacle(Point2 p) const;
  Bounds2 bounds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace laneplan::detail
