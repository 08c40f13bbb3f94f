// Occupancy maps in the ROS map_server format: a YAML file (image, resolution,
// origin, negate, thresholds, mode) and an 8-bit PGM image, interpreted exactly as
// nav2_map_server's loadMapFromFile does.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>

#include "laneplan/error.hpp"
#include "laneplan/io.hpp"

namespace laneplan::io {

namespace {

// 2^28 cells is an 819 m x 819 m map at 5 cm (256 MB as int8): anything bigger is a
// corrupt header, not a map, and must not reach the allocator.
constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 28;
// Header numbers beyond this cannot be a valid width, height or maxval; stopping
// early keeps the parser free of overflow.
constexpr std::uint64_t kMaxHeaderNumber = 1'000'000'000;
constexpr double kMaxCoordinate = 1e6;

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
                " is absurd (more than 2^28 cells)");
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

// --- map_server YAML ----------------------------------------------------------------

[[noreturn]] void yaml_fail(const std::string& file, const YAML::Node& node,
                            const std::string& message) {
  const YAML::Mark mark = node.Mark();
  const std::string where = mark.line < 0 ? "" : "line " + std::to_string(mark.line + 1) + ": ";
  throw MapError(file, -1, "", where + message);
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return "\"" + node.Scalar() + "\"";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

double yaml_number(const YAML::Node& node, const std::string& key, const std::string& file) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    yaml_fail(file, node, key + " must be a finite number, got " + scalar_text(node));
  }
  return value;
}

void read_origin(const YAML::Node& node, OccupancyYaml& out, const std::string& file) {
  if (!node.IsSequence() || node.size() != 3) {
    yaml_fail(file, node, "origin must be a list [x, y, yaw], got " + scalar_text(node));
  }
  out.origin_x = yaml_number(node[0], "origin x", file);
  out.origin_y = yaml_number(node[1], "origin y", file);
  out.origin_yaw = yaml_number(node[2], "origin yaw", file);
  if (std::abs(out.origin_x) > kMaxCoordinate || std::abs(out.origin_y) > kMaxCoordinate) {
    yaml_fail(
        file, node,
        "origin [" + node[0].Scalar() + ", " + node[1].Scalar() + "] is absurd (|c| > 1e6 m)");
  }
  // A rotated grid would need every consumer to rotate cells; no map we know uses it.
  if (out.origin_yaw != 0.0) {
    yaml_fail(file, node[2], "origin yaw " + node[2].Scalar() + " is not supported, only 0");
  }
}

bool read_negate(const YAML::Node& node, const std::string& file) {
  // map_server reads negate as an int first and as a bool second.
  int number = 0;
  bool flag = false;
  if (node.IsScalar() && YAML::convert<int>::decode(node, number) && (number == 0 || number == 1)) {
    return number == 1;
  }
  if (node.IsScalar() && YAML::convert<bool>::decode(node, flag)) return flag;
  yaml_fail(file, node, "negate must be 0, 1, true or false, got " + scalar_text(node));
}

