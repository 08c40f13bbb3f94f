// The table of PlannerOptions: one spec a field. validate(PlannerOptions), the
// CLI's planner flags, the Python keywords of laneplan.Planner and the options
// table of docs/planning.md all come from it (docs/design.md, "Options").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "laneplan/planner.hpp"

namespace laneplan {

/// What kind of value a field holds.
enum class OptionType {
  kNumber,   ///< a double with a range
  kInteger,  ///< an int with a range
  kBool,
  kEnum,  ///< one of `words`, stored as the enum value of that index
};

/// "number", "integer", "bool", "enum".
const char* to_string(OptionType type);

/// One field of PlannerOptions. Values pass through a double: a number as it is,
/// an integer exactly, a bool as 0 or 1, an enum as the index of its word.
struct PlannerOptionSpec {
  const char* name;  ///< the field's name, snake_case: the Python keyword
  /// The CLI flag. A bool's flag takes no value and sets the field to the
  /// opposite of its default ("--no-fallback", "--smooth").
  const char* flag;
  OptionType type;
  double default_value;  ///< equals the field of a default PlannerOptions
  const char* unit;      ///< "m", "rad", or "" (none)
  /// The range of a number or an integer (unused for bool and enum).
  double min;
  double max;
  bool min_inclusive;
  bool max_inclusive;
  /// How the range's upper end is written when it is no plain number ("pi/2"),
  /// else nullptr.
  const char* max_text;
  /// An enum's words, in the order of its values: each value's to_string.
  std::vector<const char*> words;
  const char* doc;  ///< one line: what the field does
  double (*get)(const PlannerOptions&);
  /// Stores a value that is in range (set_option checks it first).
  void (*set)(PlannerOptions&, double);
};

/// Every field of PlannerOptions, once, in the order of the struct.
const std::vector<PlannerOptionSpec>& planner_option_specs();

/// The spec named `name` (snake_case), or nullptr.
const PlannerOptionSpec* find_planner_option(const std::string& name);

/// "[0.001, 100] m" for a number or an integer, "hierarchy | multi_source | ..."
/// for an enum, "true | false" for a bool.
std::string range_text(const PlannerOptionSpec& spec);

/// A value as the CLI and Python write it: "0.1", "4", "true", "paper_rules".
std::string value_text(const PlannerOptionSpec& spec, double value);

/// True when value is one the field may hold: in range (NaN never is), an integer
/// for kInteger, 0 or 1 for kBool, an index of `words` for kEnum.
bool in_range(const PlannerOptionSpec& spec, double value);

/// The index of an enum word, or nullopt (also for a spec that is no enum).
std::optional<double> parse_word(const PlannerOptionSpec& spec, const std::string& word);

/// Sets the field to value; throws UsageError, as validate() does, when
/// in_range(spec, value) is false.
void set_option(PlannerOptions& options, const PlannerOptionSpec& spec, double value);

}  // namespace laneplan
