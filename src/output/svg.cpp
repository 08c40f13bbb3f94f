// SVG drawing of a map and a planned path, in the spirit of the paper's Fig. 3
// and Fig. 6: areas coloured by kind, the static layer's obstacles, lanes with
// direction arrows, the path with its cuts, and a title with the result.
//
// The drawing works in metres: the viewBox is the map (plus a margin and a
// header band) and width/height are that times SvgOptions::scale. Coordinates
// are flipped here (map y up, SVG y down) rather than with a transform, so that
// text stays upright.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "laneplan/error.hpp"
#include "laneplan/picture.hpp"
#include "output/svg_text.hpp"

namespace laneplan {
namespace {

// Colours. Passages take a light tone of the paper's chocolate so that the
// chocolate lanes on top of them stay readable.
constexpr const char* kPassageFill = "#F5D9BF";
constexpr const char* kIntersectionFill = "#9400D3";
constexpr const char* kParkingFill = "#90EE90";
constexpr const char* kObstacleFill = "#4A4A4A";
constexpr const char* kStaticObstacleFill = "#2F2F2F";
constexpr const char* kInflatedFill = "#BDBDBD";
constexpr const char* kLaneColour = "#D2691E";
constexpr const char* kClosedLaneColour = "#808080";
constexpr const char* kBlockedLaneColour = "#D00000";
constexpr const char* kPathColour = "#1565C0";
constexpr const char* kCutColour = "#FF8F00";
constexpr const char* kStartColour = "#2E7D32";
constexpr const char* kGoalColour = "#C62828";
constexpr const char* kViaColour = "#FF8F00";
constexpr const char* kBlockFill = "#D00000";

// Sizes in pixels; divided by the scale they become metres in the drawing, so
// text and the header look the same whatever the size of the map.
constexpr double kHeaderPx = 48.0;
constexpr double kTitleFontPx = 15.0;
constexpr double kLegendFontPx = 12.0;
constexpr double kMinWidthPx = 720.0;

using detail::svg_number;

using detail::xml_escape;

/// Map frame -> drawing frame (metres, y down).
struct Frame {
  Bounds2 bounds;
  double margin = 1.0;
  double header = 0.0;  ///< metres above the map for the title and legend
  double width = 0.0;   ///< viewBox size, metres
  double height = 0.0;

  double x(double mx) const { return mx - bounds.min_x + margin; }
  double y(double my) const { return header + margin + (bounds.max_y - my); }
  std::string pt(double mx, double my) const { return svg_number(x(mx)) + "," + svg_number(y(my)); }
};

Frame make_frame(const Map& map, double scale) {
  Frame f;
  f.bounds = map.bounds();
  if (f.bounds.empty()) f.bounds = Bounds2{0.0, 0.0, 1.0, 1.0};
  const double w = f.bounds.max_x - f.bounds.min_x;
  const double h = f.bounds.max_y - f.bounds.min_y;
  f.margin = std::max(1.0, 0.01 * std::max(w, h));
  f.header = kHeaderPx / scale;
  f.width = std::max(w + 2.0 * f.margin, kMinWidthPx / scale);
  f.height = h + 2.0 * f.margin + f.header;
  return f;
}

void append_ring(const Frame& f, const Ring& ring, std::string& d) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    d += i == 0 ? 'M' : 'L';
    d += f.pt(ring[i].x, ring[i].y);
  }
  if (!ring.empty()) d += 'Z';
}

const char* area_fill(AreaKind kind) {
  switch (kind) {
    case AreaKind::kPassage:
      return kPassageFill;
    case AreaKind::kIntersection:
      return kIntersectionFill;
    case AreaKind::kParking:
      return kParkingFill;
    case AreaKind::kObstacle:
      return kObstacleFill;
  }
  return kPassageFill;
}

// One <path> a feature; holes cut out by the even-odd rule over all its rings.
void draw_areas_of_kind(const Frame& f, const Map& map, AreaKind kind, const char* extra,
                        std::string& out) {
  out += "<g id=\"" + std::string(to_string(kind)) + "\" fill=\"" + area_fill(kind) +
         "\" fill-rule=\"evenodd\" " + extra + ">\n";
  for (const AreaData& area : map.data().areas) {
    if (area.kind != kind) continue;
    std::string d;
    for (const PolygonData& polygon : area.polygons) {
      append_ring(f, polygon.outer, d);
      for (const Ring& hole : polygon.holes) append_ring(f, hole, d);
    }
    if (d.empty()) continue;
    out += "<path d=\"" + d + "\"><title>" +
           xml_escape(std::string(to_string(kind)) + " " +
                      describe_feature(area.feature_index, area.id)) +
           "</title></path>\n";
  }
  out += "</g>\n";
}

