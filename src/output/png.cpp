// A PNG encoder written by hand, with zlib "stored" (uncompressed) deflate
// blocks: the pictures are debugging aids of a few hundred pixels a side, so
// compression would save little, and it keeps zlib/libpng out of the
// dependencies of a library meant for small ARM boards.
#include "output/png.hpp"

#include <algorithm>
#include <array>

namespace laneplan::detail {

namespace {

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

/// Signature and IHDR of an 8-bit image of the given colour type.
std::string png_header(int width, int height, char colour_type) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32_be(ihdr, static_cast<std::uint32_t>(width));
  put_u32_be(ihdr, static_cast<std::uint32_t>(height));
  ihdr += static_cast<char>(8);  // bit depth
  ihdr += colour_type;           // 2: RGB, 3: palette
  ihdr += static_cast<char>(0);  // compression: deflate
  ihdr += static_cast<char>(0);  // filter method 0
  ihdr += static_cast<char>(0);  // no interlace
  put_chunk(png, "IHDR", ihdr);
  return png;
}

}  // namespace

std::string encode_png_rgb(int width, int height, const std::string& rows) {
  std::string png = png_header(width, height, 2);
  put_chunk(png, "IDAT", zlib_stored(rows));
  put_chunk(png, "IEND", "");
  return png;
}

std::string encode_png_indexed(int width, int height, const std::vector<Rgb>& palette,
                               const std::string& rows) {
  std::string png = png_header(width, height, 3);
  std::string plte;
  for (const Rgb& c : palette) {
    plte += static_cast<char>(c.r);
    plte += static_cast<char>(c.g);
    plte += static_cast<char>(c.b);
  }
  put_chunk(png, "PLTE", plte);
  put_chunk(png, "IDAT", zlib_stored(rows));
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

}  // namespace laneplan::detail
