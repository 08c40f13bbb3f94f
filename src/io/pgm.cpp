// PGM images (P5 binary and P2 plain, maxval <= 255), as the occupancy image of a
// map_server map. Headers are checked before anything is allocated.
#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>

#include "io/limits.hpp"
#include "io/parts.hpp"
#include "laneplan/error.hpp"

namespace laneplan::io {

namespace {

// Anything bigger is a corrupt header, not a map, and must not reach the allocator
// (io/limits.hpp).
constexpr std::uint64_t kMaxCells = limits::kMaxRasterCells;
// Header numbers beyond this cannot be a valid width, height or maxval; stopping
// early keeps the parser free of overflow.
constexpr std::uint64_t kMaxHeaderNumber = 1'000'000'000;

// --- PGM --------------------------------------------------------------------------

bool is_pnm_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string byte_text(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string("'") + c + "'";
  std::ostringstream out;
  out << "byte 0x" << std::hex << static_cast<int>(u);
  return out.str();
}

// A cursor over the bytes of a netpbm file. Header and plain-raster tokens are
// separated by whitespace; "#" starts a comment that runs to the end of the line
// and, as in libnetpbm, counts as whitespace.
class PgmReader {
 public:
  PgmReader(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw MapError(file_, -1, "", message);
  }

  bool at_end() const { return pos_ >= bytes_.size(); }
  void advance(std::size_t n) { pos_ = std::min(bytes_.size(), pos_ + n); }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::string_view rest() const { return bytes_.substr(pos_); }

