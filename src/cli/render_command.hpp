// `laneplan render MAP --layer static|semantic|combined --intersection ID
// -o FILE.png|.pgm|.svg [--scale PX_PER_M]`: a layer of one intersection's potential
// map, like the paper's Fig. 5.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace laneplan::cli {

struct RenderArgs {
  std::string map;
  std::string layer = "combined";
  std::string intersection;
  std::string output;
  double scale = 50.0;  ///< SVG pixels per metre: an intersection is only ~10 m wide
};

/// Registers `render`; the handle says whether it was chosen.
CLI::App* add_render_command(CLI::App& app, RenderArgs& render);

/// ".png", ".pgm" or ".svg" (lower case) of a picture path, else a UsageError.
std::string image_format(const std::string& path);

/// Writes the picture; 0. An unknown intersection id is a UsageError listing the ids.
int run_render_command(const RenderArgs& args);

}  // namespace laneplan::cli
