// Tests of the pictures of a potential map (render_layer_pgm / _png / _svg) and of
// `laneplan render`. The PNG is decoded here with a CRC-32, an Adler-32 and a
// stored-block inflater written independently of src/output/png.cpp, so that
// one shared mistake cannot make the encoder and the check agree.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "demo_garage.hpp"
#include "laneplan/error.hpp"
#include "laneplan/io.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/planner.hpp"
#include "laneplan/potential_map.hpp"
#include "laneplan/potential_picture.hpp"
#include "map/potential_map_access.hpp"
#include "test_maps.hpp"
#include "test_text.hpp"

namespace laneplan {
namespace {

using test::kDemoGarage;

using test::occurrences;

namespace fs = std::filesystem;
using test::CliRun;
using test::describe;
using test::laneplan;
using test::q;
using test::scratch;
using test::slurp;

// --- a hand-filled potential map ---------------------------------------------------------

using detail::PotentialMapAccess;

/// width x height cells of intersection "X" (area `area`); every layer filled by value(c, r).
template <typename F>
PotentialMap filled(int width, int height, F value, std::size_t area = 0) {
  const GridFrame f{width, height, 0.5, {9.0, -1.0}};
  PotentialMap m = PotentialMapAccess::make(area, "X", f);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  PotentialMapAccess::static_layer(m).assign(n, 0);
  PotentialMapAccess::semantic_layer(m).assign(n, 0);
  PotentialMapAccess::combined(m).assign(n, 0);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const std::uint16_t v = value(c, r);
      PotentialMapAccess::static_layer(m)[f.index(c, r)] = v == kLethal ? kLethal : 0;
      PotentialMapAccess::semantic_layer(m)[f.index(c, r)] = v == kLethal ? 0 : v;
      PotentialMapAccess::combined(m)[f.index(c, r)] = v;
    }
  }
  return m;
}

// 3 x 2: bottom row 0, half, p0; top row lethal, 0, lethal.
PotentialMap small() {
  return filled(3, 2, [](int c, int r) -> std::uint16_t {
    static const std::uint16_t kRows[2][3] = {{0, kPotentialScale / 2, kPotentialScale},
                                              {kLethal, 0, kLethal}};
    return kRows[r][c];
  });
}

// --- an independent PNG reader ------------------------------------------------------------

std::uint32_t be32(const std::string& s, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s.at(at))) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s.at(at + 1))) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s.at(at + 2))) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s.at(at + 3)));
}

// Bit by bit, no table: slow and obviously the textbook definition.
std::uint32_t reference_crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

std::uint32_t reference_adler32(const std::string& bytes) {
  std::uint64_t a = 1, b = 0;
  for (unsigned char c : bytes) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  return static_cast<std::uint32_t>(b << 16 | a);
}

struct DecodedPng {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
  std::vector<std::string> chunk_types;
  int stored_blocks = 0;
  std::vector<std::uint8_t> rgb;  ///< top row first, 3 bytes a pixel

