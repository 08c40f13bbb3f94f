#include "cli/cli_io.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace laneplan::cli {

void check_readable(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw UsageError("cannot read " + path + ": it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read " + path + ": " + std::strerror(errno));
}

void write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text << std::flush;
    return;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw UsageError("cannot write " + path + ": " + std::strerror(errno));
  out << text;
  out.flush();
  if (!out) throw UsageError("cannot write " + path + ": " + std::strerror(errno));
}

LoadedMap load_map_file(const std::string& path) {
  check_readable(path);
  MapData data = io::load_map(path);
  const auto t0 = std::chrono::steady_clock::now();
  LoadedMap loaded;
  loaded.map = Map::build(std::move(data));
  loaded.build_ms = ms_since(t0);
  return loaded;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace laneplan::cli
