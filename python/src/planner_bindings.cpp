// laneplan.Planner, laneplan.PlanResult, laneplan.PathMetrics; plan() and
// plan_many() plan without the GIL. Planner's options are the keywords of
// planner_option_specs(): names, defaults and checks come from the table.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <utility>

#include "bindings.hpp"
#include "laneplan/batch.hpp"
#include "laneplan/error.hpp"
#include "laneplan/metrics.hpp"
#include "laneplan/planner_options.hpp"
#include "laneplan/route.hpp"

namespace laneplan::python {
namespace {

std::string where(const char* what, long index) {
  return index < 0 ? std::string(what) : std::string(what) + " " + std::to_string(index);
}

// Reads item i of a tuple/list fast path or a generic sequence as a double.
bool item_double(PyObject* item, double& out) {
  out = PyFloat_AsDouble(item);
  if (out == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    return false;
  }
  return true;
}

// Up to `max_n` numbers of a point; returns how many, or -1 when h is not a
// sequence of numbers.
int read_numbers(py::handle h, double* v, int max_n) {
  PyObject* o = h.ptr();
  if (PyTuple_Check(o) || PyList_Check(o)) {
    const Py_ssize_t n = PySequence_Fast_GET_SIZE(o);
    if (n > max_n) return -1;
    PyObject** items = PySequence_Fast_ITEMS(o);
    for (Py_ssize_t i = 0; i < n; ++i)
      if (!item_double(items[i], v[i])) return -1;
    return static_cast<int>(n);
  }
  if (PyUnicode_Check(o) || PyBytes_Check(o) || !PySequence_Check(o)) return -1;
  const Py_ssize_t n = PySequence_Size(o);
  if (n < 0) {
    PyErr_Clear();
    return -1;
  }
  if (n > max_n) return -1;
  for (Py_ssize_t i = 0; i < n; ++i) {
    PyObject* item = PySequence_GetItem(o, i);
    if (item == nullptr) {
      PyErr_Clear();
      return -1;
    }
    const bool ok = item_double(item, v[i]);
    Py_DECREF(item);
    if (!ok) return -1;
  }
  return static_cast<int>(n);
}

Pose2 pose_of(py::handle h, const char* what, long index, bool* heading = nullptr) {
  double v[3] = {0.0, 0.0, 0.0};
  const int n = read_numbers(h, v, 3);
  if (n != 2 && n != 3) {
    throw UsageError(where(what, index) + ": expected (x, y) or (x, y, theta), got " +
                     std::string(py::repr(h)));
  }
  if (heading != nullptr) *heading = n == 3;
  return {v[0], v[1], v[2]};
}

// Iterates a Python sequence that must not be a string.
py::sequence as_sequence(py::handle h, const char* what, const char* expected) {
  if (PyUnicode_Check(h.ptr()) || PyBytes_Check(h.ptr()) || !PySequence_Check(h.ptr()))
    throw UsageError(std::string(what) + ": expected " + expected + ", got " +
                     std::string(py::repr(h)));
  return py::reinterpret_borrow<py::sequence>(h);
}

Ring ring_of(py::handle h, long index) {
  Ring ring;
  if (py::isinstance<py::array>(h)) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
    if (!a || a.ndim() != 2 || a.shape(1) != 2)
      throw UsageError(where("blocked", index) + ": expected an (N, 2) array of (x, y)");
    const double* d = a.data();
    for (py::ssize_t i = 0; i < a.shape(0); ++i) ring.push_back({d[2 * i], d[2 * i + 1]});
    return ring;
  }
  const py::sequence s = as_sequence(h, where("blocked", index).c_str(),
                                     "a polygon: a sequence of (x, y) or an (N, 2) array");
  for (const py::handle p : s) {
    double v[2] = {0.0, 0.0};
    if (read_numbers(p, v, 2) != 2)
      throw UsageError(where("blocked", index) + ": expected points (x, y), got " +
                       std::string(py::repr(p)));
    ring.push_back({v[0], v[1]});
  }
  return ring;
}

/// laneplan.PlanResult: the C++ result; the Python views of it are made on access.
struct PyPlanResult {
  std::shared_ptr<const Map> map;
  PlanResult r;
};

struct PyPlanner {
  std::shared_ptr<PyMap> map;
  Planner planner;
};

py::array_t<double> path_array(const Path& path) {
  // A fresh array: it owns its memory (base None) and outlives the result.
  py::array_t<double> out({static_cast<py::ssize_t>(path.size()), py::ssize_t{3}});
  double* d = out.mutable_data();
  for (const PathPoint& p : path) {
    *d++ = p.x;
    *d++ = p.y;
    *d++ = p.theta;
  }
  return out;
}

py::array_t<std::int32_t> path_lanes_array(const Path& path) {
  py::array_t<std::int32_t> out(static_cast<py::ssize_t>(path.size()));
  std::int32_t* d = out.mutable_data();
  for (const PathPoint& p : path) *d++ = p.lane;
  return out;
}

/// The route as driven (laneplan/route.hpp), as the CLI's JSON writes it.
py::list route_list(const Map& map, const PlanResult& result) {
  py::list route;
  for (const RouteStep& s : driven_route(map, result)) {
    py::dict d;
    if (s.kind == RouteStepKind::kLane) {
      if (s.lane < 0 || static_cast<std::size_t>(s.lane) >= map.lane_count()) continue;
      const Lane& l = map.lane(s.lane);
      d["lane"] = lane_feature_id(map, l);
      d["piece"] = l.piece;
    } else {
      d["off_lane"] = to_string(s.kind);
    }
    d["length"] = s.length;
    route.append(std::move(d));
  }
  return route;
}

PlanRequest request_of(py::handle item, std::size_t k) {
  if (!PyDict_Check(item.ptr()))
    throw UsageError("request " + std::to_string(k) +
                     ": expected a dict {\"start\", \"goal\", \"via\"?, \"closed\"?, "
                     "\"blocked\"?}, got " +
                     std::string(py::repr(item)));
  const py::dict d = py::reinterpret_borrow<py::dict>(item);
  py::handle start, goal, via, closed, blocked;
  PyObject* key = nullptr;
  PyObject* value = nullptr;
  Py_ssize_t pos = 0;
  while (PyDict_Next(d.ptr(), &pos, &key, &value)) {
    const auto is = [key](const char* name) {
      return PyUnicode_Check(key) && PyUnicode_CompareWithASCIIString(key, name) == 0;
    };
    if (is("start")) {
      start = value;
    } else if (is("goal")) {
      goal = value;
    } else if (is("via")) {
      via = value;
    } else if (is("closed")) {
      closed = value;
    } else if (is("blocked")) {
      blocked = value;
    } else {
      throw UsageError("request " + std::to_string(k) + ": unknown key " +
                       std::string(py::repr(key)) + " (start, goal, via, closed, blocked)");
    }
  }
  if (!start || !goal)
    throw UsageError("request " + std::to_string(k) + ": \"start\" and \"goal\" are required");
  try {
    return to_request(start, goal, via, closed, blocked);
  } catch (const UsageError& e) {
    throw UsageError("request " + std::to_string(k) + ": " + e.what());
  }
}

}  // namespace

