// load_map, validate (Diagnostic), the importers (Nav2 route graphs, Lanelet2)
// and export_nav2.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <utility>

#include "bindings.hpp"
#include "laneplan/error.hpp"
#include "laneplan/import.hpp"
#include "laneplan/io.hpp"
#include "laneplan/validate.hpp"

namespace laneplan::python {
namespace {

std::shared_ptr<PyMap> build_map(MapData data) {
  auto out = std::make_shared<PyMap>();
  py::gil_scoped_release release;
  out->map = Map::build(std::move(data));
  return out;
}

// {"robot_radius": 0.3} or [("robot_radius", "0.3")]: values as their str().
import::ParameterList parameter_list(py::handle h){import::ParameterList out;
if (!h || h.is_none()) return out;
if (PyDict_Check(h.ptr())) {
  for (const auto& kv : py::reinterpret_borrow<py::dict>(h))
    out.emplace_back(py::str(kv.first), py::str(kv.second));
  return out;
}
if (PyUnicode_Check(h.ptr()) || !PySequence_Check(h.ptr()))
  throw UsageError("parameters: expected a dict or a sequence of (key, value) pairs");
for (const py::handle kv : py::reinterpret_borrow<py::sequence>(h)) {
  if (!PySequence_Check(kv.ptr()) || PyUnicode_Check(kv.ptr()) || py::len(kv) != 2)
    throw UsageError("parameters: expected (key, value) pairs, got " + std::string(py::repr(kv)));
  const py::sequence pair = py::reinterpret_borrow<py::sequence>(kv);
  out.emplace_back(py::str(pair[0]), py::str(pair[1]));
}
return out;
}  // namespace

// Warnings go to Python's warnings; the first error raises MapError.
void report(const io::Diagnostics& diagnostics) {
  for (const io::Diagnostic& d : diagnostics)
    if (d.severity == io::Severity::kWarning) {
      if (PyErr_WarnEx(PyExc_UserWarning, d.format().c_str(), 1) != 0)
        throw py::error_already_set();
    }
  io::throw_first_error(diagnostics);
}

// OUT.yaml -> (dir, stem), as `laneplan import -o`.
std::pair<std::string, std::string> split_output(const std::string& output) {
  const std::filesystem::path path(output);
  const std::string ext = path.extension().string();
  if (ext != ".yaml" && ext != ".yml")
    throw UsageError("output \"" + output + "\": the output is a map manifest, OUT.yaml");
  return {path.parent_path().string(), path.stem().string()};
}

}  // namespace laneplan::python

namespace {

void bind_load(py::module_& m) {
  py::class_<io::Diagnostic>(m, "Diagnostic", "One problem found in a map (laneplan validate).")
      .def_property_readonly(
          "severity", [](const io::Diagnostic& d) { return io::to_string(d.severity); },
          "\"error\" or \"warning\".")
      .def_readonly("file", &io::Diagnostic::file)
      .def_property_readonly(
          "feature",
          [](const io::Diagnostic& d) { return describe_feature(d.feature_index, d.feature_id); },
          "\"feature 12 (id \\\"L3\\\")\", \"feature 12\", or \"\" when not tied to one.")
      .def_readonly("feature_index", &io::Diagnostic::feature_index, "-1: not tied to one feature.")
      .def_readonly("feature_id", &io::Diagnostic::feature_id)
      .def_readonly("message", &io::Diagnostic::message)
      .def("__str__", &io::Diagnostic::format, "\"file:feature:error: message\", as the CLI.")
      .def("__repr__", [](const io::Diagnostic& d) { return "Diagnostic(" + d.format() + ")"; });

  m.def(
      "load_map",
      [](const std::string& path) {
        MapData data;
        {
          py::gil_scoped_release release;
          data = io::load_map(path);
        }
        return build_map(std::move(data));
      },
      py::arg("path"),
      "Reads a map manifest (YAML) and everything it names, and builds the Map. Raises "
      "MapError for the first problem.");

  m.def(
      "validate",
      [](const std::string& path) {
        py::gil_scoped_release release;
        return validate_map(path);
      },
      py::arg("path"),
      "Every error and warning of a map, as `laneplan validate` prints them: a list of "
      "Diagnostic. Never raises MapError.");
}

void bind_nav2(py::module_& m) {
  m.def(
      "import_nav2",
      [](const std::string& graph_file, py::object occupancy, double corridor_width,
         double junction_radius, py::object parameters, py::object output) {
        import::Nav2Options o;
        o.corridor_width = corridor_width;
        o.junction_radius = junction_radius;
        if (!occupancy.is_none()) o.occupancy = py::str(occupancy);
        o.parameters = parameter_list(parameters);
        MapData data;
        io::Diagnostics diagnostics;
        {
          py::gil_scoped_release release;
          diagnostics = import::import_nav2(graph_file, o, data);
        }
        report(diagnostics);
        if (!output.is_none()) {
          const auto [dir, stem] = split_output(py::str(output));
          py::gil_scoped_release release;
          if (o.occupancy.empty()) {
            io::write_map(data, dir, stem);
          } else {
            io::write_map_copying_occupancy(data, dir, stem, o.occupancy);
          }
        }
        return build_map(std::move(data));
      },
      py::arg("graph_file"), py::arg("occupancy") = py::none(), py::kw_only(),
      py::arg("corridor_width") = 2.0, py::arg("junction_radius") = 0.0,
      py::arg("parameters") = py::none(), py::arg("output") = py::none(),
      "Imports a Nav2 route graph (GeoJSON) as `laneplan import nav2` does: occupancy a "
      "map_server YAML, corridor_width and junction_radius in metres (0: the corridor "
      "width), parameters map parameters (dict). With output (OUT.yaml) the map is also "
      "written there. Returns the Map; raises MapError for the first error, warns the "
      "warnings.");
}

void bind_lanelet2_and_export(py::module_& m) {
  m.def(
      "import_lanelet2",
      [](const std::string& osm_file, const std::pair<double, double>& origin,
         const std::string& projector, const std::string& participant, py::object parameters,
         py::object output) {
        import::Lanelet2Options o;
        o.origin_lat = origin.first;
        o.origin_lon = origin.second;
        if (projector == "local_cartesian") {
          o.projector = import::Projector::kLocalCartesian;
        } else if (projector == "utm") {
          o.projector = import::Projector::kUtm;
        } else {
          throw UsageError("projector \"" + projector + "\": expected local_cartesian or utm");
        }
        o.participant = participant;
        o.parameters = parameter_list(parameters);
        MapData data;
        io::Diagnostics diagnostics;
        {
          py::gil_scoped_release release;
          diagnostics = import::import_lanelet2(osm_file, o, data);
        }
        report(diagnostics);
        if (!output.is_none()) {
          const auto [dir, stem] = split_output(py::str(output));
          py::gil_scoped_release release;
          io::write_map(data, dir, stem);
        }
        return build_map(std::move(data));
      },
      py::arg("osm_file"), py::arg("origin"), py::kw_only(),
      py::arg("projector") = "local_cartesian", py::arg("participant") = "vehicle",
      py::arg("parameters") = py::none(), py::arg("output") = py::none(),
      "Imports a Lanelet2 map (OSM XML) as `laneplan import lanelet2` does: origin (lat, "
      "lon) in degrees, projector \"local_cartesian\" or \"utm\". With output (OUT.yaml) "
      "the map is also written there. Returns the Map; raises MapError for the first "
      "error, warns the warnings.");

  m.def(
      "export_nav2", [](const PyMap& map) { return import::export_nav2(*map.map); }, py::arg("map"),
      "The map's lane network as a Nav2 route graph (GeoJSON text).");
}

}  // namespace

void bind_io(py::module_& m) {
  bind_load(m);
  bind_nav2(m);
  bind_lanelet2_and_export(m);
}

}  // namespace laneplan::python
