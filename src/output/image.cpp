// Pictures of one intersection's two-layer potential map (the paper's Fig. 5):
// PGM and PNG rasters, one pixel a cell, and an SVG that puts the raster under
// the lanes and the intersection outline, in metres.
//
// The PNG is written by hand, with zlib "stored" (uncompressed) deflate blocks:
// an intersection grid is a few hundred cells a side, so compression would
// save little, and a hand-written encoder keeps zlib/libpng out of the
// dependencies of a library meant for small ARM boards.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "laneplan/error.hpp"
#include "laneplan/output.hpp"
#include "output/svg_text.hpp"

namespace laneplan {
namespace {

// The grey of a potential at p0. Not 0: black is kept for lethal cells, so the
// two never look alike.
constexpr int kGreyAtMax = 32;

// A PNG row is 1 + 3 width bytes; past this the image is not a debugging aid
// any more and the sizes would overflow the 32-bit fields of PNG and zlib.
constexpr std::size_t kMaxImageBytes = std::size_t{1} << 30;

struct Rgb {
  std::uint8_t r, g, b;
};

/// The layer's cells after checking their count: a PotentialMap filled by hand
/// (or a future bug) must not make us read past the vector.
const std::vector<std::uint16_t>& cells_of(const PotentialMap& map, PotentialLayer layer) {
  const std::vector<std::uint16_t>* cells = &map.combined;
  if (layer == PotentialLayer::kStatic) cells = &map.static_layer;
  if (layer == PotentialLayer::kSemantic) cells = &map.semantic_layer;
  const std::size_t expected =
      map.width > 0 && map.height > 0
          ? static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height)
          : 0;
  if (expected == 0 || cells->size() != expected) {
    throw UsageError("potential map of intersection \"" + map.id + "\": " + to_string(layer) +
                     " layer has " + std::to_string(cells->size()) + " cells, expected " +
                     std::to_string(map.width) + " x " + std::to_string(map.height) + " > 0");
  }
  if (expected > kMaxImageBytes / 4) {
    throw UsageError("potential map of intersection \"" + map.id +
                     "\": " + std::to_string(map.width) + " x " + std::to_string(map.height) +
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

// --- PNG ---------------------------------------------------------------------------------

std::uint32_t crc32(const unsigned char* data, std::size_t n, std::uint32_t crc = 0) {
  static const std::array<std::uint32_t, 256> kTable = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) crc = kTable[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::uint32_t adler32(const std::string& data) {
  constexpr std::uint32_t kMod = 65521;
  std::uint32_t a = 1, b = 0;
  // 5552 bytes is the most that can be summed before b may overflow 32 bits.
  std::size_t i = 0;
  while (i < data.size()) {
    const std::size_t end = std::min(data.size(), i + 5552);
    for (; i < end; ++i) {
      a += static_cast<unsigned char>(data[i]);
      b += a;
    }
    a %= kMod;
    b %= kMod;
  }
  return (b << 16) | a;
}

void put_u32_be(std::string& out, std::uint32_t v) {
  out += static_cast<char>(v >> 24);
  out += static_cast<char>((v >> 16) & 0xFFu);
  out += static_cast<char>((v >> 8) & 0xFFu);
  out += static_cast<char>(v & 0xFFu);
}

void put_u16_le(std::string& out, std::uint16_t v) {
  out += static_cast<char>(v & 0xFFu);
  out += static_cast<char>(v >> 8);
}

/// Length, type, data, CRC-32 of type + data.
void put_chunk(std::string& out, const char type[4], const std::string& data) {
  put_u32_be(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  put_u32_be(out,
             crc32(reinterpret_cast<const unsigned char*>(out.data() + start), out.size() - start));
}

/// A zlib stream of stored deflate blocks (RFC 1950 / 1951 BTYPE 00).
std::string zlib_stored(const std::string& raw) {
  constexpr std::size_t kBlock = 65535;  // LEN is 16 bits
  std::string z;
  z.reserve(raw.size() + raw.size() / kBlock * 5 + 16);
  // CMF 0x78: deflate, 32 K window; FLG 0x01 makes CMF*256+FLG a multiple of 31.
  z += static_cast<char>(0x78);
  z += static_cast<char>(0x01);
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min(kBlock, raw.size() - pos);
    const bool final_block = pos + n == raw.size();
    z += static_cast<char>(final_block ? 1 : 0);  // BFINAL, BTYPE = 00
    put_u16_le(z, static_cast<std::uint16_t>(n));
    put_u16_le(z, static_cast<std::uint16_t>(~n & 0xFFFFu));
    z.append(raw, pos, n);
    pos += n;
  } while (pos < raw.size());
  put_u32_be(z, adler32(raw));
  return z;
}

std::string encode_png(int width, int height, const std::string& rgb_rows) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32_be(ihdr, static_cast<std::uint32_t>(width));
  put_u32_be(ihdr, static_cast<std::uint32_t>(height));
  ihdr += static_cast<char>(8);  // bit depth
  ihdr += static_cast<char>(2);  // colour type: RGB
  ihdr += static_cast<char>(0);  // compression: deflate
  ihdr += static_cast<char>(0);  // filter method 0
  ihdr += static_cast<char>(0);  // no interlace
  put_chunk(png, "IHDR", ihdr);
  put_chunk(png, "IDAT", zlib_stored(rgb_rows));
  put_chunk(png, "IEND", "");
  return png;
}

std::string base64(const std::string& data) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const std::uint32_t v = static_cast<unsigned char>(data[i]) << 16 |
                            static_cast<unsigned char>(data[i + 1]) << 8 |
                            static_cast<unsigned char>(data[i + 2]);
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63u];
    out += kDigits[(v >> 6) & 63u];
    out += kDigits[v & 63u];
  }
  if (i < data.size()) {
    std::uint32_t v = static_cast<unsigned char>(data[i]) << 16;
    if (i + 1 < data.size()) v |= static_cast<unsigned char>(data[i + 1]) << 8;
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63u];
    out += i + 1 < data.size() ? kDigits[(v >> 6) & 63u] : '=';
    out += '=';
  }
  return out;
}

