// The reference line (PlannerOptions::smooth), pictured and measured.
//
//   build/release/bench/smooth_picture [--out FILE] [--start X,Y --goal X,Y]
//   build/release/bench/smooth_picture --radius R [--out FILE] [--start X,Y,THETA --goal X,Y,THETA]
//   build/release/bench/smooth_picture --measure N [--pull W] [--seed S] [--spacing M]
//
// Picture: one query on the demo garage (data/garage/) planned without and with
// smooth, the two drawings side by side, cropped to the path, each captioned with
// its max / RMS curvature. Default --out: docs/smoothing_demo.svg.
// --radius R: the same, with the headings given (turns in place on the left) and
// the drivable line of min_turn_radius R on the right, the headings drawn as
// arrows. Default --out docs/drivable_demo.svg, query (20, 56, pi) -> (38, 58, -pi/2).
// --measure: N random queries (passages and parking areas, --seed, default 7), each raw leg
// smoothed by detail::smooth_leg with the map's segment test; prints a Markdown
// table for docs/planning.md ("Smoothing").
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "laneplan/demo/sampling.hpp"
#include "laneplan/io.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/planner.hpp"
#include "plan/smoothing.hpp"

namespace {

using laneplan::Path;
using laneplan::PlanResult;

struct Args {
  std::string out = std::string(LANEPLAN_SOURCE_DIR) + "/docs/smoothing_demo.svg";
  laneplan::Pose2 start{20.0, 56.0, 0.0}, goal{38.0, 58.0, 0.0};
  std::size_t measure = 0;
  double pull = laneplan::PlannerOptions{}.smooth_pull;
  std::uint64_t seed = 7;
  double spacing = laneplan::PlannerOptions{}.spacing;
  double radius = 0;  ///< > 0: the drivable line's picture
  bool out_given = false, start_given = false, goal_given = false;
};

bool parse_point(const char* s, laneplan::Pose2& p) {
  return std::sscanf(s, "%lf,%lf,%lf", &p.x, &p.y, &p.theta) >= 2;
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const char* v = argv[i + 1];
    if (k == "--out") {
      a.out = v;
      a.out_given = true;
    } else if (k == "--start" || k == "--goal") {
      if (!parse_point(v, k == "--start" ? a.start : a.goal)) return false;
      (k == "--start" ? a.start_given : a.goal_given) = true;
    } else if (k == "--radius") {
      a.radius = std::strtod(v, nullptr);
    } else if (k == "--measure") {
      a.measure = std::strtoul(v, nullptr, 10);
    } else if (k == "--pull") {
      a.pull = std::strtod(v, nullptr);
    } else if (k == "--spacing") {
      a.spacing = std::strtod(v, nullptr);
    } else if (k == "--seed") {
      a.seed = std::strtoull(v, nullptr, 10);
    } else {
      return false;
    }
  }
  return argc % 2 == 1;
}

// --- picture ---------------------------------------------------------------------

/// render_svg draws in metres with y down: x - min_x + margin, header + margin +
/// max_y - y (src/output/svg.cpp). The crop is the path's box plus 3 m.
struct Crop {
  double x = 0, y = 0, w = 0, h = 0;
};

Crop crop_of(const laneplan::Map& map, const Path& path, double scale) {
  const laneplan::Bounds2 b = map.bounds();
  const double margin = std::max(1.0, 0.01 * std::max(b.max_x - b.min_x, b.max_y - b.min_y));
  const double header = 48.0 / scale;
  laneplan::Bounds2 p;
  for (const laneplan::PathPoint& q : path) p.extend({q.x, q.y});
  const double pad = 3.0;
  return {p.min_x - pad - b.min_x + margin, header + margin + b.max_y - p.max_y - pad,
          p.max_x - p.min_x + 2 * pad, p.max_y - p.min_y + 2 * pad};
}

