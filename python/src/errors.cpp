// laneplan.Error, laneplan.MapError (file, feature, message), laneplan.UsageError,
// and the translators from the C++ exceptions.
#include <Python.h>

#include "bindings.hpp"
#include "laneplan/error.hpp"

namespace laneplan::python {
namespace {

// Owned for the life of the interpreter (never decremented: the module's
// exception types outlive every translator call).
PyObject* g_error = nullptr;
PyObject* g_map_error = nullptr;
PyObject* g_usage_error = nullptr;

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string full = std::string("laneplan.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(full.c_str(), doc, base, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(type));
  return type;
}

void raise_map_error(const MapError& e) {
  py::object type = py::reinterpret_borrow<py::object>(g_map_error);
  py::object value = type(e.what());
  value.attr("file") = e.file();
  value.attr("feature") = describe_feature(e.feature_index(), e.feature_id());
  value.attr("feature_index") = e.feature_index();
  value.attr("feature_id") = e.feature_id();
  value.attr("message") = e.message();
  PyErr_SetObject(g_map_error, value.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_error = new_exception(m, "Error", PyExc_Exception,
                          "Base of every exception laneplan raises (bad maps and misuse).");
  g_map_error = new_exception(
      m, "MapError", g_error,
      "Bad map input. str(e) is \"file:feature: message\"; the parts are the attributes "
      "file, feature (\"feature 12 (id \\\"L3\\\")\" or \"\"), feature_index (-1: none), "
      "feature_id and message.");
  g_usage_error =
      new_exception(m, "UsageError", g_error, "Misuse of the API: bad options or arguments.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const MapError& e) {
      try {
        raise_map_error(e);
      } catch (py::error_already_set& inner) {
        inner.restore();
      }
    } catch (const UsageError& e) {
      PyErr_SetString(g_usage_error, e.what());
    } catch (const Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });
}

}  // namespace laneplan::python
