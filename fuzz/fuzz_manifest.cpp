// Fuzz target: the YAML readers (map manifest and map_server occupancy YAML).
// parse_manifest reports every problem as a Diagnostic and must never throw;
// parse_occupancy_yaml may only throw MapError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  laneplan::io::Diagnostics diagnostics;
  laneplan::io::parse_manifest(text, "fuzz.yaml", diagnostics);
  for (const auto& d : diagnostics) (void)d.format();
  try {
    laneplan::io::parse_occupancy_yaml(text, "fuzz.yaml");
  } catch (const laneplan::MapError&) {
    // Expected for bad input.
  }
  return 0;
}
