// Fuzz target: the PGM reader (P5 and P2), then the map_server interpretation of
// every decoded image in each mode. Only MapError may be thrown, for bad input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/parts.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace {

laneplan::io::OccupancyYaml fixed_yaml(laneplan::io::OccupancyYaml::Mode mode, bool negate) {
  laneplan::io::OccupancyYaml yaml;
  yaml.image = "fuzz.pgm";
  yaml.resolution = 0.05;
  yaml.mode = mode;
  yaml.negate = negate;
  return yaml;
}

void interpret(const laneplan::io::PgmImage& image, laneplan::io::OccupancyYaml::Mode mode,
               bool negate) {
  const laneplan::OccupancyData grid =
      laneplan::io::occupancy_from_image(image, fixed_yaml(mode, negate), "fuzz.yaml");
  if (grid.cells.size() != image.pixels.size()) std::abort();
  for (const std::int8_t cell : grid.cells) {
    if (cell < -1 || cell > 100) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using Mode = laneplan::io::OccupancyYaml::Mode;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  laneplan::io::PgmImage image;
  try {
    image = laneplan::io::parse_pgm(bytes, "fuzz.pgm");
  } catch (const laneplan::MapError&) {
    return 0;  // expected for bad input
  }
  if (image.width <= 0 || image.height <= 0 || image.maxval < 1 || image.maxval > 255 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
    std::abort();
  }
  for (const std::uint8_t value : image.pixels) {
    if (value > image.maxval) std::abort();
  }
  interpret(image, Mode::kTrinary, false);
  interpret(image, Mode::kScale, (size & 1) != 0);
  interpret(image, Mode::kRaw, false);
  return 0;
}
