#include "cli/planner_flags.hpp"

#include <string>

#include "cli/arguments.hpp"
#include "laneplan/error.hpp"
#include "laneplan/planner_options.hpp"

namespace laneplan::cli {
namespace {

/// The help line: the spec's doc and its default (the validator shows the range).
std::string help_of(const PlannerOptionSpec& spec) {
  if (spec.type == OptionType::kBool)
    return std::string(spec.name) + ": " + spec.doc + " (default " +
           value_text(spec, spec.default_value) + "; this flag sets it to " +
           value_text(spec, 1.0 - spec.default_value) + ")";
  return std::string(spec.doc) + " (default " + value_text(spec, spec.default_value) + ")";
}

const char* type_name(const PlannerOptionSpec& spec) {
  switch (spec.type) {
    case OptionType::kEnum:
      return "WORD";
    case OptionType::kInteger:
      return "INT";
    case OptionType::kNumber:
    case OptionType::kBool:
      break;
  }
  return "NUMBER";
}

/// The value of a flag's text, or a message why it is not one ("" when it is).
std::string check_text(const PlannerOptionSpec& spec, const std::string& text, double& value) {
  if (spec.type == OptionType::kEnum) {
    const std::optional<double> index = parse_word(spec, text);
    if (!index) return "\"" + text + "\" is none of " + range_text(spec);
    value = *index;
    return "";
  }
  if (!parse_number(text, value)) return "\"" + text + "\" is not a number";
  try {
    PlannerOptions scratch;
    set_option(scratch, spec, value);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

void add_planner_flags(CLI::App& cmd, PlannerFlags& flags) {
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    if (spec.type == OptionType::kBool) {
      cmd.add_flag_callback(
          spec.flag, [&flags, &spec] { spec.set(flags.options, 1.0 - spec.default_value); },
          help_of(spec));
      continue;
    }
    const CLI::Validator valid(
        [&spec](std::string& text) {
          double value = 0.0;
          return check_text(spec, text, value);
        },
        range_text(spec));
    cmd.add_option_function<std::string>(
           spec.flag,
           [&flags, &spec](const std::string& text) {
             double value = 0.0;
             check_text(spec, text, value);  // checked by the validator
             spec.set(flags.options, value);
           },
           help_of(spec))
        ->type_name(type_name(spec))
        ->check(valid);
  }
}

PlannerOptions planner_options(const PlannerFlags& flags) { return flags.options; }

}  // namespace laneplan::cli
