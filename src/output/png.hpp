// PNG files, 8 bits a sample, uncompressed (png.cpp), and base64 for embedding
// them in SVG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace laneplan::detail {

struct Rgb {
  std::uint8_t r, g, b;
};

/// RGB: `rows` holds height rows of 1 filter byte (0) + 3 width bytes, top row first.
std::string encode_png_rgb(int width, int height, const std::string& rows);

/// Palette (at most 256 colours): `rows` holds height rows of 1 filter byte (0) +
/// width palette indices, top row first.
std::string encode_png_indexed(int width, int height, const std::vector<Rgb>& palette,
                               const std::string& rows);

std::string base64(const std::string& data);

}  // namespace laneplan::detail
