// laneplan: the command-line tool.
//
//   laneplan plan MAP.yaml --start X,Y[,THETA] --goal X,Y[,THETA]
//                [--format json|geojson|csv] [-o FILE] [--svg FILE] [--png FILE] [--png-scale
//                PX_PER_M] [--repeat N]
//                [--via X,Y[,THETA]]... [--close LANE_ID]...
//                [--block "X1,Y1 X2,Y2 X3,Y3 ..."]... [PLANNER FLAGS]
//   laneplan batch MAP.yaml --queries Q.jsonl [--threads N] [-o R.jsonl] [PLANNER FLAGS]
//     PLANNER FLAGS: one a PlannerOptions field (planner_option_specs(), docs/planning.md):
//                [--mode hierarchy|multi_source|branch_and_bound|brute_force] [--spacing M]
//                [--intersection-mode exact|piecewise]
//                [--reverse-mapping paper_rules|projection_only] [--cut-radius R]
//                [--no-line-of-sight] [--no-fallback] [--smooth] ...
//   laneplan validate MAP.yaml
//   laneplan info MAP.yaml [--json]
//   laneplan import nav2 GRAPH.geojson [--occupancy MAP.yaml] [--corridor W]
//                  [--junction-radius R] [--param KEY=VALUE]... -o OUT.yaml
//   laneplan import lanelet2 MAP.osm --origin LAT,LON [--projector local_cartesian|utm]
//                  [--participant vehicle] [--param KEY=VALUE]... -o OUT.yaml
//   laneplan export nav2 MAP.yaml [-o GRAPH.geojson]
//   laneplan cover MAP.yaml --lanes [all] | --areas ID[,ID]... [--width W]
//                  [--angle DEG|auto] [--start X,Y] [-o FILE.json] [--svg FILE.svg]
//                  [PLANNER FLAGS]
//   laneplan render MAP.yaml --layer static|semantic|combined --intersection ID
//                  -o FILE.png|.pgm|.svg [--scale PX_PER_M]
//
// Exit codes (a contract scripts rely on): 0 path found / map valid / picture
// written / tour or mission planned, 1 no path, 2 bad map, bad arguments (an unknown intersection
// id too) or a file that cannot be read or written. Every failure is reported on stderr as
// "laneplan: ..." naming the file; nothing escapes main as an exception. Each
// command lives in its own cli/*_command file; main only dispatches.
#include <exception>
#include <iostream>

#include "cli/cli_io.hpp"
#include "cli/command_line.hpp"
#include "laneplan/error.hpp"

int main(int argc, char** argv) {
  try {
    const laneplan::cli::CommandLine line =
        laneplan::cli::parse_command_line(argc, argv, std::cout, std::cerr);
    if (line.exit_code) return *line.exit_code;
    return laneplan::cli::run_command(line);
  } catch (const laneplan::MapError& e) {
    std::cerr << "laneplan: bad map: " << e.what() << "\n";
  } catch (const laneplan::Error& e) {
    std::cerr << "laneplan: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "laneplan: error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "laneplan: unknown error\n";
  }
  return laneplan::cli::kExitBad;
}