/// A rectangle of grid cells: columns [c0, c1), rows [r0, r1).
struct CellRect {
  int c0, c1, r0, r1;
};

// Runs of `value` along each row, stacked with identical runs of the rows
// above into one rectangle: walls and pillars become a handful of rectangles
// instead of thousands of cells, which keeps the garage's SVG small.
std::vector<CellRect> merge_cells(const GridView& grid, StaticCell value) {
  std::vector<CellRect> done, open, next;
  const int width = grid.frame().width;
  for (int row = 0; row < grid.frame().height; ++row) {
    next.clear();
    std::size_t k = 0;  // walks `open`, sorted by c0 like the runs of this row
    int col = 0;
    while (col < width) {
      if (grid.at(col, row) != value) {
        ++col;
        continue;
      }
      const int c0 = col;
      while (col < width && grid.at(col, row) == value) ++col;
      while (k < open.size() && open[k].c0 < c0) done.push_back(open[k++]);
      if (k < open.size() && open[k].c0 == c0 && open[k].c1 == col) {
        next.push_back(open[k++]);
        next.back().r1 = row + 1;
      } else {
        next.push_back({c0, col, row, row + 1});
      }
    }
    while (k < open.size()) done.push_back(open[k++]);
    open.swap(next);
  }
  done.insert(done.end(), open.begin(), open.end());
  return done;
}

void draw_cells(const Frame& f, const GridView& grid, StaticCell value, const char* id,
                const char* fill, const char* extra, std::string& out) {
  const GridFrame& g = grid.frame();
  if (g.cell_count() == 0) return;  // no cells (a default view has no tiles either)
  const std::vector<CellRect> rects = merge_cells(grid, value);
  if (rects.empty()) return;
  std::string d;
  d.reserve(rects.size() * 40);
  const double res = g.resolution;
  for (const CellRect& r : rects) {
    const double x0 = g.origin.x + r.c0 * res;
    const double y1 = g.origin.y + r.r1 * res;  // top edge in the map frame
    const double w = (r.c1 - r.c0) * res;
    d += 'M' + f.pt(x0, y1) + 'h' + svg_number(w) + 'v' + svg_number((r.r1 - r.r0) * res) + 'h' +
         svg_number(-w) + 'z';
  }
  out += std::string("<path id=\"") + id + "\" fill=\"" + fill + "\" " + extra + " d=\"" + d +
         "\"/>\n";
}

std::string arrow_marker(const char* id, const char* colour) {
  // markerUnits=strokeWidth: the arrow scales with the lane's stroke width.
  return std::string("<marker id=\"") + id +
         "\" viewBox=\"0 0 10 10\" refX=\"5\" refY=\"5\" markerWidth=\"5\" markerHeight=\"5\" "
         "orient=\"auto\" markerUnits=\"strokeWidth\"><path d=\"M0,1L10,5L0,9z\" fill=\"" +
         colour + "\"/></marker>\n";
}

// A lane as a three-point polyline so that marker-mid puts one arrow in its
// middle, pointing along its direction of travel.
std::string lane_polyline(const Frame& f, const Lane& lane, const char* colour, const char* marker,
                          const std::string& dash, const char* title) {
  const double mx = 0.5 * (lane.start.x + lane.end.x);
  const double my = 0.5 * (lane.start.y + lane.end.y);
  return "<polyline points=\"" + f.pt(lane.start.x, lane.start.y) + ' ' + f.pt(mx, my) + ' ' +
         f.pt(lane.end.x, lane.end.y) + "\" stroke=\"" + colour + "\" marker-mid=\"url(#" + marker +
         ")\"" + dash + "><title>" + title + xml_escape(lane.name) + "</title></polyline>\n";
}