/// The drawing as a child <svg> at (x, y), showing only the crop.
std::string nested(const std::string& doc, const Crop& c, double x, double y, double scale) {
  const std::size_t open = doc.find("<svg");
  const std::size_t close = doc.find('>', open);
  char head[512];
  std::snprintf(head, sizeof head,
                "<svg x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                "viewBox=\"%.3f %.3f %.3f %.3f\">",
                x, y, c.w * scale, c.h * scale, c.x, c.y, c.w, c.h);
  return head + doc.substr(close + 1);
}

std::string caption(const char* name, const PlanResult& r, double x, double y) {
  char text[256];
  std::snprintf(text, sizeof text,
                "<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"15\">%s: "
                "max curvature %.2f 1/m, RMS %.2f 1/m, length %.2f m</text>\n",
                x, y, name, r.curvature.max, r.curvature.rms, r.length);
  return text;
}

/// The query of the picture: with --radius, the headings given.
laneplan::PlanRequest picture_request(const Args& a) {
  laneplan::PlanRequest q;
  q.start = a.start;
  q.goal = a.goal;
  if (a.radius > 0) {
    if (!a.start_given) q.start = {20.0, 56.0, 3.141592653589793};
    if (!a.goal_given) q.goal = {38.0, 58.0, -1.5707963267948966};
    q.start_heading = q.goal_heading = true;
  }
  return q;
}