Pose2 to_pose(py::handle h, const std::string& what) { return pose_of(h, what.c_str(), -1); }

Ring to_ring(py::handle h, const std::string&) { return ring_of(h, -1); }

PlanRequest to_request(py::handle start, py::handle goal, py::handle via, py::handle closed,
                       py::handle blocked) {
  PlanRequest req;
  req.start = pose_of(start, "start", -1, &req.start_heading);
  req.goal = pose_of(goal, "goal", -1, &req.goal_heading);
  if (via && !via.is_none()) {
    long k = 0;
    for (const py::handle p : as_sequence(via, "via", "a sequence of (x, y[, theta])"))
      req.via.push_back(pose_of(p, "via", k++));
  }
  if (closed && !closed.is_none()) {
    for (const py::handle id : as_sequence(closed, "closed", "a sequence of lane feature ids")) {
      if (!PyUnicode_Check(id.ptr()))
        throw UsageError("closed: lane feature ids are strings, got " + std::string(py::repr(id)));
      req.closed_lanes.push_back(id.cast<std::string>());
    }
  }
  if (blocked && !blocked.is_none()) {
    long k = 0;
    for (const py::handle poly : as_sequence(blocked, "blocked", "a sequence of polygons"))
      req.blocked.push_back(ring_of(poly, k++));
  }
  return req;
}