void draw_lanes(const Frame& f, const Map& map, std::string& out) {
  out += "<g id=\"lanes\" fill=\"none\" stroke-width=\"0.1\">\n";
  for (const Lane& lane : map.lanes()) {
    const char* colour = kLaneColour;
    const char* marker = "arrow";
    std::string dash;
    if (lane.blocked) {
      colour = kBlockedLaneColour;
      marker = "arrow-blocked";
      dash = " stroke-dasharray=\"0.4,0.25\"";
    } else if (lane.closed) {
      colour = kClosedLaneColour;
      marker = "arrow-closed";
      dash = " stroke-dasharray=\"0.4,0.25\"";
    }
    out += lane_polyline(f, lane, colour, marker, dash, "lane ");
  }
  out += "</g>\n";
}

/// What the query closed and blocked: its lanes drawn as closed lanes over the
/// map's, and its blocked areas.
void draw_request(const Frame& f, const Map& map, const PlanRequest& request, std::string& out) {
  out += "<g id=\"query_closed\" fill=\"none\" stroke-width=\"0.16\">\n";
  for (const std::string& id : request.closed_lanes)
    for (const LaneIndex i : map.lanes_of(id))
      out += lane_polyline(f, map.lane(i), kClosedLaneColour, "arrow-closed",
                           " stroke-dasharray=\"0.4,0.25\"", "closed in this query: lane ");
  out += "</g>\n<g id=\"blocked\" fill=\"" + std::string(kBlockFill) +
         "\" fill-opacity=\"0.35\" stroke=\"" + kBlockFill + "\" stroke-width=\"0.06\">\n";
  for (std::size_t k = 0; k < request.blocked.size(); ++k) {
    std::string d;
    append_ring(f, request.blocked[k], d);
    out += "<path d=\"" + d + "\"><title>blocked in this query: area " + std::to_string(k) +
           "</title></path>\n";
  }
  out += "</g>\n";
}

/// The query's via-points, numbered in order (drawn over the path).
void draw_via(const Frame& f, const PlanRequest& request, std::string& out) {
  out += "<g id=\"via\">\n";
  for (std::size_t k = 0; k < request.via.size(); ++k) {
    const Pose2& v = request.via[k];
    out += "<circle cx=\"" + svg_number(f.x(v.x)) + "\" cy=\"" + svg_number(f.y(v.y)) +
           "\" r=\"0.45\" fill=\"" + kViaColour +
           "\" stroke=\"white\" stroke-width=\"0.1\"><title>via-point " + std::to_string(k + 1) +
           "</title></circle>\n";
  }
  out += "</g>\n";
}

/// A given start or goal heading: an arrow of 2 m from the point.
void draw_heading(const Frame& f, const Pose2& p, const char* id, const char* colour,
                  std::string& out) {
  const double c = std::cos(p.theta), s = std::sin(p.theta), len = 2.0, head = 0.6;
  const double tx = p.x + len * c, ty = p.y + len * s;
  const double bx = tx - head * c, by = ty - head * s;
  out += std::string("<g id=\"") + id + "\" stroke=\"" + colour + "\" fill=\"" + colour +
         "\"><line x1=\"" + svg_number(f.x(p.x)) + "\" y1=\"" + svg_number(f.y(p.y)) + "\" x2=\"" +
         svg_number(f.x(bx)) + "\" y2=\"" + svg_number(f.y(by)) +
         "\" stroke-width=\"0.18\"/><polygon points=\"" + f.pt(tx, ty) + ' ' +
         f.pt(bx - 0.35 * s, by + 0.35 * c) + ' ' + f.pt(bx + 0.35 * s, by - 0.35 * c) +
         "\" stroke=\"none\"/><title>" + id + ": " + svg_number(p.theta) + " rad</title></g>\n";
}

void draw_headings(const Frame& f, const PlanRequest& request, std::string& out) {
  if (request.start_heading) draw_heading(f, request.start, "start_heading", kStartColour, out);
  if (request.goal_heading) draw_heading(f, request.goal, "goal_heading", kGoalColour, out);
}