  std::vector<std::uint8_t> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Checks every structural rule it can (signature, CRCs, zlib header, stored
// blocks with LEN/NLEN, Adler-32, filter bytes) with gtest assertions.
DecodedPng decode_png(const std::string& png) {
  DecodedPng d;
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string idat, plte;
  std::size_t pos = 8;
  while (pos + 12 <= png.size()) {
    const std::uint32_t length = be32(png, pos);
    const std::string type = png.substr(pos + 4, 4);
    EXPECT_LE(pos + 12 + length, png.size()) << type;
    const std::string data = png.substr(pos + 8, length);
    EXPECT_EQ(be32(png, pos + 8 + length), reference_crc32(type + data)) << "CRC of " << type;
    d.chunk_types.push_back(type);
    if (type == "IHDR") {
      EXPECT_EQ(length, 13u);
      d.width = be32(data, 0);
      d.height = be32(data, 4);
      d.bit_depth = static_cast<unsigned char>(data.at(8));
      d.colour_type = static_cast<unsigned char>(data.at(9));
      EXPECT_EQ(data.substr(10, 3), std::string(3, '\0')) << "compression, filter, interlace";
    } else if (type == "IDAT") {
      idat += data;
    } else if (type == "PLTE") {
      EXPECT_EQ(length % 3, 0u);
      plte = data;
    }
    pos += 12 + length;
  }
  EXPECT_EQ(pos, png.size()) << "bytes after the last chunk";
  EXPECT_FALSE(d.chunk_types.empty());
  if (d.chunk_types.empty()) return d;
  EXPECT_EQ(d.chunk_types.front(), "IHDR");
  EXPECT_EQ(d.chunk_types.back(), "IEND");

  // zlib: CMF (deflate, window <= 32 K), FLG check bits, no preset dictionary.
  EXPECT_GE(idat.size(), 6u);
  if (idat.size() < 6) return d;
  const unsigned cmf = static_cast<unsigned char>(idat[0]);
  const unsigned flg = static_cast<unsigned char>(idat[1]);
  EXPECT_EQ(cmf & 15u, 8u);
  EXPECT_LE(cmf >> 4, 7u);
  EXPECT_EQ((cmf * 256 + flg) % 31, 0u);
  EXPECT_EQ(flg & 32u, 0u);
  std::string raw;
  std::size_t p = 2;
  bool final_block = false;
  while (!final_block && p + 5 <= idat.size()) {
    const unsigned header = static_cast<unsigned char>(idat[p]);
    final_block = (header & 1u) != 0;
    EXPECT_EQ((header >> 1) & 3u, 0u) << "only stored blocks are expected";
    const unsigned len = static_cast<unsigned char>(idat[p + 1]) |
                         static_cast<unsigned>(static_cast<unsigned char>(idat[p + 2])) << 8;
    const unsigned nlen = static_cast<unsigned char>(idat[p + 3]) |
                          static_cast<unsigned>(static_cast<unsigned char>(idat[p + 4])) << 8;
    EXPECT_EQ(len ^ 0xFFFFu, nlen);
    raw += idat.substr(p + 5, len);
    p += 5 + len;
    ++d.stored_blocks;
  }
  EXPECT_TRUE(final_block);
  EXPECT_EQ(p + 4, idat.size()) << "Adler-32 must end the stream";
  if (p + 4 <= idat.size()) {
    EXPECT_EQ(be32(idat, p), reference_adler32(raw));
  }

  EXPECT_EQ(d.bit_depth, 8);
  EXPECT_TRUE(d.colour_type == 2 || d.colour_type == 3) << d.colour_type;
  const bool palette = d.colour_type == 3;
  EXPECT_EQ(palette, !plte.empty()) << "a palette image needs PLTE, an RGB one has none";
  const std::size_t row = 1 + (palette ? 1 : 3) * static_cast<std::size_t>(d.width);
  EXPECT_EQ(raw.size(), row * d.height);
  if (raw.size() != row * d.height) return d;
  for (std::uint32_t y = 0; y < d.height; ++y) {
    EXPECT_EQ(raw[y * row], '\0') << "filter type of row " << y;
    for (std::size_t i = 1; i < row; ++i) {
      const auto v = static_cast<std::uint8_t>(raw[y * row + i]);
      if (!palette) {
        d.rgb.push_back(v);
        continue;
      }
      EXPECT_LT(3u * v + 2, plte.size()) << "palette index " << int{v};
      if (3u * v + 2 >= plte.size()) return d;
      for (int k = 0; k < 3; ++k) d.rgb.push_back(static_cast<std::uint8_t>(plte[3u * v + k]));
    }
  }
  return d;
}

int lightness(const std::vector<std::uint8_t>& rgb) {
  return 299 * rgb[0] + 587 * rgb[1] + 114 * rgb[2];  // Rec. 601 luma, x 1000
}

// --- PGM ----------------------------------------------------------------------------------

TEST(RenderPgm, HeaderSizeRowOrderAndGreys) {
  const PotentialMap m = small();
  const std::string pgm = render_layer_pgm(m, PotentialLayer::kCombined);
  const std::string header = "P5\n3 2\n255\n";
  ASSERT_EQ(pgm.substr(0, header.size()), header);
  ASSERT_EQ(pgm.size(), header.size() + 6);
  const auto px = [&](int x, int y) {
    return static_cast<unsigned char>(pgm[header.size() + y * 3 + x]);
  };
  // Image row 0 is the grid's top row (r = 1): lethal, 0, lethal.
  EXPECT_EQ(px(0, 0), 0);
  EXPECT_EQ(px(1, 0), 255);
  EXPECT_EQ(px(2, 0), 0);
  // Image row 1 is the grid's bottom row: 0, half, p0.
  EXPECT_EQ(px(0, 1), 255);
  EXPECT_NEAR(px(1, 1), (255 + 32) / 2.0, 1.0);
  EXPECT_EQ(px(2, 1), 32) << "p0 is dark grey, not black: black means lethal";
}

TEST(RenderPgm, EachLayerIsItsOwnGrid) {
  const PotentialMap m = small();
  const std::string header = "P5\n3 2\n255\n";
  const std::string s = render_layer_pgm(m, PotentialLayer::kStatic).substr(header.size());
  const std::string p = render_layer_pgm(m, PotentialLayer::kSemantic).substr(header.size());
  EXPECT_EQ(s, std::string("\0\xff\0\xff\xff\xff", 6));  // only the lethal cells
  EXPECT_EQ(static_cast<unsigned char>(p[0]), 255) << "lethal is not in the semantic layer";
  EXPECT_EQ(static_cast<unsigned char>(p[5]), 32);
}

TEST(RenderPgm, WrongSizeIsAUsageError) {
  PotentialMap m = small();
  PotentialMapAccess::semantic_layer(m).pop_back();
  EXPECT_THROW(render_layer_pgm(m, PotentialLayer::kSemantic), UsageError);
  EXPECT_NO_THROW(render_layer_pgm(m, PotentialLayer::kStatic));
  EXPECT_THROW(render_layer_png(m, PotentialLayer::kSemantic), UsageError);
  PotentialMap empty;
  EXPECT_THROW(render_layer_pgm(empty, PotentialLayer::kCombined), UsageError);
  EXPECT_THROW(render_layer_png(empty, PotentialLayer::kCombined), UsageError);
}

TEST(RenderLayer, Names) {
  EXPECT_STREQ(to_string(PotentialLayer::kStatic), "static");
  EXPECT_STREQ(to_string(PotentialLayer::kSemantic), "semantic");
  EXPECT_STREQ(to_string(PotentialLayer::kCombined), "combined");
}

// --- PNG ----------------------------------------------------------------------------------

TEST(RenderPng, ChunksCrcsAndColours) {
  const PotentialMap m = small();
  const DecodedPng d = decode_png(render_layer_png(m, PotentialLayer::kCombined));
  ASSERT_EQ(d.width, 3u);
  ASSERT_EQ(d.height, 2u);
  EXPECT_EQ(d.chunk_types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  ASSERT_EQ(d.rgb.size(), 18u);
  const std::vector<std::uint8_t> black{0, 0, 0};
  EXPECT_EQ(d.at(0, 0), black) << "lethal";
  EXPECT_EQ(d.at(2, 0), black);
  EXPECT_EQ(d.at(1, 0), (std::vector<std::uint8_t>{252, 253, 191})) << "0: light yellow";
  EXPECT_EQ(d.at(0, 1), d.at(1, 0));
  EXPECT_EQ(d.at(2, 1), (std::vector<std::uint8_t>{59, 15, 112})) << "p0: dark violet";
  // Violet: blue over green, red over green; and darker as the potential grows.
  EXPECT_GT(d.at(2, 1)[2], d.at(2, 1)[1]);
  EXPECT_GT(lightness(d.at(0, 1)), lightness(d.at(1, 1)));
  EXPECT_GT(lightness(d.at(1, 1)), lightness(d.at(2, 1)));
  EXPECT_GT(lightness(d.at(2, 1)), lightness(black));
}

TEST(RenderPng, ColourDarkensMonotonicallyWithPotential) {
  constexpr int n = 257;
  const PotentialMap m = filled(n, 1, [](int c, int) {
    return static_cast<std::uint16_t>(static_cast<long>(kPotentialScale) * c / (n - 1));
  });
  const DecodedPng d = decode_png(render_layer_png(m, PotentialLayer::kSemantic));
  ASSERT_EQ(d.rgb.size(), 3u * n);
  for (int c = 1; c < n; ++c) EXPECT_LE(lightness(d.at(c, 0)), lightness(d.at(c - 1, 0))) << c;
}

TEST(RenderPng, StaticLayerIsTheGreyOfThePgm) {
  const PotentialMap m = small();
  const DecodedPng d = decode_png(render_layer_png(m, PotentialLayer::kStatic));
  const std::string pgm = render_layer_pgm(m, PotentialLayer::kStatic);
  const std::string grey = pgm.substr(pgm.size() - 6);
  ASSERT_EQ(d.rgb.size(), 18u);
  for (int i = 0; i < 6; ++i) {
    const auto g = static_cast<std::uint8_t>(grey[i]);
    EXPECT_EQ(d.at(i % 3, i / 3), (std::vector<std::uint8_t>{g, g, g})) << i;
  }
}

// More than 65535 bytes of image data: several stored blocks, rows that straddle
// block boundaries, and a non-square grid whose rows must not be swapped.
TEST(RenderPng, LargeGridSpansStoredBlocksAndKeepsEveryPixel) {
  const int w = 201, h = 150;
  const auto value = [](int c, int r) -> std::uint16_t {
    if ((c * 7 + r * 3) % 11 == 0) return kLethal;
    return (c + r) % 2 == 0 ? 0 : kPotentialScale;
  };
  const PotentialMap m = filled(w, h, value);
  const DecodedPng d = decode_png(render_layer_png(m, PotentialLayer::kCombined));
  ASSERT_EQ(d.width, static_cast<std::uint32_t>(w));
  ASSERT_EQ(d.height, static_cast<std::uint32_t>(h));
  EXPECT_GE(d.stored_blocks, 2);
  ASSERT_EQ(d.rgb.size(), 3u * w * h);
  const std::vector<std::uint8_t> kColour[3] = {{252, 253, 191}, {59, 15, 112}, {0, 0, 0}};
  int wrong = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint16_t v = value(x, h - 1 - y);  // image top row = grid top row
      const int k = v == kLethal ? 2 : v == 0 ? 0 : 1;
      if (d.at(x, y) != kColour[k]) ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0);
}

// --- SVG ----------------------------------------------------------------------------------

std::string base64_decode(const std::string& s) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    const std::size_t v = digits.find(c);
    EXPECT_NE(v, std::string::npos) << "not base64: " << c;
    if (v == std::string::npos) return out;
    acc = acc << 6 | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFFu);
    }
  }
  return out;
}