namespace {

// --- Planner's options, from the spec table ---------------------------------------------

/// The options that may also be given by position, after the map, in this order.
constexpr const char* kPositional[] = {"mode", "spacing", "fallback", "smooth"};

/// A spec's value as Python writes it: float, int, bool or the enum's word.
py::object py_value(const PlannerOptionSpec& spec, double value) {
  switch (spec.type) {
    case OptionType::kNumber:
      return py::float_(value);
    case OptionType::kInteger:
      return py::int_(static_cast<long long>(value));
    case OptionType::kBool:
      return py::bool_(value != 0.0);
    case OptionType::kEnum:
      return py::str(value_text(spec, value));
  }
  return py::none();
}

/// The Python value of an option keyword as a spec value: a TypeError for the
/// wrong type (as pybind11's own arguments), a UsageError naming the option for a
/// word that is none of the enum's.
double spec_value(const PlannerOptionSpec& spec, py::handle value) {
  const auto wrong_type = [&](const char* expected) {
    return py::type_error(std::string("Planner(): ") + spec.name + " expects " + expected +
                          ", got " + std::string(py::repr(value)));
  };
  try {
    switch (spec.type) {
      case OptionType::kNumber:
        if (PyUnicode_Check(value.ptr())) throw wrong_type("a float");
        return value.cast<double>();
      case OptionType::kInteger:
        if (PyBool_Check(value.ptr()) || !PyLong_Check(value.ptr())) throw wrong_type("an int");
        {
          const double v = PyLong_AsDouble(value.ptr());
          if (v == -1.0 && PyErr_Occurred()) {  // beyond a double: out of range below
            PyErr_Clear();
            return value.cast<py::int_>() > py::int_(0) ? HUGE_VAL : -HUGE_VAL;
          }
          return v;
        }
      case OptionType::kBool:
        return value.cast<bool>() ? 1.0 : 0.0;
      case OptionType::kEnum: {
        if (!PyUnicode_Check(value.ptr())) throw wrong_type("a str");
        const std::string word = value.cast<std::string>();
        const std::optional<double> index = parse_word(spec, word);
        if (!index)
          throw UsageError("planner option " + std::string(spec.name) + " = \"" + word +
                           "\" is none of " + range_text(spec));
        return *index;
      }
    }
  } catch (const py::cast_error&) {
    throw wrong_type(to_string(spec.type));
  }
  return 0.0;
}

/// Planner(map, mode, spacing, fallback, smooth, *, ...)'s options: positional
/// ones first, then keywords; every keyword is a spec's name.
PlannerOptions options_of(const py::args& args, const py::kwargs& kwargs) {
  constexpr std::size_t kMaxPositional = sizeof kPositional / sizeof kPositional[0];
  if (args.size() > kMaxPositional)
    throw py::type_error("Planner() takes at most " + std::to_string(kMaxPositional + 1) +
                         " positional arguments (" + std::to_string(args.size() + 1) + " given)");
  PlannerOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const PlannerOptionSpec& spec = *find_planner_option(kPositional[i]);
    if (kwargs.contains(spec.name))
      throw py::type_error(std::string("Planner() got multiple values for argument '") + spec.name +
                           "'");
    set_option(o, spec, spec_value(spec, args[i]));
  }
  for (const auto& item : kwargs) {
    const std::string name = py::str(item.first);
    const PlannerOptionSpec* spec = find_planner_option(name);
    if (spec == nullptr)
      throw py::type_error("Planner() got an unexpected keyword argument '" + name + "'");
    set_option(o, *spec, spec_value(*spec, item.second));  // out of range: UsageError
  }
  return o;
}

