// A PNG picture of a map and a planned path (the README's picture, `laneplan plan
// --png`): areas by kind, the static layer's obstacles, lanes, and the path.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "laneplan/error.hpp"
#include "laneplan/picture.hpp"
#include "output/png.hpp"

namespace laneplan {
namespace {

enum Colour : std::uint8_t {
  kBackground,
  kPassage,
  kIntersection,
  kParking,
  kInflated,
  kObstacle,
  kLane,
  kPath,
  kStart,
  kGoal,
  kVia,
  kBlocked,
  kClosed,
};

const std::vector<detail::Rgb> kPalette = {
    {255, 255, 255},  // background
    {232, 232, 232},  // passage
    {204, 224, 245},  // intersection
    {226, 239, 214},  // parking
    {176, 176, 176},  // inflated
    {48, 48, 48},     // obstacle
    {31, 95, 168},    // lane
    {214, 39, 40},    // path
    {44, 160, 44},    // start
    {148, 0, 211},    // goal
    {255, 143, 0},    // via-point
    {214, 120, 120},  // blocked area of the query
    {128, 128, 128},  // lane closed by the query
};

// 64 M pixels: far past a useful picture, and inside PNG's 32-bit sizes.
constexpr double kMaxPixels = 64.0 * 1024 * 1024;

/// The picture's pixels and how map coordinates land on them (north up).
struct Canvas {
  Bounds2 b;
  double scale = 4.0;
  int width = 0, height = 0;
  std::vector<std::uint8_t> px;

