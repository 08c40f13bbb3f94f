// Geometric checks of MapData that need exact predicates (CGAL), kept in one
// translation unit: polygons that are not simple, holes outside their polygon,
// duplicate ids per kind, near-duplicate lane vertices.
#pragma once

#include "laneplan/io.hpp"
#include "laneplan/map_data.hpp"

namespace laneplan::detail {

/// Appends errors and warnings about data's geometry to diagnostics.
/// Errors: polygon (outer ring or hole) not simple or with < 3 distinct vertices;
/// a hole not inside its outer ring; duplicate id within one kind (areas of a kind,
/// lanes). Warnings: consecutive lane vertices closer than 1 mm (dropped on build).
void check_geometry(const MapData& data, io::Diagnostics& diagnostics);

}  // namespace laneplan::detail