bool is_positional(const char* name) {
  for (const char* n : kPositional)
    if (std::strcmp(n, name) == 0) return true;
  return false;
}

std::string default_repr(const PlannerOptionSpec& spec) {
  return py::repr(py_value(spec, spec.default_value));
}

/// The Python signature and a line an option, from the table.
const std::string& planner_doc() {
  static const std::string doc = [] {
    std::string positional, keywords, lines;
    for (const char* name : kPositional)
      positional += std::string(", ") + name + "=" + default_repr(*find_planner_option(name));
    for (const PlannerOptionSpec& spec : planner_option_specs()) {
      if (!is_positional(spec.name))
        keywords += std::string(", ") + spec.name + "=" + default_repr(spec);
      lines += std::string("\n  ") + spec.name + ": " + spec.doc + "; " + range_text(spec) + ".";
    }
    return "Planner(map" + positional + ", *" + keywords +
           ")\n\nOptions as laneplan::PlannerOptions (docs/planning.md); an option out of "
           "range raises UsageError naming it, an unknown keyword TypeError." +
           lines;
  }();
  return doc;
}

/// laneplan.planner_option_specs(): the table, one dict an option.
py::list specs_list() {
  py::list out;
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    py::dict d;
    d["name"] = spec.name;
    d["flag"] = spec.flag;
    d["type"] = to_string(spec.type);
    d["default"] = py_value(spec, spec.default_value);
    d["unit"] = spec.unit;
    d["range"] = range_text(spec);
    const bool ranged = spec.type == OptionType::kNumber || spec.type == OptionType::kInteger;
    d["min"] = ranged ? py::object(py_value(spec, spec.min)) : py::none();
    d["max"] = ranged ? py::object(py_value(spec, spec.max)) : py::none();
    d["min_inclusive"] = spec.min_inclusive;
    d["max_inclusive"] = spec.max_inclusive;
    py::list words;
    for (const char* w : spec.words) words.append(w);
    d["words"] = words;
    d["doc"] = spec.doc;
    out.append(std::move(d));
  }
  return out;
}

// --- the classes -------------------------------------------------------------------------

void bind_path_metrics(py::module_& m) {
  py::class_<PathMetrics>(m, "PathMetrics", "Path metrics of Sec. IV of the paper.")
      .def_readonly("length", &PathMetrics::length, "l: sum of segment lengths, metres.")
      .def_readonly("d_e", &PathMetrics::d_e,
                    "Mean distance of the points to their closest lane, metres; NaN without lanes.")
      .def_readonly("theta_e", &PathMetrics::theta_e,
                    "Mean |heading - closest lane heading|, radians; NaN without lanes.")
      .def_readonly("points", &PathMetrics::points)
      .def("__repr__", [](const PathMetrics& p) {
        return "PathMetrics(length=" + std::to_string(p.length) + ", d_e=" + std::to_string(p.d_e) +
               ", theta_e=" + std::to_string(p.theta_e) + ")";
      });
}

