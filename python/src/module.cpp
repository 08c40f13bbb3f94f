// The extension module laneplan._laneplan; the package laneplan re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "laneplan/version.hpp"

PYBIND11_MODULE(_laneplan, m) {
  namespace lp = laneplan::python;
  m.doc() =
      "laneplan: global paths for cleaning robots on a unidirectional road network "
      "(the C++ library's Python binding).";
  lp::bind_errors(m);
  lp::bind_map(m);
  lp::bind_planner(m);
  lp::bind_io(m);
  m.attr("__version__") = laneplan::kVersion;
}