// --- SVG ---------------------------------------------------------------------------------

std::string fmt(double v) { return detail::svg_number(v); }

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

constexpr const char* kLaneColour = "#1565C0";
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
  std::string out =
      "P5\n" + std::to_string(map.width) + " " + std::to_string(map.height) + "\n255\n";
  const std::size_t header = out.size();
  out.resize(header + cells.size());
  // The grid is stored bottom row first, an image top row first: flip rows.
  std::size_t k = header;
  for (int r = map.height - 1; r >= 0; --r) {
    for (int c = 0; c < map.width; ++c) out[k++] = static_cast<char>(grey(cells[map.index(c, r)]));
  }
  return out;
}

std::string render_layer_png(const PotentialMap& map, PotentialLayer layer) {
  const std::vector<std::uint16_t>& cells = cells_of(map, layer);
  const std::size_t row_bytes = 1 + 3 * static_cast<std::size_t>(map.width);
  std::string raw(row_bytes * map.height, '\0');
  std::size_t k = 0;
  for (int r = map.height - 1; r >= 0; --r) {
    raw[k++] = 0;  // filter type None: the data are stored, not compressed, anyway
    for (int c = 0; c < map.width; ++c) {
      const Rgb p = pixel(layer, cells[map.index(c, r)]);
      raw[k++] = static_cast<char>(p.r);
      raw[k++] = static_cast<char>(p.g);
      raw[k++] = static_cast<char>(p.b);
    }
  }
  return encode_png(map.width, map.height, raw);
}

std::string render_layer_svg(const Map& map, const PotentialMap& potential, PotentialLayer layer,
                             const SvgOptions& options) {
  if (!(options.scale > 0.0 && options.scale <= 1000.0)) {
    throw UsageError("render_layer_svg: scale " + fmt(options.scale) +
                     " pixels per metre is out of range (0, 1000]");
  }
  const std::string png = render_layer_png(potential, layer);
  const double w = potential.width * potential.resolution;
  const double h = potential.height * potential.resolution;
  const Bounds2 grid{potential.origin.x, potential.origin.y, potential.origin.x + w,
                     potential.origin.y + h};
  // Map frame (y up) -> drawing frame (metres, y down, origin at the grid's top left).
  const auto pt = [&](Point2 p) { return fmt(p.x - grid.min_x) + "," + fmt(grid.max_y - p.y); };
  // Strokes in pixels, so that lanes look the same at any scale.
  const double px = 1.0 / options.scale;

  const std::string title = "intersection " + potential.id + ": " + to_string(layer) + " layer (" +
                            std::to_string(potential.width) + " x " +
                            std::to_string(potential.height) + " cells at " +
                            fmt(potential.resolution) + " m)";
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out +=
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "version=\"1.1\" width=\"" +
      fmt(w * options.scale) + "\" height=\"" + fmt(h * options.scale) + "\" viewBox=\"0 0 " +
      fmt(w) + ' ' + fmt(h) + "\">\n";
  out += "<title>" + xml_escape(title) + "</title>\n";
  out +=
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"5\" refY=\"5\" markerWidth=\"6\" "
      "markerHeight=\"6\" orient=\"auto\" markerUnits=\"strokeWidth\"><path "
      "d=\"M0,1L10,5L0,9z\" fill=\"" +
      std::string(kLaneColour) + "\"/></marker></defs>\n";
  // Both href spellings: SVG 2 viewers read href, older ones only xlink:href.
  // Pixelated, because each pixel is a cell and smoothing would invent values.
  const std::string uri = "data:image/png;base64," + base64(png);
  out += "<image id=\"layer\" x=\"0\" y=\"0\" width=\"" + fmt(w) + "\" height=\"" + fmt(h) +
         "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" href=\"" + uri +
         "\" xlink:href=\"" + uri + "\"/>\n";

  if (potential.area < map.data().areas.size()) {
    std::string d;
    for (const PolygonData& polygon : map.data().areas[potential.area].polygons) {
      for (std::size_t i = 0; i < polygon.outer.size(); ++i) {
        d += (i == 0 ? 'M' : 'L') + pt(polygon.outer[i]);
      }
      if (!polygon.outer.empty()) d += 'Z';
    }
    out += "<path id=\"outline\" d=\"" + d + "\" fill=\"none\" stroke=\"" + kOutlineColour +
           "\" stroke-width=\"" + fmt(2 * px) + "\" stroke-dasharray=\"" + fmt(8 * px) + "," +
           fmt(4 * px) + "\"/>\n";
  }

  // Each lane clipped to the grid, as three points so that marker-mid puts an
  // arrow in the middle of the part that is seen.
  out += "<g id=\"lanes\" fill=\"none\" stroke=\"" + std::string(kLaneColour) +
         "\" stroke-width=\"" + fmt(2 * px) + "\">\n";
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