void bind_plan_result(py::module_& m) {
  py::class_<PyPlanResult>(m, "PlanResult",
                           "The answer to one query. A failure is a status and a message, "
                           "never an exception.")
      .def_property_readonly(
          "ok", [](const PyPlanResult& s) { return s.r.ok(); }, "status == \"ok\".")
      .def_property_readonly(
          "status", [](const PyPlanResult& s) { return to_string(s.r.status); },
          "\"ok\", \"start_outside_map\", ..., \"no_path\" (docs/output.md).")
      .def_property_readonly(
          "message", [](const PyPlanResult& s) { return s.r.message; },
          "Why, for a status other than \"ok\".")
      .def_property_readonly(
          "case", [](const PyPlanResult& s) { return to_string(s.r.plan_case); },
          "\"case1\", \"case2\", \"passage_to_intersection\", \"intersection_to_passage\", "
          "\"same_intersection\" or \"fallback\".")
      .def_property_readonly(
          "length", [](const PyPlanResult& s) { return s.r.length; },
          "Metres, of the planned geometry.")
      .def_property_readonly(
          "cost", [](const PyPlanResult& s) { return s.r.cost; }, "What the planner minimised.")
      .def_property_readonly(
          "metrics",
          [](PyPlanResult& s) {
            if (!s.r.metrics) s.r.metrics = compute_metrics(*s.map, s.r.path);
            return *s.r.metrics;
          },
          "PathMetrics of the path: PlanResult::metrics, computed by plan() with "
          "metrics=True, else on first access.")
      .def_property_readonly(
          "route", [](const PyPlanResult& s) { return route_list(*s.map, s.r); },
          "The route as driven, in order: lane pieces {\"lane\": feature id, \"piece\": k, "
          "\"length\": m} and the parts off the lanes {\"off_lane\": kind, \"length\": m}, as "
          "in the CLI's JSON.")
      .def_property_readonly(
          "path", [](const PyPlanResult& s) { return path_array(s.r.path); },
          "(N, 3) float64 array of (x, y, theta), a point every `spacing` metres; empty "
          "(0, 3) unless ok. Each access returns a new array that owns its memory.")
      .def_property_readonly(
          "path_lanes", [](const PyPlanResult& s) { return path_lanes_array(s.r.path); },
          "(N,) int32 array: the lane index (Map.lanes) each path point runs along, -1 on a "
          "cut or a connection gap. A new array each access.")
      .def_property_readonly(
          "turn_in_place",
          [](const PyPlanResult& s) {
            py::dict d;
            d["start"] = s.r.turn_in_place.start;
            d["goal"] = s.r.turn_in_place.goal;
            return d;
          },
          "{\"start\": rad, \"goal\": rad}: the turns in place at a given start and goal "
          "heading (counter-clockwise positive); 0 where free or met by the curve.")
      .def_property_readonly(
          "warnings",
          [](const PyPlanResult& s) {
            py::list out;
            for (const PlanWarning& w : s.r.warnings) {
              py::dict d;
              d["at"] = py::make_tuple(w.where.x, w.where.y);
              d["message"] = w.message;
              out.append(d);
            }
            return out;
          },
          "[{\"at\": (x, y), \"message\": str}]: where min_turn_radius could not be met "
          "(the plan is returned all the same).")
      .def("__bool__", [](const PyPlanResult& s) { return s.r.ok(); })
      .def("__repr__", [](const PyPlanResult& s) {
        return std::string("PlanResult(status='") + to_string(s.r.status) + "', case='" +
               to_string(s.r.plan_case) + "', length=" + std::to_string(s.r.length) +
               ", points=" + std::to_string(s.r.path.size()) + ")";
      });
}

/// Planner(...) and one read-only property an option.
py::class_<PyPlanner> bind_planner_options(py::module_& m) {
  py::class_<PyPlanner> cls(m, "Planner",
                            "Global paths on a Map. plan() is thread-safe and releases the GIL.");
  cls.def(py::init([](std::shared_ptr<PyMap> map, const py::args& args, const py::kwargs& kwargs) {
            if (!map) throw UsageError("Planner: map is None");
            const PlannerOptions o = options_of(args, kwargs);
            Planner planner(map->map, o);  // validates: UsageError
            return PyPlanner{std::move(map), std::move(planner)};
          }),
          py::arg("map"), planner_doc().c_str());
  cls.def_property_readonly(
      "map", [](const PyPlanner& p) { return p.map; }, "The Map planned on.");
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    cls.def_property_readonly(
        spec.name,
        [&spec](const PyPlanner& p) { return py_value(spec, spec.get(p.planner.options())); },
        spec.doc);
  }
  m.def("planner_option_specs", &specs_list,
        "The planner options, one dict each: name (the Planner keyword), flag (the CLI's), "
        "type, default, unit, range, min, max, min_inclusive, max_inclusive, words (of an "
        "enum), doc; the table of laneplan::planner_option_specs().");
  return cls;
}