OccupancyYaml::Mode read_mode(const YAML::Node& node, const std::string& file) {
  const std::string mode = node.IsScalar() ? node.Scalar() : "";
  if (mode == "trinary") return OccupancyYaml::Mode::kTrinary;
  if (mode == "scale") return OccupancyYaml::Mode::kScale;
  if (mode == "raw") return OccupancyYaml::Mode::kRaw;
  yaml_fail(file, node, "mode must be trinary, scale or raw, got " + scalar_text(node));
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Shared by the YAML parser and occupancy_from_image, which may get a struct built
// in code: scale mode divides by (occupied_thresh - free_thresh).
void check_values(const OccupancyYaml& yaml, const std::string& file) {
  const auto fail = [&](const std::string& message) { throw MapError(file, -1, "", message); };
  if (!(yaml.resolution > 0.0) || !std::isfinite(yaml.resolution)) {
    fail("resolution " + number_text(yaml.resolution) + " must be a positive number (m/cell)");
  }
  for (const auto& [key, value] :
       {std::pair{"occupied_thresh", yaml.occupied_thresh}, {"free_thresh", yaml.free_thresh}}) {
    if (!(value >= 0.0 && value <= 1.0)) {
      fail(std::string(key) + " " + number_text(value) + " is out of range [0, 1]");
    }
  }
  if (!(yaml.free_thresh < yaml.occupied_thresh)) {
    fail("free_thresh " + number_text(yaml.free_thresh) + " must be smaller than occupied_thresh " +
         number_text(yaml.occupied_thresh));
  }
  if (!(std::abs(yaml.origin_x) <= kMaxCoordinate && std::abs(yaml.origin_y) <= kMaxCoordinate)) {
    fail("origin [" + number_text(yaml.origin_x) + ", " + number_text(yaml.origin_y) +
         "] is absurd (|c| > 1e6 m)");
  }
  if (yaml.origin_yaw != 0.0) {
    fail("origin yaw " + number_text(yaml.origin_yaw) + " is not supported, only 0");
  }
}

void read_yaml_fields(const YAML::Node& root, OccupancyYaml& out, const std::string& file) {
  if (!root.IsMap()) {
    yaml_fail(file, root, "a map_server YAML must be a mapping (image, resolution, origin, ...)");
  }
  const auto required = [&](const char* key) {
    const YAML::Node node = root[key];
    if (!node.IsDefined()) throw MapError(file, -1, "", std::string("missing required key ") + key);
    return node;
  };
  const YAML::Node image = required("image");
  if (!image.IsScalar() || image.Scalar().empty()) {
    yaml_fail(file, image, "image must name the image file, got " + scalar_text(image));
  }
  out.image = image.Scalar();
  const YAML::Node resolution = required("resolution");
  out.resolution = yaml_number(resolution, "resolution", file);
  if (out.resolution <= 0.0) {
    yaml_fail(file, resolution, "resolution " + resolution.Scalar() + " must be positive (m/cell)");
  }
  read_origin(required("origin"), out, file);
  if (const YAML::Node n = root["negate"]) out.negate = read_negate(n, file);
  if (const YAML::Node n = root["occupied_thresh"]) {
    out.occupied_thresh = yaml_number(n, "occupied_thresh", file);
  }
  if (const YAML::Node n = root["free_thresh"]) {
    out.free_thresh = yaml_number(n, "free_thresh", file);
  }
  if (const YAML::Node n = root["mode"]) out.mode = read_mode(n, file);
  check_values(out, file);
}

// --- interpretation ------------------------------------------------------------------

// One pixel value as map_server reads it (nav2_map_server map_io.cpp).
std::int8_t interpret(int value, int maxval, const OccupancyYaml& yaml) {
  const double shade = static_cast<double>(value) / maxval;  // 0 black .. 1 white
  const double occ = yaml.negate ? shade : 1.0 - shade;
  switch (yaml.mode) {
    case OccupancyYaml::Mode::kTrinary:
      if (yaml.occupied_thresh < occ) return 100;
      if (occ < yaml.free_thresh) return 0;
      return -1;
    case OccupancyYaml::Mode::kScale:
      if (yaml.occupied_thresh < occ) return 100;
      if (occ < yaml.free_thresh) return 0;
      return static_cast<std::int8_t>(
          std::rint((occ - yaml.free_thresh) / (yaml.occupied_thresh - yaml.free_thresh) * 100.0));
    case OccupancyYaml::Mode::kRaw: {
      // Raw ignores negate: the grey value (on a 0..255 scale) is the cell value.
      const double percent = std::round(shade * 255.0);
      return percent >= 0.0 && percent <= 100.0 ? static_cast<std::int8_t>(percent) : -1;
    }
  }
  return -1;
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

OccupancyYaml parse_occupancy_yaml(std::string_view text, const std::string& file) {
  OccupancyYaml out;
  try {
    read_yaml_fields(YAML::Load(std::string(text)), out, file);
  } catch (const YAML::Exception& e) {
    throw MapError(file, -1, "",
                   "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
                       std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  return out;
}

OccupancyData occupancy_from_image(const PgmImage& image, const OccupancyYaml& yaml,
                                   const std::string& yaml_file) {
  check_values(yaml, yaml_file);
  const std::size_t cells = static_cast<std::size_t>(image.width) * image.height;
  if (image.width <= 0 || image.height <= 0 || image.maxval < 1 || image.maxval > 255 ||
      image.pixels.size() != cells) {
    throw MapError(yaml_file, -1, "",
                   "image " + yaml.image + " is not a valid 8-bit image (size " +
                       std::to_string(image.width) + " x " + std::to_string(image.height) +
                       ", maxval " + std::to_string(image.maxval) + ")");
  }
  // Every pixel with the same value maps to the same cell value.
  std::int8_t table[256];
  for (int v = 0; v < 256; ++v) table[v] = interpret(v, image.maxval, yaml);

  OccupancyData out;
  out.file = yaml_file;
  out.image_file = yaml.image;
  out.width = image.width;
  out.height = image.height;
  out.resolution = yaml.resolution;
  out.origin = {yaml.origin_x, yaml.origin_y};
  out.cells.resize(cells);
  const auto w = static_cast<std::size_t>(image.width);
  for (std::size_t row = 0; row < static_cast<std::size_t>(image.height); ++row) {
    // Image line 0 is the top of the map; grid row 0 is the bottom.
    const std::uint8_t* src = image.pixels.data() + (image.height - 1 - row) * w;
    std::int8_t* dst = out.cells.data() + row * w;
    for (std::size_t col = 0; col < w; ++col) dst[col] = table[src[col]];
  }
  return out;
}

OccupancyData load_occupancy(const std::string& yaml_path) {
  const OccupancyYaml yaml = parse_occupancy_yaml(read_file(yaml_path), yaml_path);
  // Like map_server: a relative image path is relative to the YAML's folder.
  const std::string image_path =
      (std::filesystem::path(yaml_path).parent_path() / yaml.image).string();
  const PgmImage image = parse_pgm(read_file(image_path), image_path);
  OccupancyData out = occupancy_from_image(image, yaml, yaml_path);
  out.image_file = image_path;
  return out;
}

}  // namespace laneplan::io
