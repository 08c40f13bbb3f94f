// CGAL typedefs used inside the library. Include only from the few translation
// units that need exact predicates (CGAL headers are heavy to compile).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "laneplan/types.hpp"

namespace laneplan::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

inline CgalPoint to_cgal(Point2 p) { return CgalPoint(p.x, p.y); }

}  // namespace laneplan::detail