// A passage crossed by two opposite lanes with an intersection in its middle,
// and a second passage with a lane far away from the intersection's grid.
std::shared_ptr<const Map> crossing_map() {
  MapData d;
  d.areas.push_back(test::area(AreaKind::kPassage, "P", test::rect(0, 0, 30, 10)));
  d.areas.push_back(test::area(AreaKind::kIntersection, "X", test::rect(10, 0, 20, 10)));
  d.areas.push_back(test::area(AreaKind::kPassage, "far", test::rect(0, 20, 30, 30)));
  d.lanes.push_back(test::lane("A", {{0, 3}, {30, 3}}));
  d.lanes.push_back(test::lane("B", {{30, 7}, {0, 7}}));
  d.lanes.push_back(test::lane("F", {{2, 25}, {28, 25}}));
  return test::build(test::finish(std::move(d)));
}

TEST(RenderSvg, ImageInMetresLanesAndOutline) {
  const auto map = crossing_map();
  // 24 x 24 cells of 0.5 m from (9, -1): the intersection plus a 1 m margin.
  PotentialMap m = filled(
      24, 24, [](int c, int) -> std::uint16_t { return c == 0 ? kLethal : 0; }, 1);
  const std::string svg = render_layer_svg(*map, m, PotentialLayer::kCombined, SvgOptions{20.0});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("viewBox=\"0 0 12 12\""), std::string::npos) << svg.substr(0, 400);
  EXPECT_NE(svg.find("width=\"240\" height=\"240\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(occurrences(svg, "<svg"), 1u);

  const std::string kUri = "href=\"data:image/png;base64,";
  const std::size_t at = svg.find(kUri);
  ASSERT_NE(at, std::string::npos);
  const std::size_t begin = at + kUri.size();
  const std::string png = base64_decode(svg.substr(begin, svg.find('"', begin) - begin));
  EXPECT_EQ(png, render_layer_png(m, PotentialLayer::kCombined));

  // Lanes A and B cross the grid, F does not; each drawn with an arrow.
  EXPECT_EQ(occurrences(svg, "<polyline"), 2u);
  EXPECT_EQ(occurrences(svg, "</polyline>"), 2u);
  EXPECT_EQ(occurrences(svg, "marker-mid=\"url(#arrow)\""), 2u);
  EXPECT_NE(svg.find("lane A:0"), std::string::npos);
  EXPECT_NE(svg.find("lane B:0"), std::string::npos);
  EXPECT_EQ(svg.find("lane F:0"), std::string::npos);
  // A is clipped to the grid: x 9..21 -> 0..12, y 3 -> 12 - (3 + 1) = 8; B runs back.
  EXPECT_NE(svg.find("points=\"0,8 6,8 12,8\""), std::string::npos);
  EXPECT_NE(svg.find("points=\"12,4 6,4 0,4\""), std::string::npos);
  // The intersection outline (10..20 x 0..10) in drawing coordinates.
  EXPECT_NE(svg.find("d=\"M1,11L11,11L11,1L1,1Z\""), std::string::npos);
}

TEST(RenderSvg, BadScaleIsAUsageError) {
  const auto map = crossing_map();
  PotentialMap m = small();
  EXPECT_THROW(render_layer_svg(*map, m, PotentialLayer::kStatic, SvgOptions{0.0}), UsageError);
}

// --- the command line ---------------------------------------------------------------------

TEST(RenderCli, EveryLayerInEveryFormat) {
  if (!fs::exists(kDemoGarage)) GTEST_SKIP() << "no " << kDemoGarage;
  std::uint32_t png_width = 0, png_height = 0;
  for (const char* layer : {"static", "semantic", "combined"}) {
    for (const char* ext : {"png", "pgm", "svg"}) {
      SCOPED_TRACE(std::string(layer) + "." + ext);
      const std::string file = (scratch() / (std::string(layer) + "." + ext)).string();
      const CliRun r = laneplan("render " + q(kDemoGarage) + " --layer " + layer +
                                " --intersection X-1-1 -o " + q(file));
      ASSERT_EQ(r.code, 0) << describe(r);
      const std::string bytes = slurp(file);
      if (std::string(ext) == "png") {
        const DecodedPng d = decode_png(bytes);
        // X-1-1 is 6 m x 6 m; with the margin the grid is some 8 m a side.
        EXPECT_GT(d.width, 100u);
        EXPECT_LT(d.width, 400u);
        EXPECT_EQ(d.rgb.size(), 3u * d.width * d.height);
        png_width = d.width;
        png_height = d.height;
      } else if (std::string(ext) == "pgm") {
        const std::string header =
            "P5\n" + std::to_string(png_width) + " " + std::to_string(png_height) + "\n255\n";
        EXPECT_EQ(bytes.substr(0, header.size()), header) << "same grid as the PNG";
        EXPECT_EQ(bytes.size(), header.size() + std::size_t{png_width} * png_height);
      } else {
        EXPECT_NE(bytes.find("<svg"), std::string::npos);
        EXPECT_NE(bytes.find("viewBox=\"0 0 "), std::string::npos);
        EXPECT_NE(bytes.find("data:image/png;base64,"), std::string::npos);
        EXPECT_NE(bytes.find("<polyline"), std::string::npos) << "lanes cross the intersection";
        EXPECT_EQ(bytes.substr(bytes.size() - 7), "</svg>\n");
      }
    }
  }
}

// A passage with an intersection in its middle and a pillar between the two
// lanes inside it: unlike the demo garage, whose intersections are clear of
// obstacles, its static layer has lethal cells (the pillar, and the margin
// outside every area).
std::string pillar_map() {
  const fs::path dir = scratch() / "pillar";
  fs::create_directories(dir);
  std::ofstream(dir / "map.yaml") << "laneplan_map: 1\nname: pillar\nsemantic: pillar.geojson\n";
  std::ofstream(dir / "pillar.geojson") << R"({"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {"kind": "passage", "id": "P"},
   "geometry": {"type": "Polygon", "coordinates": [[[0,0],[20,0],[20,10],[0,10],[0,0]]]}},
  {"type": "Feature", "properties": {"kind": "intersection", "id": "X"},
   "geometry": {"type": "Polygon", "coordinates": [[[6,0],[14,0],[14,10],[6,10],[6,0]]]}},
  {"type": "Feature", "properties": {"kind": "obstacle", "id": "pillar"},
   "geometry": {"type": "Polygon",
                "coordinates": [[[9.5,4.5],[10.5,4.5],[10.5,5.5],[9.5,5.5],[9.5,4.5]]]}},
  {"type": "Feature", "properties": {"kind": "lane", "id": "A"},
   "geometry": {"type": "LineString", "coordinates": [[1,3],[19,3]]}},
  {"type": "Feature", "properties": {"kind": "lane", "id": "B"},
   "geometry": {"type": "LineString", "coordinates": [[19,7],[1,7]]}}]}
)";
  return (dir / "map.yaml").string();
}