void draw_polyline(const Frame& f, const std::vector<Point2>& points, const char* id,
                   const char* colour, double width, std::string& out) {
  if (points.size() < 2) return;
  std::string pts;
  pts.reserve(points.size() * 16);
  for (const Point2& p : points) {
    if (!pts.empty()) pts += ' ';
    pts += f.pt(p.x, p.y);
  }
  out += std::string("<polyline id=\"") + id + "\" points=\"" + pts + "\" fill=\"none\" stroke=\"" +
         colour + "\" stroke-width=\"" + svg_number(width) +
         "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void draw_result(const Frame& f, const PlanResult& result, std::string& out) {
  if (!result.ok() || result.path.empty()) return;
  std::vector<Point2> points;
  points.reserve(result.path.size());
  for (const PathPoint& p : result.path) points.push_back({p.x, p.y});
  out += "<g id=\"result\">\n";
  draw_polyline(f, points, "path", kPathColour, 0.25, out);
  draw_polyline(f, result.start_cut, "start_cut", kCutColour, 0.25, out);
  draw_polyline(f, result.goal_cut, "goal_cut", kCutColour, 0.25, out);
  const Point2 s = points.front(), g = points.back();
  out += "<circle id=\"start\" cx=\"" + svg_number(f.x(s.x)) + "\" cy=\"" + svg_number(f.y(s.y)) +
         "\" r=\"0.5\" fill=\"" + kStartColour + "\" stroke=\"white\" stroke-width=\"0.1\"/>\n";
  out += "<circle id=\"goal\" cx=\"" + svg_number(f.x(g.x)) + "\" cy=\"" + svg_number(f.y(g.y)) +
         "\" r=\"0.5\" fill=\"" + kGoalColour + "\" stroke=\"white\" stroke-width=\"0.1\"/>\n";
  out += "</g>\n";
}

std::string title_text(const Map& map, const PlanResult* result) {
  std::string text = "laneplan";
  if (!map.data().name.empty()) text += " \u2014 " + map.data().name;
  if (result == nullptr) return text;
  char length[64];
  std::snprintf(length, sizeof length, "%.2f m", result->length);
  text += ": status " + std::string(to_string(result->status));
  // A failed query has no meaningful case (it may have failed before the
  // classification), so only its reason is shown.
  if (result->ok()) {
    text += ", " + std::string(to_string(result->plan_case)) + ", length " + length;
  } else if (!result->message.empty()) {
    text += " (" + result->message + ")";
  }
  return text;
}

// A swatch and a label; returns the x after it (in metres).
double legend_item(double x, double y, double px, const char* colour, const char* label, bool line,
                   std::string& out) {
  if (line) {
    out += "<line x1=\"" + svg_number(x) + "\" y1=\"" + svg_number(y - 4 * px) + "\" x2=\"" +
           svg_number(x + 14 * px) + "\" y2=\"" + svg_number(y - 4 * px) + "\" stroke=\"" + colour +
           "\" stroke-width=\"" + svg_number(3 * px) + "\"/>\n";
  } else {
    out += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y - 10 * px) + "\" width=\"" +
           svg_number(14 * px) + "\" height=\"" + svg_number(10 * px) + "\" fill=\"" + colour +
           "\" stroke=\"#333\" stroke-width=\"" + svg_number(0.5 * px) + "\"/>\n";
  }
  out += "<text x=\"" + svg_number(x + 18 * px) + "\" y=\"" + svg_number(y) + "\">" + label +
         "</text>\n";
  // About 0.6 em a character for a sans-serif font, plus a gap.
  return x + (18.0 + 0.6 * kLegendFontPx * std::string(label).size() + 14.0) * px;
}

/// Legend items beyond the map's: what a query drew (via-points, blocked areas).
struct LegendExtras {
  bool via = false;
  bool blocked = false;
};

void draw_header(const Frame& f, const std::string& title, double scale, std::string& out,
                 const LegendExtras& extras = {}) {
  const double px = 1.0 / scale;
  out += "<g id=\"header\" font-family=\"sans-serif\" fill=\"#111\">\n";
  out += "<text x=\"" + svg_number(8 * px) + "\" y=\"" + svg_number(19 * px) + "\" font-size=\"" +
         svg_number(kTitleFontPx * px) + "\" font-weight=\"bold\">" + xml_escape(title) +
         "</text>\n";
  out += "<g font-size=\"" + svg_number(kLegendFontPx * px) + "\">\n";
  const double y = 40 * px;
  double x = 8 * px;
  x = legend_item(x, y, px, kPassageFill, "passage", false, out);
  x = legend_item(x, y, px, kIntersectionFill, "intersection", false, out);
  x = legend_item(x, y, px, kParkingFill, "parking", false, out);
  x = legend_item(x, y, px, kObstacleFill, "obstacle", false, out);
  x = legend_item(x, y, px, kLaneColour, "lane", true, out);
  x = legend_item(x, y, px, kClosedLaneColour, "closed", true, out);
  x = legend_item(x, y, px, kBlockedLaneColour, "blocked", true, out);
  x = legend_item(x, y, px, kPathColour, "path", true, out);
  x = legend_item(x, y, px, kCutColour, "cut", true, out);
  if (extras.via) x = legend_item(x, y, px, kViaColour, "via-point", false, out);
  if (extras.blocked) legend_item(x, y, px, kBlockFill, "blocked area", false, out);
  out += "</g>\n</g>\n";
  out += "<line x1=\"0\" y1=\"" + svg_number(f.header) + "\" x2=\"" + svg_number(f.width) +
         "\" y2=\"" + svg_number(f.header) + "\" stroke=\"#999\" stroke-width=\"" + svg_number(px) +
         "\"/>\n";
}