  void skip_space_and_comments() {
    while (!at_end()) {
      if (is_pnm_space(bytes_[pos_])) {
        ++pos_;
      } else if (bytes_[pos_] == '#') {
        while (!at_end() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else {
        return;
      }
    }
  }

  // A decimal number that must end at whitespace, a comment or the end of data.
  std::uint64_t read_number(const std::string& what) {
    skip_space_and_comments();
    if (at_end()) fail("truncated header: " + what + " is missing");
    if (!is_digit(bytes_[pos_])) {
      fail(what + " must be a decimal number, found " + byte_text(bytes_[pos_]));
    }
    std::uint64_t value = 0;
    while (!at_end() && is_digit(bytes_[pos_])) {
      value = value * 10 + static_cast<std::uint64_t>(bytes_[pos_] - '0');
      if (value > kMaxHeaderNumber) fail(what + " is absurdly large");
      ++pos_;
    }
    if (!at_end() && !is_pnm_space(bytes_[pos_]) && bytes_[pos_] != '#') {
      fail(what + " is followed by " + byte_text(bytes_[pos_]) + " instead of whitespace");
    }
    return value;
  }

  // The single whitespace character (or comment line) between maxval and a binary
  // raster: everything after it is pixel data, even bytes that look like spaces.
  void skip_raster_delimiter() {
    if (at_end()) fail("truncated header: no pixel data after maxval");
    if (bytes_[pos_] == '#') {
      while (!at_end() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      if (at_end()) fail("truncated header: comment after maxval runs to the end of the file");
    }
    ++pos_;
  }

 private:
  std::string_view bytes_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

const char* netpbm_format_name(char kind) {
  if (kind == '1' || kind == '4') return "PBM bitmap";
  if (kind == '3' || kind == '6') return "PPM colour";
  return "PAM";
}

char read_magic(std::string_view bytes, const PgmReader& reader) {
  if (bytes.size() >= 4 && bytes.substr(0, 4) == "\x89PNG") {
    reader.fail("PNG images are not supported; convert the image to PGM (P5 or P2)");
  }
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] < '1' || bytes[1] > '7')) {
    reader.fail("not a PGM image: it must start with P5 (binary) or P2 (ASCII)");
  }
  const char kind = bytes[1];
  if (kind != '5' && kind != '2') {
    reader.fail(std::string("P") + kind + " (" + netpbm_format_name(kind) +
                ") images are not supported; only greyscale PGM P5 or P2");
  }
  if (bytes.size() > 2 && !is_pnm_space(bytes[2]) && bytes[2] != '#') {
    reader.fail("not a PGM image: the magic number P" + std::string(1, kind) +
                " must be followed by whitespace");
  }
  return kind;
}

void check_header(std::uint64_t width, std::uint64_t height, std::uint64_t maxval,
                  const PgmReader& reader) {
  if (width == 0 || height == 0) {
    reader.fail("image size " + std::to_string(width) + " x " + std::to_string(height) +
                " is empty");
  }
  if (width * height > kMaxCells) {
    reader.fail("image size " + std::to_string(width) + " x " + std::to_string(height) +
                " is absurd: " + std::to_string(width * height) + " cells, above the limit of " +
                limits::power_text(kMaxCells) + " cells (" +
                limits::bytes_text(limits::kMaxAllocationBytes) + " at " +
                std::to_string(limits::kBytesPerCell) + " bytes a cell)");
  }
  if (maxval == 0) reader.fail("maxval 0 is invalid; it must be 1..255");
  if (maxval > 65535) {
    reader.fail("maxval " + std::to_string(maxval) + " is invalid; it must be 1..255");
  }
  if (maxval > 255) {
    reader.fail("16-bit PGM (maxval " + std::to_string(maxval) +
                ") is not supported; only 8-bit images (maxval <= 255)");
  }
}

void check_raster_size(char kind, std::uint64_t width, std::uint64_t height,
                       const PgmReader& reader) {
  const std::uint64_t cells = width * height;
  const std::uint64_t available = reader.remaining();
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (kind == '5' && available < cells) {
    reader.fail("truncated pixel data: expected " + std::to_string(cells) + " bytes for " + size +
                ", found " + std::to_string(available));
  }
  // A plain value takes at least one digit and one separator (but the last).
  if (kind == '2' && available + 1 < 2 * cells) {
    reader.fail("truncated pixel data: " + std::to_string(cells) + " values for " + size +
                " need at least " + std::to_string(2 * cells - 1) + " bytes, found " +
                std::to_string(available));
  }
}

std::string pixel_position(std::size_t index, int width) {
  return "column " + std::to_string(index % width) + ", row " + std::to_string(index / width);
}

void read_binary_raster(PgmReader& reader, PgmImage& image) {
  const std::size_t cells = image.pixels.size();
  const std::size_t available = reader.remaining();  // >= cells: see check_raster_size
  const std::string_view raster = reader.rest();
  // Writers often end the file with a newline; anything else after the raster is
  // a size mismatch.
  const std::string_view tail = raster.substr(cells);
  if (tail.find_first_not_of(" \t\r\n") != std::string_view::npos) {
    reader.fail(std::to_string(available - cells) + " bytes of extra data after the " +
                std::to_string(cells) + " bytes of pixel data");
  }
  for (std::size_t i = 0; i < cells; ++i) {
    const auto value = static_cast<std::uint8_t>(raster[i]);
    if (value > image.maxval) {
      reader.fail("pixel value " + std::to_string(value) + " at " + pixel_position(i, image.width) +
                  " is above maxval " + std::to_string(image.maxval));
    }
    image.pixels[i] = value;
  }
}

void read_plain_raster(PgmReader& reader, PgmImage& image) {
  const std::size_t cells = image.pixels.size();
  for (std::size_t i = 0; i < cells; ++i) {
    reader.skip_space_and_comments();
    if (reader.at_end()) {
      reader.fail("truncated pixel data: found " + std::to_string(i) + " of " +
                  std::to_string(cells) + " values");
    }
    const std::uint64_t value =
        reader.read_number("pixel value at " + pixel_position(i, image.width));
    if (value > static_cast<std::uint64_t>(image.maxval)) {
      reader.fail("pixel value " + std::to_string(value) + " at " + pixel_position(i, image.width) +
                  " is above maxval " + std::to_string(image.maxval));
    }
    image.pixels[i] = static_cast<std::uint8_t>(value);
  }
  reader.skip_space_and_comments();
  if (!reader.at_end()) {
    reader.fail("extra data after the " + std::to_string(cells) + " pixel values");
  }
}

}  // namespace

PgmImage parse_pgm(std::string_view bytes, const std::string& file) {
  PgmReader reader(bytes, file);
  const char kind = read_magic(bytes, reader);
  reader.advance(2);
  const std::uint64_t width = reader.read_number("width");
  const std::uint64_t height = reader.read_number("height");
  const std::uint64_t maxval = reader.read_number("maxval");
  check_header(width, height, maxval, reader);
  PgmImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.maxval = static_cast<int>(maxval);
  if (kind == '5') reader.skip_raster_delimiter();
  // Refuse a truncated raster before allocating for the size its header claims.
  check_raster_size(kind, width, height, reader);
  image.pixels.assign(width * height, 0);
  if (kind == '5') {
    read_binary_raster(reader, image);
  } else {
    read_plain_raster(reader, image);
  }
  return image;
}

}  // namespace laneplan::io