TEST(RenderCli, CombinedIsTheDarkerOfTheTwoLayers) {
  const std::string map = pillar_map();
  std::string pgm[3];
  const char* layers[3] = {"static", "semantic", "combined"};
  for (int i = 0; i < 3; ++i) {
    const std::string file = (scratch() / (std::string("pillar_") + layers[i] + ".pgm")).string();
    const CliRun r =
        laneplan("render " + q(map) + " --layer " + layers[i] + " --intersection X -o " + q(file));
    ASSERT_EQ(r.code, 0) << describe(r);
    pgm[i] = slurp(file);
  }
  ASSERT_EQ(pgm[0].size(), pgm[1].size());
  ASSERT_EQ(pgm[0].size(), pgm[2].size());
  const std::size_t header = pgm[0].find("255\n") + 4;
  ASSERT_GT(pgm[0].size(), header);
  int lethal = 0, light = 0, wrong = 0;
  for (std::size_t i = header; i < pgm[0].size(); ++i) {
    const auto s = static_cast<unsigned char>(pgm[0][i]);
    const auto p = static_cast<unsigned char>(pgm[1][i]);
    const auto c = static_cast<unsigned char>(pgm[2][i]);
    lethal += s == 0;
    light += p > 200;
    // The combined value is the larger potential, so the darker grey.
    if (c != std::min(s, p)) ++wrong;
    if (s != 0 && s != 255) ++wrong;  // the static layer is lethal or free
  }
  EXPECT_GT(lethal, 0) << "the pillar";
  EXPECT_GT(light, 0) << "along the lanes";
  EXPECT_EQ(wrong, 0);
  EXPECT_TRUE(pgm[0] != pgm[1]) << "static and semantic layers are the same picture";
}

