// laneplan_make_garage: writes a generated garage as map files (data/garage/ is
// made with it). Not installed; plain argument parsing keeps it free of CLI11.
//
//   laneplan_make_garage OUTDIR [--stem garage] [--width W] [--length L]
//                        [--long N] [--cross M] [--seed S] [--resolution R]
//                        [--parked F] [--parked-seed S]
//
// data/garage_in_use/ is `laneplan_make_garage data/garage_in_use --stem garage_in_use
// --parked 0.7`.
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>

#include "laneplan/demo/garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace {

constexpr int kExitBadArgs = 2;

const char* const kUsage =
    "usage: laneplan_make_garage OUTDIR [options]\n"
    "Writes OUTDIR/<stem>.yaml, <stem>.geojson, <stem>_occupancy.yaml and\n"
    "<stem>_occupancy.pgm for a generated garage (laneplan::generate_garage).\n"
    "options (defaults are the demo garage of data/garage/):\n"
    "  --stem NAME        file name stem (default garage)\n"
    "  --width W          size along x, metres (default 75)\n"
    "  --length L         size along y, metres (default 128)\n"
    "  --long N           passages along y (default 4)\n"
    "  --cross M          passages along x (default 3)\n"
    "  --seed S           0: regular garage; else random closed lanes, missing turns,\n"
    "                     extra pillars (default 0)\n"
    "  --resolution R     occupancy cell size, metres; <= 0 writes none (default 0.05)\n"
    "  --parked F         share of the parking stalls taken by parked cars, [0, 1]\n"
    "                     (default 0: empty parking; data/garage_in_use/ is 0.7)\n"
    "  --parked-seed S    seed of which stalls are taken (default 1)\n";

/// Strict number parsing: the whole argument must be the number.
double parse_double(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw laneplan::UsageError(flag + ": \"" + text + "\" is not a number");
  }
  return value;
}

long long parse_integer(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw laneplan::UsageError(flag + ": \"" + text + "\" is not an integer");
  }
  return value;
}

/// A passage count; out-of-range values are left to generate_garage's check.
int parse_count(const std::string& flag, const std::string& text) {
  const long long value = parse_integer(flag, text);
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    throw laneplan::UsageError(flag + ": " + text + " is out of range");
  }
  return static_cast<int>(value);
}

struct Args {
  std::string out_dir;
  std::string stem = "garage";
  laneplan::GarageSpec spec;
};

Args parse_args(int argc, char** argv) {
  Args args;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (arg.rfind("--", 0) != 0) {
      if (!args.out_dir.empty()) throw laneplan::UsageError("more than one OUTDIR: " + arg);
      args.out_dir = arg;
      continue;
    }
    if (k + 1 >= argc) throw laneplan::UsageError(arg + " needs a value");
    const std::string value = argv[++k];
    if (arg == "--stem") {
      args.stem = value;
    } else if (arg == "--width") {
      args.spec.width = parse_double(arg, value);
    } else if (arg == "--length") {
      args.spec.length = parse_double(arg, value);
    } else if (arg == "--long") {
      args.spec.long_passages = parse_count(arg, value);
    } else if (arg == "--cross") {
      args.spec.cross_passages = parse_count(arg, value);
    } else if (arg == "--seed") {
      const long long seed = parse_integer(arg, value);
      if (seed < 0) throw laneplan::UsageError("--seed must be >= 0");
      args.spec.seed = static_cast<std::uint64_t>(seed);
    } else if (arg == "--parked") {
      args.spec.parked_fraction = parse_double(arg, value);
    } else if (arg == "--parked-seed") {
      const long long seed = parse_integer(arg, value);
      if (seed < 0) throw laneplan::UsageError("--parked-seed must be >= 0");
      args.spec.parked_seed = static_cast<std::uint64_t>(seed);
    } else if (arg == "--resolution") {
      args.spec.occupancy_resolution = parse_double(arg, value);
    } else {
      throw laneplan::UsageError("unknown option " + arg);
    }
  }
  if (args.out_dir.empty()) throw laneplan::UsageError("missing OUTDIR");
  return args;
}

std::size_t parked_cars(const laneplan::MapData& map) {
  std::size_t cars = 0;
  for (const auto& area : map.areas) cars += area.id.rfind("O-CAR-", 0) == 0;
  return cars;
}

void print_summary(const laneplan::MapData& map, const Args& args) {
  int counts[4] = {0, 0, 0, 0};
  for (const auto& area : map.areas) ++counts[static_cast<int>(area.kind)];
  std::size_t pieces = 0;
  for (const auto& lane : map.lanes) pieces += lane.points.size() - 1;
  std::cout << "wrote " << args.out_dir << "/" << args.stem << ".yaml: " << counts[0]
            << " passages, " << counts[1] << " intersections, " << counts[2] << " parking areas, "
            << counts[3] << " obstacles, " << map.lanes.size() << " lane features (" << pieces
            << " two-node lanes)";
  if (args.spec.parked_fraction > 0.0) {
    // Every stall taken gives the stall count.
    laneplan::GarageSpec all = args.spec;
    all.parked_fraction = 1.0;
    all.occupancy_resolution = 0.0;
    std::cout << ", " << parked_cars(map) << " parked cars in "
              << parked_cars(laneplan::generate_garage(all)) << " stalls";
  }
  if (map.occupancy) {
    std::cout << ", occupancy " << map.occupancy->frame.width << " x "
              << map.occupancy->frame.height << " cells";
  }
  std::cout << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    args = parse_args(argc, argv);
  } catch (const laneplan::Error& e) {
    std::cerr << "laneplan_make_garage: " << e.what() << "\n" << kUsage;
    return kExitBadArgs;
  }
  try {
    const laneplan::MapData map = laneplan::generate_garage(args.spec);
    laneplan::io::write_map(map, args.out_dir, args.stem);
    print_summary(map, args);
  } catch (const laneplan::Error& e) {
    std::cerr << "laneplan_make_garage: " << e.what() << "\n";
    return kExitBadArgs;
  }
  return 0;
}
