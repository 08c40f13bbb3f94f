// laneplan.Map (load_map's result), its lanes, areas, statistics and queries.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <utility>

#include "bindings.hpp"
#include "laneplan/error.hpp"
#include "laneplan/map.hpp"
#include "laneplan/planner.hpp"

namespace laneplan::python {
namespace {

using XY = std::pair<double, double>;

XY xy(const Point2& p) { return {p.x, p.y}; }

/// A two-node lane, copied out of the Map once per Map.
struct PyLane {
  LaneIndex index = kNoLane;
  std::string id;
  int piece = 0;
  XY start, end;
  double length = 0.0, cost = 0.0, heading = 0.0;
  bool closed = false, blocked = false;
  std::string name;
};

/// A semantic area of a Map (MapData::areas[index]).
struct PyArea {
  std::shared_ptr<const Map> map;
  std::size_t index = 0;
  const AreaData& data() const { return map->data().areas[index]; }
};

std::string area_id(const AreaData& a) {
  return a.id.empty() ? "#" + std::to_string(a.feature_index) : a.id;
}

py::array_t<double> ring_array(const Ring& ring) {
  py::array_t<double> out({static_cast<py::ssize_t>(ring.size()), py::ssize_t{2}});
  double* d = out.mutable_data();
  for (const Point2& p : ring) {
    *d++ = p.x;
    *d++ = p.y;
  }
  return out;
}

py::object lanes_of(PyMap& self) {
  if (!self.lanes) {
    const Map& map = *self.map;
    py::tuple t(map.lane_count());
    for (const Lane& l : map.lanes()) {
      PyLane p;
      p.index = l.index;
      p.id = lane_feature_id(map, l);
      p.piece = l.piece;
      p.start = xy(l.start);
      p.end = xy(l.end);
      p.length = l.length;
      p.cost = l.cost;
      p.heading = l.heading;
      p.closed = l.closed;
      p.blocked = l.blocked;
      p.name = l.name;
      t[static_cast<std::size_t>(l.index)] = py::cast(std::move(p));
    }
    self.lanes = std::move(t);
  }
  return self.lanes;
}

}  // namespace

std::string lane_feature_id(const Map& map, const Lane& lane) {
  const LaneData& f = map.data().lanes[lane.source];
  return f.id.empty() ? "#" + std::to_string(f.feature_index) : f.id;
}

namespace {

void bind_map_stats(py::module_& m) {
  py::class_<MapStats>(m, "MapStats", "Counts and timings of a built map (laneplan info).")
      .def_readonly("passages", &MapStats::passages)
      .def_readonly("intersections", &MapStats::intersections)
      .def_readonly("parkings", &MapStats::parkings)
      .def_readonly("obstacles", &MapStats::obstacles)
      .def_readonly("lane_features", &MapStats::lane_features)
      .def_readonly("lanes", &MapStats::lanes, "Two-node lanes.")
      .def_readonly("connections", &MapStats::connections, "Successor links.")
      .def_readonly("reverse_pairs", &MapStats::reverse_pairs)
      .def_readonly("closed_lanes", &MapStats::closed_lanes)
      .def_readonly("blocked_lanes", &MapStats::blocked_lanes)
      .def_readonly("build_ms", &MapStats::build_ms)
      .def_readonly("potential_maps", &MapStats::potential_maps)
      .def_readonly("potential_build_ms", &MapStats::potential_build_ms)
      .def_readonly("potential_cells", &MapStats::potential_cells)
      .def_readonly("boundary_crossings", &MapStats::boundary_crossings)
      .def_property_readonly(
          "bounds",
          [](const MapStats& s) {
            return py::make_tuple(s.bounds.min_x, s.bounds.min_y, s.bounds.max_x, s.bounds.max_y);
          },
          "(min_x, min_y, max_x, max_y), metres: of areas, lanes and the static layer.")
      .def_readonly("grid_width", &MapStats::grid_width)
      .def_readonly("grid_height", &MapStats::grid_height)
      .def_readonly("grid_resolution", &MapStats::grid_resolution)
      .def("__repr__", [](const MapStats& s) {
        return "MapStats(passages=" + std::to_string(s.passages) +
               ", intersections=" + std::to_string(s.intersections) +
               ", parkings=" + std::to_string(s.parkings) +
               ", obstacles=" + std::to_string(s.obstacles) + ", lanes=" + std::to_string(s.lanes) +
               ")";
      });
}

void bind_lanes_and_areas(py::module_& m) {
  py::class_<PyLane>(m, "Lane", "One two-node lane (a piece of a lane feature's polyline).")
      .def_readonly("index", &PyLane::index, "Index in Map.lanes.")
      .def_readonly("id", &PyLane::id, "Feature id: properties.id, or \"#<feature index>\".")
      .def_readonly("piece", &PyLane::piece, "Which piece of the polyline (0-based).")
      .def_readonly("start", &PyLane::start, "(x, y), metres.")
      .def_readonly("end", &PyLane::end, "(x, y), metres.")
      .def_readonly("length", &PyLane::length, "Metres.")
      .def_readonly("cost", &PyLane::cost, "Travel cost (default: the length).")
      .def_readonly("heading", &PyLane::heading, "Radians, direction start -> end.")
      .def_readonly("closed", &PyLane::closed, "properties.closed of its feature.")
      .def_readonly("blocked", &PyLane::blocked, "Crosses a lethal cell of the static layer.")
      .def_readonly("name", &PyLane::name, "\"<feature id>:<piece>\".")
      .def("__repr__", [](const PyLane& l) {
        return "Lane(index=" + std::to_string(l.index) + ", name='" + l.name + "')";
      });

  py::class_<PyArea>(m, "Area", "A semantic area (passage, intersection, parking, obstacle).")
      .def_property_readonly(
          "index", [](const PyArea& a) { return a.index; }, "Index among the map's areas.")
      .def_property_readonly(
          "id", [](const PyArea& a) { return area_id(a.data()); },
          "properties.id, or \"#<feature index>\".")
      .def_property_readonly(
          "kind", [](const PyArea& a) { return std::string(to_string(a.data().kind)); },
          "\"passage\", \"intersection\", \"parking\" or \"obstacle\".")
      .def_property_readonly(
          "polygons",
          [](const PyArea& a) {
            py::list out;
            for (const PolygonData& poly : a.data().polygons) {
              py::list holes;
              for (const Ring& h : poly.holes) holes.append(ring_array(h));
              out.append(py::make_tuple(ring_array(poly.outer), holes));
            }
            return out;
          },
          "[(outer, [hole, ...]), ...]: each ring an (N, 2) float64 array, not closed.")
      .def("__repr__", [](const PyArea& a) {
        return "Area(index=" + std::to_string(a.index) + ", id='" + area_id(a.data()) +
               "', kind='" + to_string(a.data().kind) + "')";
      });

  py::class_<LaneDistance>(m, "LaneDistance", "Result of a closest-lane query.")
      .def_readonly("lane", &LaneDistance::lane, "Lane index (Map.lanes).")
      .def_readonly("distance", &LaneDistance::distance, "Metres, exact to the segment.")
      .def_property_readonly(
          "foot", [](const LaneDistance& d) { return xy(d.foot); },
          "(x, y): the closest point on the segment.")
      .def_readonly("t", &LaneDistance::t, "foot = start + t (end - start), t in [0, 1].")
      .def("__repr__", [](const LaneDistance& d) {
        return "LaneDistance(lane=" + std::to_string(d.lane) +
               ", distance=" + std::to_string(d.distance) + ")";
      });
}

void bind_map_class(py::module_& m) {
  py::class_<PyMap, std::shared_ptr<PyMap>>(
      m, "Map",
      "The immutable, queryable map (laneplan::Map). Made by load_map() or the importers; "
      "safe to share between threads.")
      .def_property_readonly(
          "name", [](const PyMap& self) { return self.map->data().name; }, "Manifest name.")
      .def_property_readonly(
          "stats", [](const PyMap& self) { return self.map->stats(); }, "MapStats of the map.")
      .def_property_readonly(
          "lanes", [](PyMap& self) { return py::list(lanes_of(self)); },
          "Every two-node lane, by index (a new list of the same Lane objects each time).")
      .def_property_readonly(
          "areas",
          [](const PyMap& self) {
            py::list out;
            for (std::size_t i = 0; i < self.map->data().areas.size(); ++i)
              out.append(PyArea{self.map, i});
            return out;
          },
          "Every semantic area, obstacles included, in file order.")
      .def(
          "locate",
          [](const PyMap& self, double x, double y) -> py::object {
            const std::optional<AreaRef> a = self.map->locate({x, y});
            if (!a) return py::none();
            return py::cast(PyArea{self.map, a->index});
          },
          py::arg("x"), py::arg("y"),
          "The passable area (passage, intersection, parking) containing (x, y), boundary "
          "included, or None. Where areas overlap, intersection wins over parking over "
          "passage, then the lower index.")
      .def(
          "closest_lanes",
          [](const PyMap& self, double x, double y, double tie_tolerance) {
            return self.map->closest_lanes({x, y}, tie_tolerance);
          },
          py::arg("x"), py::arg("y"), py::arg("tie_tolerance") = 1e-5,
          "Every lane within tie_tolerance of the minimal distance to (x, y), usable or not, "
          "sorted by lane index; empty when the map has no lane.")
      .def(
          "prepare_grids",
          [](const PyMap& self) {
            py::gil_scoped_release release;
            prepare_grids(*self.map);
          },
          "Builds now what queries otherwise build on first use (intersection cost fields, "
          "the fallback grid).")
      .def("__repr__", [](const PyMap& self) {
        return "Map(name='" + self.map->data().name +
               "', lanes=" + std::to_string(self.map->lane_count()) +
               ", areas=" + std::to_string(self.map->data().areas.size()) + ")";
      });
}

}  // namespace

void bind_map(py::module_& m) {
  bind_map_stats(m);
  bind_lanes_and_areas(m);
  bind_map_class(m);
}

}  // namespace laneplan::python
