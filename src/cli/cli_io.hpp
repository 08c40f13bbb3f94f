// What every command of `laneplan` shares: the exit codes, reading a map file,
// writing an output file or stdout. Every failure here is a UsageError naming
// the file, which main() reports as "laneplan: ..." with exit code 2.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "laneplan/map.hpp"

namespace laneplan::cli {

/// The exit codes, a contract scripts rely on.
inline constexpr int kExitOk = 0;      ///< done: a path, a valid map, a file written
inline constexpr int kExitNoPath = 1;  ///< planned, but no path (tour, mission)
inline constexpr int kExitBad = 2;     ///< a bad map, bad arguments, a file not read or written

/// The footer of the commands whose exit codes are the plain ones.
inline constexpr const char* kExitCodesFooter =
    "Exit codes: 0 path found / map valid / picture written, 1 no path, 2 bad map, bad "
    "arguments, unknown intersection or a file that cannot be read or written.";

/// Fails early, with the file named, for a path that cannot be read: the
/// loaders would say so too, but this gives one message for every command.
void check_readable(const std::string& path);

/// Writes text to path, or to stdout when path is empty.
void write_output(const std::string& path, const std::string& text);

/// A map read and built, with the time Map::build took.
struct LoadedMap {
  std::shared_ptr<const Map> map;
  double build_ms = 0.0;  ///< Map::build alone, files excluded
};

/// check_readable, io::load_map, Map::build.
LoadedMap load_map_file(const std::string& path);

/// Milliseconds since t0 on the steady clock.
double ms_since(std::chrono::steady_clock::time_point t0);

}  // namespace laneplan::cli
