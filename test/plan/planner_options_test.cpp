// The PlannerOptions spec table: every field once, the defaults of the struct,
// validate() on the ranges, and docs/planning.md's options table made from it.
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "laneplan/error.hpp"
#include "laneplan/planner_options.hpp"

namespace laneplan {
namespace {

// The fields of PlannerOptions, in the order of the struct. A field added there
// must be added here and to planner_option_specs().
const std::vector<std::string> kFields = {"mode",
                                          "spacing",
                                          "tie_tolerance",
                                          "widen_lanes",
                                          "reverse_mapping",
                                          "cut_radius",
                                          "on_lane_tolerance",
                                          "intersection_mode",
                                          "line_of_sight",
                                          "fallback",
                                          "smooth",
                                          "smooth_max_offset",
                                          "smooth_max_heading",
                                          "smooth_pull",
                                          "min_turn_radius",
                                          "turn_weight",
                                          "metrics"};

std::string error_of(const PlannerOptions& o) {
  try {
    validate(o);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

/// A value of the spec's field other than its default, in range.
double other_value(const PlannerOptionSpec& spec) {
  switch (spec.type) {
    case OptionType::kBool:
      return 1.0 - spec.default_value;
    case OptionType::kEnum:
      return spec.default_value == 0.0 ? 1.0 : 0.0;
    case OptionType::kInteger:
    case OptionType::kNumber:
      break;
  }
  return spec.default_value == spec.max ? spec.min + (spec.max - spec.min) / 2 : spec.max;
}

TEST(PlannerOptionSpecs, EveryFieldOnceInStructOrder) {
  std::vector<std::string> names;
  std::set<std::string> flags;
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    names.emplace_back(spec.name);
    EXPECT_TRUE(flags.insert(spec.flag).second) << spec.flag;
    EXPECT_EQ(find_planner_option(spec.name), &spec);
    EXPECT_NE(std::string(spec.doc), "") << spec.name;
  }
  EXPECT_EQ(names, kFields);
  EXPECT_EQ(find_planner_option("no_such_option"), nullptr);
}

TEST(PlannerOptionSpecs, EachSpecReadsAndWritesItsOwnField) {
  const auto& specs = planner_option_specs();
  for (const PlannerOptionSpec& spec : specs) {
    PlannerOptions o;
    const double v = other_value(spec);
    set_option(o, spec, v);
    EXPECT_EQ(spec.get(o), v) << spec.name;
    const PlannerOptions defaults;
    for (const PlannerOptionSpec& other : specs) {
      if (&other == &spec) continue;
      EXPECT_EQ(other.get(o), other.get(defaults)) << spec.name << " wrote " << other.name;
    }
  }
}

TEST(PlannerOptionSpecs, DefaultsAreThoseOfTheStruct) {
  const PlannerOptions defaults;
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    EXPECT_EQ(spec.get(defaults), spec.default_value) << spec.name;
    EXPECT_TRUE(in_range(spec, spec.default_value)) << spec.name;
  }
  EXPECT_NO_THROW(validate(defaults));
}

TEST(PlannerOptionSpecs, EnumWordsAreTheToStringWords) {
  PlannerOptions o;
  const PlannerOptionSpec& mode = *find_planner_option("mode");
  ASSERT_EQ(mode.words.size(), 4U);
  for (std::size_t i = 0; i < mode.words.size(); ++i) {
    set_option(o, mode, static_cast<double>(i));
    EXPECT_EQ(std::string(mode.words[i]), to_string(o.mode));
    EXPECT_EQ(parse_word(mode, mode.words[i]), static_cast<double>(i));
  }
  EXPECT_EQ(range_text(*find_planner_option("reverse_mapping")), "paper_rules | projection_only");
  EXPECT_EQ(range_text(*find_planner_option("intersection_mode")), "exact | piecewise");
  EXPECT_FALSE(parse_word(*find_planner_option("reverse_mapping"), "paper"));
  EXPECT_FALSE(parse_word(*find_planner_option("reverse_mapping"), "projection"));
}

// validate() accepts both ends of a closed range and rejects the next double
// (integer, enum index) beyond each; an open end is rejected itself. The message names the option,
// the value and the range.
TEST(PlannerOptionSpecs, ValidateChecksEveryRangeAtItsEnds) {
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    if (spec.type == OptionType::kBool) continue;
    const double step = spec.type == OptionType::kNumber ? 0.0 : 1.0;
    const auto below = [&](double v) { return step > 0 ? v - step : std::nextafter(v, -INFINITY); };
    const auto above = [&](double v) { return step > 0 ? v + step : std::nextafter(v, INFINITY); };
    for (const bool low : {true, false}) {
      const double end = low ? spec.min : spec.max;
      const bool inclusive = low ? spec.min_inclusive : spec.max_inclusive;
      const double outside = low ? below(end) : above(end);
      PlannerOptions o;
      spec.set(o, inclusive ? end : (low ? above(end) : below(end)));
      EXPECT_EQ(error_of(o), "") << spec.name << (low ? " low" : " high");
      if (!inclusive) {
        spec.set(o, end);
        EXPECT_NE(error_of(o), "") << spec.name << " at its open end";
      }
      spec.set(o, outside);
      const std::string e = error_of(o);
      EXPECT_NE(e.find(std::string("planner option ") + spec.name + " = "), std::string::npos) << e;
      EXPECT_NE(e.find(range_text(spec)), std::string::npos) << e;
      PlannerOptions fresh;
      EXPECT_THROW(set_option(fresh, spec, outside), UsageError) << spec.name;
    }
  }
}

TEST(PlannerOptionSpecs, MessagesKeepValueAndRange) {
  PlannerOptions o;
  o.spacing = 0.0005;
  EXPECT_EQ(error_of(o), "planner option spacing = 0.0005 is out of range [0.001, 100] m");
  o = PlannerOptions{};
  o.smooth_max_heading = 2;
  EXPECT_EQ(error_of(o), "planner option smooth_max_heading = 2 is out of range [0, pi/2] rad");
  o = PlannerOptions{};
  o.smooth_pull = 0;
  EXPECT_EQ(error_of(o), "planner option smooth_pull = 0 is out of range (0, 1e6]");
  o = PlannerOptions{};
  o.widen_lanes = 0;
  EXPECT_EQ(error_of(o), "planner option widen_lanes = 0 is out of range [1, 1000]");
  PlannerOptions p;
  EXPECT_THROW(set_option(p, *find_planner_option("widen_lanes"), 2.5), UsageError);
  EXPECT_THROW(set_option(p, *find_planner_option("spacing"), NAN), UsageError);
  o = PlannerOptions{};
  o.mode = static_cast<SearchMode>(7);
  EXPECT_NE(error_of(o).find("planner option mode = 7 is out of range hierarchy"),
            std::string::npos);
}

/// The docs/planning.md row of a spec.
std::string doc_row(const PlannerOptionSpec& spec) {
  std::string range;
  if (spec.type == OptionType::kEnum || spec.type == OptionType::kBool) {
    const std::vector<const char*> words =
        spec.type == OptionType::kBool ? std::vector<const char*>{"true", "false"} : spec.words;
    for (const char* w : words) range += (range.empty() ? "`" : ", `") + std::string(w) + "`";
  } else {
    range = range_text(spec);
  }
  return "| `" + std::string(spec.name) + "` | `" + spec.flag + "` | `" +
         value_text(spec, spec.default_value) + "` | " + range + " | " + spec.doc + " |";
}

// docs/planning.md's options table is the spec table: on a mismatch, the
// message is the table to paste there.
TEST(PlannerOptionSpecs, DocsTableIsTheSpecTable) {
  std::ifstream in(std::string(LANEPLAN_SOURCE_DIR) + "/docs/planning.md");
  ASSERT_TRUE(in);
  std::vector<std::string> rows;
  std::string line;
  bool in_options = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_options = line == "## Options";
    if (in_options && line.rfind("| `", 0) == 0) rows.push_back(line);
  }
  std::vector<std::string> want;
  std::ostringstream table;
  table << "| field | CLI flag | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const PlannerOptionSpec& spec : planner_option_specs()) {
    want.push_back(doc_row(spec));
    table << want.back() << "\n";
  }
  EXPECT_EQ(rows, want) << "docs/planning.md, \"Options\", should have:\n" << table.str();
}

}  // namespace
}  // namespace laneplan