void check(const SvgOptions& options) {
  if (!(options.scale > 0.0 && options.scale <= 1000.0)) {
    throw UsageError("render_svg: scale " + svg_number(options.scale) +
                     " pixels per metre is out of range (0, 1000]");
  }
}

}  // namespace

namespace {

/// The map drawn with `overlay` on top of it and `title` in the header.
std::string render_map(const Map& map, const std::string& title, const SvgOptions& options,
                       const std::function<void(const Frame&, std::string&)>& overlay,
                       const LegendExtras& extras = {}) {
  check(options);
  const Frame f = make_frame(map, options.scale);
  std::string out;
  out.reserve(1 << 20);
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         svg_number(f.width * options.scale) + "\" height=\"" +
         svg_number(f.height * options.scale) + "\" viewBox=\"0 0 " + svg_number(f.width) + ' ' +
         svg_number(f.height) + "\">\n";
  out += "<title>" + xml_escape(title) + "</title>\n";
  out += "<defs>\n" + arrow_marker("arrow", kLaneColour) +
         arrow_marker("arrow-closed", kClosedLaneColour) +
         arrow_marker("arrow-blocked", kBlockedLaneColour) + "</defs>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Intersections go over passages (they usually overlap them), obstacles last.
  draw_areas_of_kind(f, map, AreaKind::kPassage, "", out);
  draw_areas_of_kind(f, map, AreaKind::kParking, "", out);
  draw_areas_of_kind(f, map, AreaKind::kIntersection, "fill-opacity=\"0.7\"", out);
  if (options.draw_static_layer) {
    const GridView grid = map.static_layer();
    draw_cells(f, grid, StaticCell::kInflated, "static_inflated", kInflatedFill,
               "fill-opacity=\"0.6\"", out);
    draw_cells(f, grid, StaticCell::kObstacle, "static_obstacles", kStaticObstacleFill, "", out);
  }
  draw_areas_of_kind(f, map, AreaKind::kObstacle, "stroke=\"#000\" stroke-width=\"0.03\"", out);
  draw_lanes(f, map, out);
  overlay(f, out);
  draw_header(f, title, options.scale, out, extras);
  out += "</svg>\n";
  return out;
}

/// Colour of step k of n, blue through green to red: the order of driving.
std::string order_colour(std::size_t k, std::size_t n) {
  const double t = n <= 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(n - 1);
  char buf[32];
  std::snprintf(buf, sizeof buf, "hsl(%d,85%%,42%%)", static_cast<int>(std::lround(240 * (1 - t))));
  return buf;
}

/// The path in up to 64 pieces coloured by the order they are driven in.
void draw_ordered_path(const Frame& f, const Path& path, const char* id, std::string& out) {
  if (path.size() < 2) return;
  const std::size_t pieces = std::min<std::size_t>(64, path.size() - 1);
  out += std::string("<g id=\"") + id + "\">\n";
  for (std::size_t k = 0; k < pieces; ++k) {
    const std::size_t a = k * (path.size() - 1) / pieces, b = (k + 1) * (path.size() - 1) / pieces;
    std::vector<Point2> pts;
    for (std::size_t i = a; i <= b; ++i) pts.push_back({path[i].x, path[i].y});
    const std::string colour = order_colour(k, pieces);
    draw_polyline(f, pts, (std::string(id) + "-" + std::to_string(k)).c_str(), colour.c_str(), 0.2,
                  out);
  }
  out += "</g>\n";
}

void draw_marker(const Frame& f, Point2 p, const char* id, const char* colour, std::string& out) {
  out += std::string("<circle id=\"") + id + "\" cx=\"" + svg_number(f.x(p.x)) + "\" cy=\"" +
         svg_number(f.y(p.y)) + "\" r=\"0.5\" fill=\"" + colour +
         "\" stroke=\"white\" stroke-width=\"0.1\"/>\n";
}

std::string fixed(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void draw_mission(const Frame& f, const Mission& m, std::string& out) {
  out += "<g id=\"cells\" fill=\"none\" stroke=\"#555\" stroke-width=\"0.03\">\n";
  for (const AreaCoverage& a : m.areas)
    for (const Ring& cell : a.cells) {
      std::string d;
      append_ring(f, cell, d);
      out += "<path d=\"" + d + "\"/>\n";
    }
  out += "</g>\n<g id=\"sweeps\">\n";
  for (std::size_t k = 0; k < m.areas.size(); ++k) {
    const std::string colour = order_colour(k, m.areas.size());
    for (std::size_t i = 0; i < m.areas[k].swaths.size(); ++i)
      draw_polyline(f, m.areas[k].swaths[i],
                    (xml_escape(m.areas[k].id) + "-swath-" + std::to_string(i)).c_str(),
                    colour.c_str(), 0.12, out);
  }
  out += "</g>\n<g id=\"transits\">\n";
  for (std::size_t k = 0; k < m.parts.size(); ++k) {
    const MissionPart& part = m.parts[k];
    if (part.kind != PartKind::kTransit) continue;
    std::vector<Point2> pts;
    for (std::size_t i = part.first_point; i <= part.last_point && i < m.path.size(); ++i)
      pts.push_back({m.path[i].x, m.path[i].y});
    draw_polyline(f, pts, ("transit-" + std::to_string(k)).c_str(), kPathColour, 0.25, out);
  }
  out += "</g>\n";
  if (!m.path.empty()) {
    draw_marker(f, {m.path.front().x, m.path.front().y}, "start", kStartColour, out);
    draw_marker(f, {m.path.back().x, m.path.back().y}, "goal", kGoalColour, out);
  }
}

}  // namespace

std::string render_svg(const Map& map, const PlanResult* result, const SvgOptions& options) {
  return render_map(map, title_text(map, result), options, [&](const Frame& f, std::string& out) {
    if (result != nullptr) draw_result(f, *result, out);
  });
}

std::string render_svg(const Map& map, const PlanResult& result, const PlanRequest& request,
                       const SvgOptions& options) {
  LegendExtras extras;
  extras.via = !request.via.empty();
  extras.blocked = !request.blocked.empty();
  return render_map(
      map, title_text(map, &result), options,
      [&](const Frame& f, std::string& out) {
        draw_request(f, map, request, out);
        draw_result(f, result, out);
        draw_via(f, request, out);
        draw_headings(f, request, out);
      },
      extras);
}

std::string render_svg(const Map& map, const LaneTour& tour, const SvgOptions& options) {
  std::string title = "laneplan \u2014 lane tour: status " + std::string(to_string(tour.status));
  if (tour.ok())
    title += ", " + fixed(tour.length, "%.1f m") + ", bound " + fixed(tour.bound, "%.1f") +
             ", gap " + fixed(tour.gap, "%.1f") + " (blue first, red last)";
  return render_map(map, title, options, [&](const Frame& f, std::string& out) {
    draw_ordered_path(f, tour.path, "tour", out);
    if (!tour.path.empty())
      draw_marker(f, {tour.path.front().x, tour.path.front().y}, "start", kStartColour, out);
  });
}

std::string render_svg(const Map& map, const Mission& mission, const SvgOptions& options) {
  std::string title = "laneplan \u2014 mission: status " + std::string(to_string(mission.status));
  if (mission.ok())
    title += ", " + std::to_string(mission.areas.size()) + " areas, coverage " +
             fixed(100 * mission.coverage, "%.1f %%") + ", sweep " +
             fixed(mission.sweep_length, "%.0f m") + ", transit " +
             fixed(mission.transit_length, "%.0f m");
  return render_map(map, title, options,
                    [&](const Frame& f, std::string& out) { draw_mission(f, mission, out); });
}

}  // namespace laneplan
