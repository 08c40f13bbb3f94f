// Pictures of one intersection's two-layer potential map (the paper's Fig. 5):
// PGM and PNG rasters, one pixel a cell, and an SVG that puts the raster under
// the lanes and the intersection outline, in metres. The PNG encoder is png.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "laneplan/error.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/potential_picture.hpp"
#include "map/potential_map_access.hpp"
#include "output/png.hpp"
#include "output/svg_text.hpp"

namespace laneplan {
namespace {

// The grey of a potential at p0. Not 0: black is kept for lethal cells, so the
// two never look alike.
constexpr int kGreyAtMax = 32;

// A PNG row is 1 + 3 width bytes; past this the image is not a debugging aid
// any more and the sizes would overflow the 32-bit fields of PNG and zlib.
constexpr std::size_t kMaxImageBytes = std::size_t{1} << 30;

using detail::Rgb;

/// The layer's cells after checking their count: a PotentialMap without cells
/// (default-constructed, or a future bug) must not make us read past the vector.
const std::vector<std::uint16_t>& cells_of(const PotentialMap& map, PotentialLayer layer) {
  using detail::PotentialMapAccess;
  const std::vector<std::uint16_t>* cells = &PotentialMapAccess::combined(map);
  if (layer == PotentialLayer::kStatic) cells = &PotentialMapAccess::static_layer(map);
  if (layer == PotentialLayer::kSemantic) cells = &PotentialMapAccess::semantic_layer(map);
  const GridFrame& f = map.frame();
  const std::size_t expected = f.cell_count();
  if (expected == 0 || cells->size() != expected) {
    throw UsageError("potential map of intersection \"" + map.id() + "\": " + to_string(layer) +
                     " layer has " + std::to_string(cells->size()) + " cells, expected " +
                     std::to_string(f.width) + " x " + std::to_string(f.height) + " > 0");
  }
  if (expected > kMaxImageBytes / 4) {
    throw UsageError("potential map of intersection \"" + map.id() +
                     "\": " + std::to_string(f.width) + " x " + std::to_string(f.height) +
                     " cells is too large to draw");
  }
  return *cells;
}

/// 255 (white) at potential 0, linearly down to kGreyAtMax at p0; lethal 0.
std::uint8_t grey(std::uint16_t v) {
  if (v == kLethal) return 0;
  const double t = std::min<double>(v, kPotentialScale) / kPotentialScale;
  return static_cast<std::uint8_t>(std::lround(255.0 - t * (255.0 - kGreyAtMax)));
}

/// Light yellow (low potential: along a lane) to dark violet (p0: far from the
/// lanes), through orange and magenta: stops taken from the "magma" colour map,
/// reversed, which reads like Fig. 5 and stays monotonic in lightness. Lethal
/// black.
Rgb colour(std::uint16_t v) {
  if (v == kLethal) return {0, 0, 0};
  static constexpr std::array<Rgb, 4> kStops = {
      {{252, 253, 191}, {252, 137, 97}, {183, 55, 121}, {59, 15, 112}}};
  const double t = std::min<double>(v, kPotentialScale) / kPotentialScale;
  const double x = t * (kStops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), kStops.size() - 2);
  const double f = x - i;
  const auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  const Rgb& a = kStops[i];
  const Rgb& b = kStops[i + 1];
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

Rgb pixel(PotentialLayer layer, std::uint16_t v) {
  if (layer == PotentialLayer::kStatic) {
    const std::uint8_t g = grey(v);
    return {g, g, g};
  }
  return colour(v);
}

// --- SVG ---------------------------------------------------------------------------------

using detail::svg_number;

using detail::xml_escape;

/// Clips segment ab to the rectangle (Liang-Barsky); false when nothing is left.
bool clip(Point2& a, Point2& b, const Bounds2& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - r.min_x, r.max_x - a.x, a.y - r.min_y, r.max_y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const Point2 a0 = a;
  a = {a0.x + t0 * dx, a0.y + t0 * dy};
  b = {a0.x + t1 * dx, a0.y + t1 * dy};
  return true;
}

constexpr const char* kLayerLaneColour = "#1565C0";
constexpr const char* kOutlineColour = "#00C853";

}  // namespace

const char* to_string(PotentialLayer layer) {
  switch (layer) {
    case PotentialLayer::kStatic:
      return "static";
    case PotentialLayer::kSemantic:
      return "semantic";
    case PotentialLayer::kCombined:
      return "combined";
  }
  return "combined";
}

std::string render_layer_pgm(const PotentialMap& map, PotentialLayer layer) {
  const std::vector<std::uint16_t>& cells = cells_of(map, layer);
  const GridFrame& f = map.frame();
  std::string out = "P5\n" + std::to_string(f.width) + " " + std::to_string(f.height) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + cells.size());
  // The grid is stored bottom row first, an image top row first: flip rows.
  std::size_t k = header;
  for (int r = f.height - 1; r >= 0; --r) {
    for (int c = 0; c < f.width; ++c) out[k++] = static_cast<char>(grey(cells[f.index(c, r)]));
  }
  return out;
}