TEST(RenderCli, UnknownIntersectionListsTheValidIds) {
  if (!fs::exists(kDemoGarage)) GTEST_SKIP() << "no " << kDemoGarage;
  const CliRun r = laneplan("render " + q(kDemoGarage) + " --intersection nowhere -o " +
                            q((scratch() / "x.png").string()));
  EXPECT_EQ(r.code, 2) << describe(r);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << describe(r);
  EXPECT_NE(r.err.find("X-1-1"), std::string::npos) << describe(r);
  EXPECT_FALSE(fs::exists(scratch() / "x.png"));
}

TEST(RenderCli, BadArgumentsExitTwo) {
  if (!fs::exists(kDemoGarage)) GTEST_SKIP() << "no " << kDemoGarage;
  const std::string png = q((scratch() / "bad.png").string());
  const std::string map = q(kDemoGarage);
  struct Case {
    std::string args, says;
  };
  const Case cases[] = {
      {"render " + map + " --layer potential --intersection X-1-1 -o " + png, "--layer"},
      {"render " + map + " --intersection X-1-1 -o " + q((scratch() / "x.jpg").string()), ".jpg"},
      {"render " + map + " --intersection X-1-1 -o " + q((scratch() / "noext").string()), "noext"},
      {"render " + map + " --intersection X-1-1", "--output"},
      {"render " + map + " -o " + png, "--intersection"},
      {"render " + map + " --intersection X-1-1 -o " + png + " --scale 0", "--scale"},
      {"render " + map + " --intersection X-1-1 -o /nonexistent-dir/x.png",
       "/nonexistent-dir/x.png"},
      {"render " + q((scratch() / "missing.yaml").string()) + " --intersection X-1-1 -o " + png,
       "missing.yaml"},
  };
  for (const Case& c : cases) {
    const CliRun r = laneplan(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << describe(r);
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << describe(r);
  }
}

TEST(RenderCli, Help) {
  const CliRun r = laneplan("render --help");
  EXPECT_EQ(r.code, 0) << describe(r);
  EXPECT_NE(r.out.find("--layer"), std::string::npos) << describe(r);
  EXPECT_NE(r.out.find("--intersection"), std::string::npos) << describe(r);
  const CliRun all = laneplan("--help");
  EXPECT_NE(all.out.find("render"), std::string::npos) << describe(all);
}

}  // namespace
}  // namespace laneplan