int picture(const std::shared_ptr<const laneplan::Map>& map, const Args& a) {
  laneplan::PlannerOptions plain;
  plain.spacing = a.spacing;
  laneplan::PlannerOptions smooth = plain;
  smooth.smooth = a.radius <= 0;
  smooth.smooth_pull = a.pull;
  smooth.min_turn_radius = std::max(a.radius, 0.0);
  const laneplan::PlanRequest q = picture_request(a);
  const PlanResult raw = laneplan::Planner(map, plain).plan(q);
  const PlanResult smoothed = laneplan::Planner(map, smooth).plan(q);
  if (!raw.ok() || !smoothed.ok()) {
    std::fprintf(stderr, "no path: %s\n", raw.message.c_str());
    return 1;
  }
  laneplan::SvgOptions so;
  so.scale = 25.0;
  const Crop c = crop_of(*map, raw.path, so.scale);
  const double w = c.w * so.scale, h = c.h * so.scale, top = 30.0, gap = 20.0;
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  char head[256];
  std::snprintf(head, sizeof head,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"%.0f\" "
                "height=\"%.0f\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                2 * w + gap, h + top);
  svg += head;
  char right[64];
  std::snprintf(right, sizeof right, "drivable, R = %.2f m", a.radius);
  svg += caption(a.radius > 0 ? "turns in place" : "raw", raw, 4, 20) +
         caption(a.radius > 0 ? right : "smoothed", smoothed, w + gap + 4, 20);
  svg += nested(laneplan::render_svg(*map, raw, q, so), c, 0, top, so.scale);
  // The cuts are raw geometry: drawn over the smoothed path they would hide it.
  PlanResult drawn = smoothed;
  drawn.start_cut.clear();
  drawn.goal_cut.clear();
  svg += nested(laneplan::render_svg(*map, drawn, q, so), c, w + gap, top, so.scale);
  svg += "</svg>\n";
  const std::string out = a.radius > 0 && !a.out_given
                              ? std::string(LANEPLAN_SOURCE_DIR) + "/docs/drivable_demo.svg"
                              : a.out;
  std::ofstream(out, std::ios::binary) << svg;
  std::printf("%s: left max %.3f rms %.3f, right max %.3f rms %.3f (1/m), %zu warnings\n",
              out.c_str(), raw.curvature.max, raw.curvature.rms, smoothed.curvature.max,
              smoothed.curvature.rms, smoothed.warnings.size());
  return 0;
}

// --- measure ---------------------------------------------------------------------

double at(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

double length(const Path& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

struct Sample {
  std::vector<double> raw_max, smooth_max, raw_rms, smooth_rms, change, us, us_per_point, points;
  std::size_t kept = 0, interior = 0, unchanged = 0;
};

void measure_one(const laneplan::Map& map, const Path& raw, const laneplan::PlannerOptions& o,
                 Sample& s) {
  const laneplan::detail::SegmentTest free = [&](laneplan::Point2 a, laneplan::Point2 b) {
    return map.segment_free(a, b);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const Path out = laneplan::detail::smooth_leg(map, raw, o, free);
  const auto t1 = std::chrono::steady_clock::now();
  s.us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  s.points.push_back(static_cast<double>(raw.size()));
  s.us_per_point.push_back(s.us.back() / static_cast<double>(raw.size()));
  std::size_t kept = 0;
  for (std::size_t i = 1; i + 1 < raw.size(); ++i)
    kept += out[i].x == raw[i].x && out[i].y == raw[i].y ? 1 : 0;
  s.kept += kept;
  s.interior += raw.size() > 2 ? raw.size() - 2 : 0;
  s.unchanged += kept + 2 >= raw.size() ? 1 : 0;
  const auto cr = laneplan::detail::curvature_of(raw), cs = laneplan::detail::curvature_of(out);
  s.raw_max.push_back(cr.max);
  s.smooth_max.push_back(cs.max);
  s.raw_rms.push_back(cr.rms);
  s.smooth_rms.push_back(cs.rms);
  s.change.push_back(100.0 * (length(out) / std::max(length(raw), 1e-12) - 1.0));
}

int measure(const std::shared_ptr<const laneplan::Map>& map, const Args& a) {
  laneplan::PlannerOptions o;
  o.smooth_pull = a.pull;
  o.spacing = a.spacing;
  const laneplan::Planner planner(map, o);
  const auto pts = laneplan::sample_free_points(*map, 2 * a.measure, a.seed);
  Sample s;
  for (std::size_t i = 0; i + 1 < pts.size(); i += 2) {
    const PlanResult r = planner.plan({pts[i].x, pts[i].y, 0}, {pts[i + 1].x, pts[i + 1].y, 0});
    if (r.ok() && r.path.size() >= 3) measure_one(*map, r.path, o, s);
  }
  std::printf("pull %g: %zu legs (points median %.0f, max %.0f)\n\n", a.pull, s.us.size(),
              at(s.points, 0.5), at(s.points, 1));
  std::printf("| | median | 90 %% | max |\n|---|---|---|---|\n");
  const auto row = [](const char* name, const std::vector<double>& v, const char* fmt) {
    std::printf("| %s | ", name);
    for (const double q : {0.5, 0.9, 1.0}) {
      std::printf(fmt, at(v, q));
      std::printf(" | ");
    }
    std::printf("\n");
  };
  row("max curvature, raw (1/m)", s.raw_max, "%.2f");
  row("max curvature, smoothed (1/m)", s.smooth_max, "%.2f");
  row("RMS curvature, raw (1/m)", s.raw_rms, "%.3f");
  row("RMS curvature, smoothed (1/m)", s.smooth_rms, "%.3f");
  row("length change (%)", s.change, "%+.3f");
  row("time per leg (us)", s.us, "%.0f");
  row("time per point (us)", s.us_per_point, "%.3f");
  std::printf(
      "\npoints kept at raw: %.2f %% of interior points; legs returned raw: %zu of %zu\n",
      s.interior ? 100.0 * static_cast<double>(s.kept) / static_cast<double>(s.interior) : 0.0,
      s.unchanged, s.us.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    std::fprintf(stderr,
                 "usage: smooth_picture [--out FILE] [--start X,Y[,THETA] --goal X,Y[,THETA]] "
                 "[--radius R] [--measure N] [--pull W] [--seed S] [--spacing M]\n");
    return 2;
  }
  const auto map = laneplan::Map::build(
      laneplan::io::load_map(std::string(LANEPLAN_SOURCE_DIR) + "/data/garage/garage.yaml"));
  return a.measure > 0 ? measure(map, a) : picture(map, a);
}