std::string render_layer_png(const PotentialMap& map, PotentialLayer layer) {
  const std::vector<std::uint16_t>& cells = cells_of(map, layer);
  const GridFrame& f = map.frame();
  const std::size_t row_bytes = 1 + 3 * static_cast<std::size_t>(f.width);
  std::string raw(row_bytes * f.height, '\0');
  std::size_t k = 0;
  for (int r = f.height - 1; r >= 0; --r) {
    raw[k++] = 0;  // filter type None: the data are stored, not compressed, anyway
    for (int c = 0; c < f.width; ++c) {
      const Rgb p = pixel(layer, cells[f.index(c, r)]);
      raw[k++] = static_cast<char>(p.r);
      raw[k++] = static_cast<char>(p.g);
      raw[k++] = static_cast<char>(p.b);
    }
  }
  return detail::encode_png_rgb(f.width, f.height, raw);
}

std::string render_layer_svg(const Map& map, const PotentialMap& potential, PotentialLayer layer,
                             const SvgOptions& options) {
  if (!(options.scale > 0.0 && options.scale <= 1000.0)) {
    throw UsageError("render_layer_svg: scale " + svg_number(options.scale) +
                     " pixels per metre is out of range (0, 1000]");
  }
  const std::string png = render_layer_png(potential, layer);
  const GridFrame& pf = potential.frame();
  const double w = pf.width * pf.resolution;
  const double h = pf.height * pf.resolution;
  const Bounds2 grid{pf.origin.x, pf.origin.y, pf.origin.x + w, pf.origin.y + h};
  // Map frame (y up) -> drawing frame (metres, y down, origin at the grid's top left).
  const auto pt = [&](Point2 p) {
    return svg_number(p.x - grid.min_x) + "," + svg_number(grid.max_y - p.y);
  };
  // Strokes in pixels, so that lanes look the same at any scale.
  const double px = 1.0 / options.scale;

  const std::string title = "intersection " + potential.id() + ": " + to_string(layer) +
                            " layer (" + std::to_string(pf.width) + " x " +
                            std::to_string(pf.height) + " cells at " + svg_number(pf.resolution) +
                            " m)";
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out +=
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "version=\"1.1\" width=\"" +
      svg_number(w * options.scale) + "\" height=\"" + svg_number(h * options.scale) +
      "\" viewBox=\"0 0 " + svg_number(w) + ' ' + svg_number(h) + "\">\n";
  out += "<title>" + xml_escape(title) + "</title>\n";
  out +=
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"5\" refY=\"5\" markerWidth=\"6\" "
      "markerHeight=\"6\" orient=\"auto\" markerUnits=\"strokeWidth\"><path "
      "d=\"M0,1L10,5L0,9z\" fill=\"" +
      std::string(kLayerLaneColour) + "\"/></marker></defs>\n";
  // Both href spellings: SVG 2 viewers read href, older ones only xlink:href.
  // Pixelated, because each pixel is a cell and smoothing would invent values.
  const std::string uri = "data:image/png;base64," + detail::base64(png);
  out += "<image id=\"layer\" x=\"0\" y=\"0\" width=\"" + svg_number(w) + "\" height=\"" +
         svg_number(h) +
         "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"" + uri +
         "\" xlink:href=\"" + uri + "\"/>\n";

  if (potential.area() < map.data().areas.size()) {
    std::string d;
    for (const PolygonData& polygon : map.data().areas[potential.area()].polygons) {
      for (std::size_t i = 0; i < polygon.outer.size(); ++i) {
        d += (i == 0 ? 'M' : 'L') + pt(polygon.outer[i]);
      }
      if (!polygon.outer.empty()) d += 'Z';
    }
    out += "<path id=\"outline\" d=\"" + d + "\" fill=\"none\" stroke=\"" + kOutlineColour +
           "\" stroke-width=\"" + svg_number(2 * px) + "\" stroke-dasharray=\"" +
           svg_number(8 * px) + "," + svg_number(4 * px) + "\"/>\n";
  }

  // Each lane clipped to the grid, as three points so that marker-mid puts an
  // arrow in the middle of the part that is seen.
  out += "<g id=\"lanes\" fill=\"none\" stroke=\"" + std::string(kLayerLaneColour) +
         "\" stroke-width=\"" + svg_number(2 * px) + "\">\n";
  for (const Lane& lane : map.lanes()) {
    Point2 a = lane.start, b = lane.end;
    if (!clip(a, b, grid)) continue;
    const Point2 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    out += "<polyline points=\"" + pt(a) + ' ' + pt(m) + ' ' + pt(b) +
           "\" marker-mid=\"url(#arrow)\"" +
           (lane.usable() ? "" : " stroke-dasharray=\"0.2,0.1\"") + "><title>lane " +
           xml_escape(lane.name) + "</title></polyline>\n";
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace laneplan