namespace laneplan {
namespace {

// --- the map picture (laneplan plan --png) -------------------------------------------------

TEST(RenderPng, MapPictureShowsThePathFromStartToGoal) {
  auto map =
      Map::build(io::load_map(std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml"));
  const Pose2 s{8.3, 20.0, 0}, g{66.7, 105.0, 0};
  const PlanResult r = Planner(map).plan(s, g);
  ASSERT_TRUE(r.ok()) << r.message;
  PngOptions o;
  o.scale = 2.0;
  const DecodedPng d = decode_png(render_png(*map, &r, o));
  const Bounds2 b = map->bounds();
  EXPECT_EQ(d.width, static_cast<std::uint32_t>(std::ceil((b.max_x - b.min_x) * 2)));
  EXPECT_EQ(d.height, static_cast<std::uint32_t>(std::ceil((b.max_y - b.min_y) * 2)));
  ASSERT_EQ(d.rgb.size(), 3u * d.width * d.height);
  auto pixel = [&](Point2 p) {
    return d.at(static_cast<int>((p.x - b.min_x) * 2), static_cast<int>((b.max_y - p.y) * 2));
  };
  EXPECT_EQ(pixel({s.x, s.y}), (std::vector<std::uint8_t>{44, 160, 44}));  // start: green
  EXPECT_EQ(pixel({g.x, g.y}), (std::vector<std::uint8_t>{148, 0, 211}));  // goal: violet
  // Every path point far from both ends is drawn in the path's red.
  int red = 0, far = 0;
  for (const PathPoint& p : r.path) {
    if (std::hypot(p.x - s.x, p.y - s.y) < 3 || std::hypot(p.x - g.x, p.y - g.y) < 3) continue;
    ++far;
    red += pixel({p.x, p.y}) == std::vector<std::uint8_t>{214, 39, 40};
  }
  EXPECT_EQ(red, far);
  // Without a result: no path colour anywhere.
  const DecodedPng plain = decode_png(render_png(*map, nullptr, o));
  for (std::size_t i = 0; i + 2 < plain.rgb.size(); i += 3)
    ASSERT_FALSE(plain.rgb[i] == 214 && plain.rgb[i + 1] == 39 && plain.rgb[i + 2] == 40) << i;
  o.scale = 0;
  EXPECT_THROW(render_png(*map, &r, o), UsageError);
  o.scale = 101;
  EXPECT_THROW(render_png(*map, &r, o), UsageError);
}

// ci/demo's request: a via-point, a lane closed and a box blocked for the query.
TEST(RenderPng, MapPictureShowsTheQuerysViaPointClosedLaneAndBlock) {
  auto map =
      Map::build(io::load_map(std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml"));
  PlanRequest q;
  q.start = {8.3, 20.0, 0};
  q.goal = {66.7, 105.0, 0};
  q.via = {{30, 60, 0}};
  q.closed_lanes = {"L1-S2-N"};
  q.blocked = {{{10, 40}, {12, 40}, {12, 42}}};
  const PlanResult r = Planner(map).plan(q);
  ASSERT_TRUE(r.ok()) << r.message;
  PngOptions o;
  o.scale = 4.0;
  const DecodedPng d = decode_png(render_png(*map, r, q, o));
  const Bounds2 b = map->bounds();
  auto pixel = [&](Point2 p) {
    return d.at(static_cast<int>((p.x - b.min_x) * 4), static_cast<int>((b.max_y - p.y) * 4));
  };
  EXPECT_EQ(pixel({30, 60}), (std::vector<std::uint8_t>{255, 143, 0}));        // via: orange
  EXPECT_EQ(pixel({11.6, 40.6}), (std::vector<std::uint8_t>{214, 120, 120}));  // inside the block
  const Lane& closed = map->lane(map->lanes_of("L1-S2-N").front());
  const Point2 mid{0.5 * (closed.start.x + closed.end.x), 0.5 * (closed.start.y + closed.end.y)};
  EXPECT_EQ(pixel(mid), (std::vector<std::uint8_t>{128, 128, 128}));  // closed: grey
  // The plain picture has none of the three.
  const DecodedPng plain = decode_png(render_png(*map, &r, o));
  EXPECT_NE(plain.at(static_cast<int>((30 - b.min_x) * 4), static_cast<int>((b.max_y - 60) * 4)),
            (std::vector<std::uint8_t>{255, 143, 0}));
}

}  // namespace
}  // namespace laneplan