void bind_plan_methods(py::class_<PyPlanner>& cls) {
  cls.def(
      "plan",
      [](const PyPlanner& p, const py::object& start, const py::object& goal, const py::object& via,
         const py::object& closed, const py::object& blocked) {
        const PlanRequest req = to_request(start, goal, via, closed, blocked);
        PyPlanResult out{p.map->map, {}};
        {
          py::gil_scoped_release release;
          out.r = p.planner.plan(req);
        }
        return out;
      },
      py::arg("start"), py::arg("goal"), py::arg("via") = py::tuple(),
      py::arg("closed") = py::tuple(), py::arg("blocked") = py::tuple(),
      "Plans from start to goal, (x, y) or (x, y, theta), through the via points in "
      "order, without the lanes of the feature ids in closed and around the blocked "
      "polygons (each a sequence of (x, y) or an (N, 2) array) for this query only. "
      "Failures are statuses; an unknown lane id or a bad polygon raises UsageError.");
  cls.def(
      "plan_many",
      [](const PyPlanner& p, const py::sequence& requests, const py::object& threads) {
        std::vector<PlanRequest> reqs;
        reqs.reserve(py::len(requests));
        std::size_t k = 0;
        for (const py::handle item : requests) reqs.push_back(request_of(item, k++));
        BatchOptions options;
        options.threads = threads.is_none() ? 0 : threads.cast<int>();
        std::vector<BatchAnswer> answers;
        {
          py::gil_scoped_release release;
          answers = plan_batch(p.planner, reqs, options);
        }
        for (std::size_t i = 0; i < answers.size(); ++i)
          if (answers[i].refused)
            throw UsageError("request " + std::to_string(i) + ": " + answers[i].message);
        py::list out(answers.size());
        for (std::size_t i = 0; i < answers.size(); ++i)
          out[i] = py::cast(PyPlanResult{p.map->map, std::move(answers[i].result)});
        return out;
      },
      py::arg("requests"), py::arg("threads") = py::none(),
      "Plans every request, each a dict {\"start\", \"goal\", \"via\"?, \"closed\"?, "
      "\"blocked\"?} with the arguments of plan(), on `threads` threads (None: one per "
      "core) without the GIL. Results in input order, equal to plan() one by one. A "
      "request plan() would refuse raises UsageError naming it.");
}

void bind_timing(py::class_<PyPlanner>& cls) {
  cls.def(
      "_time_plan",
      [](const PyPlanner& p, const py::object& start, const py::object& goal, int runs) {
        const PlanRequest req = to_request(start, goal, {}, {}, {});
        std::vector<double> ns(static_cast<std::size_t>(runs > 0 ? runs : 0));
        py::gil_scoped_release release;
        for (double& t : ns) {
          const auto t0 = std::chrono::steady_clock::now();
          const PlanResult r = p.planner.plan(req);
          const auto t1 = std::chrono::steady_clock::now();
          t = std::chrono::duration<double, std::nano>(t1 - t0).count();
        }
        return ns;
      },
      py::arg("start"), py::arg("goal"), py::arg("runs"),
      "For bench_python.py: the C++ time of plan(start, goal), nanoseconds per run.");
}

}  // namespace

void bind_planner(py::module_& m) {
  bind_path_metrics(m);
  bind_plan_result(m);
  py::class_<PyPlanner> cls = bind_planner_options(m);
  bind_plan_methods(cls);
  bind_timing(cls);
}

}  // namespace laneplan::python
