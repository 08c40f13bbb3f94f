// Shared declarations of the laneplan Python module (_laneplan).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::python {

namespace py = pybind11;

/// laneplan.Map: the built, immutable map and what Python asks of it more than once.
struct PyMap {
  std::shared_ptr<const Map> map;
  py::object lanes;  ///< tuple of Lane objects, built on first use
};

/// The feature id of a lane: properties.id, or "#<feature index>".
std::string lane_feature_id(const Map& map, const Lane& lane);

/// (x, y) or (x, y, theta) from a Python sequence; throws UsageError naming `what`.
Pose2 to_pose(py::handle h, const std::string& what);
/// A sequence of (x, y), or an (N, 2) array.
Ring to_ring(py::handle h, const std::string& what);
/// plan()'s arguments as a PlanRequest.
PlanRequest to_request(py::handle start, py::handle goal, py::handle via, py::handle closed,
                       py::handle blocked);

void bind_errors(py::module_& m);
void bind_map(py::module_& m);
void bind_planner(py::module_& m);
void bind_io(py::module_& m);

}  // namespace laneplan::python
