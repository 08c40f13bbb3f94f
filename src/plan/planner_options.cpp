// The PlannerOptions spec table and validate(PlannerOptions) on it.
#include "laneplan/planner_options.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "laneplan/error.hpp"

namespace laneplan {

const char* to_string(OptionType type) {
  switch (type) {
    case OptionType::kNumber:
      return "number";
    case OptionType::kInteger:
      return "integer";
    case OptionType::kBool:
      return "bool";
    case OptionType::kEnum:
      return "enum";
  }
  return "unknown";
}

namespace {

template <auto Field>
double get_field(const PlannerOptions& o) {
  const auto value = o.*Field;
  if constexpr (std::is_enum_v<decltype(value)>) {
    return static_cast<double>(static_cast<int>(value));
  } else {
    return static_cast<double>(value);
  }
}

template <auto Field>
void set_field(PlannerOptions& o, double value) {
  using T = std::decay_t<decltype(o.*Field)>;
  if constexpr (std::is_enum_v<T>) {
    o.*Field = static_cast<T>(static_cast<int>(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    o.*Field = value != 0.0;
  } else {
    o.*Field = static_cast<T>(value);
  }
}

/// A number or integer field with its range.
struct Range {
  double min;
  bool min_inclusive;
  double max;
  bool max_inclusive;
  const char* max_text = nullptr;
};

template <auto Field>
PlannerOptionSpec spec_of(const char* name, const char* flag, OptionType type, double default_value,
                          const char* doc) {
  PlannerOptionSpec spec{};
  spec.name = name;
  spec.flag = flag;
  spec.type = type;
  spec.default_value = default_value;
  spec.unit = "";
  spec.min_inclusive = spec.max_inclusive = true;
  spec.doc = doc;
  spec.get = &get_field<Field>;
  spec.set = &set_field<Field>;
  return spec;
}

template <auto Field>
PlannerOptionSpec ranged(const char* name, const char* flag, double default_value, const char* unit,
                         const Range& r, const char* doc) {
  using T = std::decay_t<decltype(PlannerOptions{}.*Field)>;
  PlannerOptionSpec spec = spec_of<Field>(
      name, flag, std::is_same_v<T, int> ? OptionType::kInteger : OptionType::kNumber,
      default_value, doc);
  spec.unit = unit;
  spec.min = r.min;
  spec.max = r.max;
  spec.min_inclusive = r.min_inclusive;
  spec.max_inclusive = r.max_inclusive;
  spec.max_text = r.max_text;
  return spec;
}

template <auto Field>
PlannerOptionSpec boolean(const char* name, const char* flag, bool default_value, const char* doc) {
  PlannerOptionSpec spec =
      spec_of<Field>(name, flag, OptionType::kBool, default_value ? 1.0 : 0.0, doc);
  spec.max = 1;
  return spec;
}

template <auto Field>
PlannerOptionSpec enumeration(const char* name, const char* flag, int default_index,
                              std::vector<const char*> words, const char* doc) {
  PlannerOptionSpec spec =
      spec_of<Field>(name, flag, OptionType::kEnum, static_cast<double>(default_index), doc);
  spec.max = static_cast<double>(words.size()) - 1;
  spec.words = std::move(words);
  return spec;
}

std::vector<PlannerOptionSpec> make_specs() {
  using O = PlannerOptions;
  // Every enum's words are its to_string words, so that there is one word per
  // value in C++, on the command line, in Python and in the docs.
  return {
      enumeration<&O::mode>(
          "mode", "--mode", 0,
          {to_string(SearchMode::kHierarchy), to_string(SearchMode::kMultiSource),
           to_string(SearchMode::kBranchAndBound), to_string(SearchMode::kBruteForce)},
          "graph search, all exact: the map's contraction hierarchy, one multi-source A*, the "
          "paper's pair loop with the exact bound, every pair (tests)"),
      ranged<&O::spacing>("spacing", "--spacing", 0.1, "m", {0.001, true, 100, true},
                          "distance between output points"),
      ranged<&O::tie_tolerance>("tie_tolerance", "--tie-tolerance", 1e-5, "m", {0, true, 1, true},
                                "lanes this close to the minimum distance count as closest"),
      ranged<&O::widen_lanes>("widen_lanes", "--widen-lanes", 4, "", {1, true, 1000, true},
                              "nearest lanes tried when no cut from the closest lanes (Psi) is "
                              "obstacle-free"),
      enumeration<&O::reverse_mapping>(
          "reverse_mapping", "--reverse-mapping", 0,
          {to_string(ReverseMapping::kPaperRules), to_string(ReverseMapping::kProjectionOnly)},
          "paper_rules: the three mapping rules on every lane of Psi; projection_only: a "
          "reverse lane maps only where the point projects onto it"),
      ranged<&O::cut_radius>("cut_radius", "--cut-radius", 0, "m", {0, true, 100, true},
                             "also map start and goal onto every lane within this distance whose "
                             "cut is obstacle-free (0: off)"),
      ranged<&O::on_lane_tolerance>("on_lane_tolerance", "--on-lane-tolerance", 0.05, "m",
                                    {0, true, 1, true},
                                    "a point inside an intersection this close to a usable lane "
                                    "also joins it by a cut (0: the paper's Case 2 alone)"),
      enumeration<&O::intersection_mode>(
          "intersection_mode", "--intersection-mode", 0,
          {to_string(IntersectionMode::kExact), to_string(IntersectionMode::kPiecewise)},
          "exact: minimal total over every exit/entry pair; piecewise: the paper's Alg. 3, exit "
          "and entry by graph length alone"),
      boolean<&O::line_of_sight>("line_of_sight", "--no-line-of-sight", true,
                                 "inside an intersection, also reach a crossing in sight by the "
                                 "straight segment where that costs less than the grid path"),
      boolean<&O::fallback>("fallback", "--no-fallback", true,
                            "plan on the whole-map grid when the road network gives no path"),
      boolean<&O::smooth>("smooth", "--smooth", false,
                          "smooth the output into a reference line (docs/planning.md, "
                          "\"Smoothing\")"),
      ranged<&O::smooth_max_offset>("smooth_max_offset", "--smooth-max-offset", 0.3, "m",
                                    {0, true, 10, true},
                                    "largest distance of a smoothed point from the raw path"),
      ranged<&O::smooth_max_heading>(
          "smooth_max_heading", "--smooth-max-heading", 0.5235987755982988, "rad",
          {0, true, detail::kPi / 2, true, "pi/2"},
          "largest difference of a smoothed point's heading on a lane from the lane's (30 deg)"),
      ranged<&O::smooth_pull>("smooth_pull", "--smooth-pull", 0.001, "", {0, false, 1e6, true},
                              "weight of the pull towards the raw path, per point (smaller: "
                              "smoother)"),
      ranged<&O::min_turn_radius>("min_turn_radius", "--min-turn-radius", 0.0, "m",
                                  {0, true, 100, true},
                                  "tightest forward turn: the output becomes a drivable line of "
                                  "arcs of at least this radius (0: off; docs/planning.md)"),
      ranged<&O::turn_weight>("turn_weight", "--turn-weight", 0.0, "m/rad", {0, true, 100, true},
                              "cost of a turn in place at a given start or goal heading, counted "
                              "in the choice of the straight cut (0: off)"),
      boolean<&O::metrics>("metrics", "--metrics", false,
                           "fill PlanResult::metrics (l, d_e, theta_e of the path): a "
                           "closest-lane query a point, about a thousand times a Case 1 plan"),
  };
}

/// The shortest text that reads back as the same double: plain between 1e-4 and
/// 1e5, else with an exponent without '+' or leading zeros ("0.1", "100", "1e-5",
/// "1e6").
std::string option_number_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Plain decimals where they stay short, as the docs write them.
  const double size = std::abs(value);
  const bool plain = size == 0.0 || (size >= 1e-4 && size < 1e5);
  char buf[64];
  const auto [end, ec] = plain
                             ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed)
                             : std::to_chars(buf, buf + sizeof buf, value);
  std::string s = ec == std::errc() ? std::string(buf, end) : std::to_string(value);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  if (exponent[0] == '-' || exponent[0] == '+') exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

}  // namespace

const std::vector<PlannerOptionSpec>& planner_option_specs() {
  static const std::vector<PlannerOptionSpec> specs = make_specs();
  return specs;
}

const PlannerOptionSpec* find_planner_option(const std::string& name) {
  for (const PlannerOptionSpec& spec : planner_option_specs())
    if (name == spec.name) return &spec;
  return nullptr;
}

std::string range_text(const PlannerOptionSpec& spec) {
  if (spec.type == OptionType::kBool) return "true | false";
  std::string out;
  if (spec.type == OptionType::kEnum) {
    for (const char* word : spec.words) out += (out.empty() ? "" : " | ") + std::string(word);
    return out;
  }
  out = (spec.min_inclusive ? "[" : "(") + option_number_text(spec.min) + ", " +
        (spec.max_text != nullptr ? std::string(spec.max_text) : option_number_text(spec.max)) +
        (spec.max_inclusive ? "]" : ")");
  if (spec.unit[0] != '\0') out += std::string(" ") + spec.unit;
  return out;
}

std::string value_text(const PlannerOptionSpec& spec, double value) {
  if (spec.type == OptionType::kBool && (value == 0.0 || value == 1.0))
    return value != 0.0 ? "true" : "false";
  if (spec.type == OptionType::kEnum && in_range(spec, value))
    return spec.words[static_cast<std::size_t>(value)];
  return option_number_text(value);
}

bool in_range(const PlannerOptionSpec& spec, double value) {
  if (!std::isfinite(value)) return false;
  if (spec.type != OptionType::kNumber && value != std::floor(value)) return false;
  const bool lo = spec.min_inclusive ? value >= spec.min : value > spec.min;
  const bool hi = spec.max_inclusive ? value <= spec.max : value < spec.max;
  return lo && hi;
}

std::optional<double> parse_word(const PlannerOptionSpec& spec, const std::string& word) {
  for (std::size_t i = 0; i < spec.words.size(); ++i)
    if (word == spec.words[i]) return static_cast<double>(i);
  return std::nullopt;
}

namespace {

[[noreturn]] void throw_out_of_range(const PlannerOptionSpec& spec, double value) {
  const char* what =
      spec.type == OptionType::kInteger && std::isfinite(value) && value != std::floor(value)
          ? " is not an integer in "
          : " is out of range ";
  throw UsageError("planner option " + std::string(spec.name) + " = " + value_text(spec, value) +
                   what + range_text(spec));
}

}  // namespace

void set_option(PlannerOptions& options, const PlannerOptionSpec& spec, double value) {
  if (!in_range(spec, value)) throw_out_of_range(spec, value);
  spec.set(options, value);
}

void validate(const PlannerOptions& options) {
  // spacing's lower end is not just > 0: a leg has length / spacing points, so a
  // spacing of 1e-9 m asks for billions of them (and overflowed the step count in
  // densify).
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    const double value = spec.get(options);
    if (!in_range(spec, value)) throw_out_of_range(spec, value);
  }
}

}  // namespace laneplan