  Point2 centre(int c, int r) const {
    return {b.min_x + (c + 0.5) / scale, b.max_y - (r + 0.5) / scale};
  }
  void dot(Point2 p, double radius_px, std::uint8_t colour) {
    const double cx = (p.x - b.min_x) * scale, cy = (b.max_y - p.y) * scale;
    const int r0 = static_cast<int>(std::floor(cy - radius_px));
    const int c0 = static_cast<int>(std::floor(cx - radius_px));
    for (int r = std::max(0, r0); r <= std::min(height - 1, r0 + 2 * int(radius_px) + 1); ++r)
      for (int c = std::max(0, c0); c <= std::min(width - 1, c0 + 2 * int(radius_px) + 1); ++c)
        if (std::hypot(c + 0.5 - cx, r + 0.5 - cy) <= radius_px + 0.5)
          px[static_cast<std::size_t>(r) * width + c] = colour;
  }
  void line(Point2 a, Point2 q, double radius_px, std::uint8_t colour) {
    const double len_px = std::hypot(q.x - a.x, q.y - a.y) * scale;
    const int steps = std::max(1, static_cast<int>(std::ceil(len_px * 2)));
    for (int s = 0; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      dot({a.x + f * (q.x - a.x), a.y + f * (q.y - a.y)}, radius_px, colour);
    }
  }
};

std::uint8_t ground(const Map& map, Point2 p) {
  const StaticCell cell = map.static_cell(p);
  if (cell == StaticCell::kObstacle) return map.locate(p) ? kObstacle : kBackground;
  if (cell == StaticCell::kInflated) return kInflated;
  const auto area = map.locate(p);
  if (!area) return kPassage;  // free space outside every area counts as passage
  switch (area->kind) {
    case AreaKind::kIntersection:
      return kIntersection;
    case AreaKind::kParking:
      return kParking;
    default:
      return kPassage;
  }
}

/// The canvas with the map drawn (areas, static layer, lanes): what every picture
/// starts from.
Canvas draw_map(const Map& map, const PngOptions& options) {
  if (!(options.scale > 0 && options.scale <= 100))
    throw UsageError("render_png: scale = " + std::to_string(options.scale) +
                     " is out of range (0, 100] pixels per metre");
  if (options.region && !(options.region->max_x > options.region->min_x &&
                          options.region->max_y > options.region->min_y))
    throw UsageError("render_png: the region to draw is empty");
  Canvas cv;
  cv.b = options.region ? *options.region : map.bounds();
  if (cv.b.empty()) cv.b = Bounds2{0, 0, 1, 1};
  cv.scale = options.scale;
  const double w = std::ceil((cv.b.max_x - cv.b.min_x) * cv.scale);
  const double h = std::ceil((cv.b.max_y - cv.b.min_y) * cv.scale);
  if (w * h > kMaxPixels)
    throw UsageError("render_png: the picture would have " + std::to_string(w * h) +
                     " pixels; choose a smaller scale");
  cv.width = std::max(1, static_cast<int>(w));
  cv.height = std::max(1, static_cast<int>(h));
  cv.px.assign(static_cast<std::size_t>(cv.width) * cv.height, kBackground);
  for (int r = 0; r < cv.height; ++r)
    for (int c = 0; c < cv.width; ++c)
      cv.px[static_cast<std::size_t>(r) * cv.width + c] = ground(map, cv.centre(c, r));
  for (const Lane& l : map.lanes()) cv.line(l.start, l.end, 0.0, kLane);
  return cv;
}

void draw_path(const PlanResult& result, Canvas& cv) {
  if (!result.ok() || result.path.empty()) return;
  for (std::size_t i = 1; i < result.path.size(); ++i) {
    const PathPoint& a = result.path[i - 1];
    const PathPoint& q = result.path[i];
    cv.line({a.x, a.y}, {q.x, q.y}, 1.0, kPath);
  }
  cv.dot({result.path.front().x, result.path.front().y}, 3.0, kStart);
  cv.dot({result.path.back().x, result.path.back().y}, 3.0, kGoal);
}

/// The query's blocked areas (pixels whose centre is inside) and closed lanes.
void draw_request(const Map& map, const PlanRequest& request, Canvas& cv) {
  for (const Ring& ring : request.blocked) {
    Bounds2 box;
    for (const Point2& p : ring) box.extend(p);
    const int c0 = std::max(0, static_cast<int>(std::floor((box.min_x - cv.b.min_x) * cv.scale)));
    const int c1 = std::min(cv.width - 1, static_cast<int>((box.max_x - cv.b.min_x) * cv.scale));
    const int r0 = std::max(0, static_cast<int>(std::floor((cv.b.max_y - box.max_y) * cv.scale)));
    const int r1 = std::min(cv.height - 1, static_cast<int>((cv.b.max_y - box.min_y) * cv.scale));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (detail::inside(ring, cv.centre(c, r)))
          cv.px[static_cast<std::size_t>(r) * cv.width + c] = kBlocked;
  }
  for (const std::string& id : request.closed_lanes)
    for (const LaneIndex i : map.lanes_of(id))
      cv.line(map.lane(i).start, map.lane(i).end, 1.0, kClosed);
}

std::string encode(const Canvas& cv) {
  std::string rows;
  rows.reserve((1 + static_cast<std::size_t>(cv.width)) * cv.height);
  for (int r = 0; r < cv.height; ++r) {
    rows += '\0';  // filter type None
    rows.append(
        reinterpret_cast<const char*>(cv.px.data()) + static_cast<std::size_t>(r) * cv.width,
        static_cast<std::size_t>(cv.width));
  }
  return detail::encode_png_indexed(cv.width, cv.height, kPalette, rows);
}

}  // namespace

std::string render_png(const Map& map, const PlanResult* result, const PngOptions& options) {
  Canvas cv = draw_map(map, options);
  if (result) draw_path(*result, cv);
  return encode(cv);
}

std::string render_png(const Map& map, const PlanResult& result, const PlanRequest& request,
                       const PngOptions& options) {
  Canvas cv = draw_map(map, options);
  draw_request(map, request, cv);
  draw_path(result, cv);
  for (const Pose2& v : request.via) cv.dot({v.x, v.y}, 3.0, kVia);  // over the path
  return encode(cv);
}

}  // namespace laneplan
