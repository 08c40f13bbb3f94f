#include "cli/render_command.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "cli/cli_io.hpp"
#include "laneplan/error.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/potential_picture.hpp"

namespace laneplan::cli {
namespace {

PotentialLayer parse_layer(const std::string& name) {
  if (name == "static") return PotentialLayer::kStatic;
  if (name == "semantic") return PotentialLayer::kSemantic;
  return PotentialLayer::kCombined;  // CLI11 has checked the name
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderArgs& render) {
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw a layer of one intersection's potential map (like the paper's Fig. 5).");
  cmd->add_option("map", render.map, "Map manifest (YAML)")->required();
  cmd->add_option("--layer", render.layer, "static, semantic or combined (default combined)")
      ->check(CLI::IsMember({"static", "semantic", "combined"}));
  cmd->add_option("--intersection", render.intersection, "Id of the intersection")->required();
  cmd->add_option("-o,--output", render.output,
                  "Picture file; its extension (.png, .pgm, .svg) chooses the format")
      ->required();
  cmd->add_option("--scale", render.scale, "SVG pixels per metre (default 50)")
      ->check(CLI::Range(1.0, 1000.0));
  cmd->footer(kExitCodesFooter);
  return cmd;
}

std::string image_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" && ext != ".pgm" && ext != ".svg") {
    throw UsageError("-o " + path + ": unknown picture format \"" + ext +
                     "\" (the file name must end in .png, .pgm or .svg)");
  }
  return ext;
}

int run_render_command(const RenderArgs& args) {
  const std::string format = image_format(args.output);
  const PotentialLayer layer = parse_layer(args.layer);
  const LoadedMap loaded = load_map_file(args.map);
  const PotentialMap* potential = loaded.map->potential_map(args.intersection);
  if (potential == nullptr) {
    std::string ids;
    for (const PotentialMap& p : loaded.map->potential_maps()) {
      ids += (ids.empty() ? "" : ", ") + p.id();
    }
    throw UsageError("unknown intersection \"" + args.intersection + "\" in " + args.map +
                     (ids.empty() ? ": the map has no intersection" : "; valid ids: " + ids));
  }
  std::string picture;
  if (format == ".png") {
    picture = render_layer_png(*potential, layer);
  } else if (format == ".pgm") {
    picture = render_layer_pgm(*potential, layer);
  } else {
    SvgOptions options;
    options.scale = args.scale;
    picture = render_layer_svg(*loaded.map, *potential, layer, options);
  }
  write_output(args.output, picture);
  return kExitOk;
}

}  // namespace laneplan::cli
