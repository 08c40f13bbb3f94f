#include "cli/planner_flags.hpp"

namespace laneplan::cli {

void add_planner_flags(CLI::App& cmd, PlannerFlags& flags) {
  cmd.add_option("--intersection-mode", flags.intersection_mode,
                 "exact (default): minimal total over every exit/entry pair; piecewise: the "
                 "paper's Alg. 3, exit and entry by graph length alone")
      ->check(CLI::IsMember({"exact", "piecewise"}));
  cmd.add_option("--reverse-mapping", flags.reverse_mapping,
                 "paper (default): the three mapping rules on every lane of Psi; projection: "
                 "a reverse lane maps only where the point projects onto it")
      ->check(CLI::IsMember({"paper", "projection"}));
  cmd.add_option("--cut-radius", flags.cut_radius,
                 "Also map start and goal onto every lane within R metres whose cut is "
                 "obstacle-free (default 0: off)")
      ->check(CLI::Range(0.0, 100.0));
  cmd.add_flag("--no-line-of-sight", flags.no_line_of_sight,
               "Inside intersections, the grid paths alone (the paper): no straight "
               "segment to a crossing in sight");
  cmd.add_flag("--no-fallback", flags.no_fallback,
               "Fail instead of planning on the whole-map grid when the road network "
               "gives no path");
  cmd.add_flag("--smooth", flags.smooth,
               "Smooth the output into a reference line (max offset 0.3 m, heading along "
               "lanes within 30 degrees)");
}

PlannerOptions planner_options(const PlannerFlags& flags) {
  PlannerOptions options;
  options.intersection_mode = flags.intersection_mode == "piecewise" ? IntersectionMode::kPiecewise
                                                                     : IntersectionMode::kExact;
  options.reverse_mapping = flags.reverse_mapping == "projection" ? ReverseMapping::kProjectionOnly
                                                                  : ReverseMapping::kPaperRules;
  options.cut_radius = flags.cut_radius;
  options.line_of_sight = !flags.no_line_of_sight;
  options.fallback = !flags.no_fallback;
  options.smooth = flags.smooth;
  return options;
}

}  // namespace laneplan::cli
